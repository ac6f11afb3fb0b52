"""``python -m sim SESSION.json --runs RUNS.parquet --trace TRACE.parquet``.

Runs every run of the session in order in one PyBullet connection and writes the run
records and traces (docs/interfaces.md, session spec). A spec that does not parse, or no
longer hashes to the content hash its writer recorded, is refused by name (status 2).
Every run spec is validated before the first run: bad input exits with status 2 and the
field path; a run that blows up is recorded with ``complete=false`` and the session
carries on.
"""

from __future__ import annotations

import argparse
import sys

from provenance import ProvenanceError
from sim.session_job import SessionInputError, run_spec_file


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m sim", description=__doc__.splitlines()[0])
    ap.add_argument("session", help="session spec (JSON)")
    ap.add_argument("--runs", required=True, help="output run records (Parquet)")
    ap.add_argument("--trace", required=True, help="output traces (Parquet)")
    args = ap.parse_args(argv)
    try:
        run_spec_file(args.session, args.runs, args.trace)
    except ProvenanceError as exc:
        print(f"error: {exc} (read by rule session, `python -m sim`)", file=sys.stderr)
        return 2
    except SessionInputError as exc:
        print(str(exc), file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
