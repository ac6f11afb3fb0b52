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

import pandas as pd

from provenance import ProvenanceError, read_spec, write_table
from sim.records import run_record, session_provenance
from sim.session import Session


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m sim", description=__doc__.splitlines()[0])
    ap.add_argument("session", help="session spec (JSON)")
    ap.add_argument("--runs", required=True, help="output run records (Parquet)")
    ap.add_argument("--trace", required=True, help="output traces (Parquet)")
    args = ap.parse_args(argv)
    try:
        session_spec, spec_sha256 = read_spec(args.session)
    except ProvenanceError as exc:
        print(f"error: {exc} (read by rule session, `python -m sim`)", file=sys.stderr)
        return 2
    info = session_spec.get("session") or {}
    runs = session_spec.get("runs")
    if not isinstance(runs, list) or not runs:
        print("runs: must be a non-empty list of run specs", file=sys.stderr)
        return 2
    with Session(info.get("nuisance")) as session:
        try:
            specs = [session.validate(r) for r in runs]
        except ValueError as exc:
            print(f"invalid run spec: {exc}", file=sys.stderr)
            return 2
        ids = [s.run_id for s in specs]
        if len(set(ids)) != len(ids):
            print("runs: run_id values must be unique within a session", file=sys.stderr)
            return 2
        records, traces = [], []
        for raw, spec in zip(runs, specs, strict=True):
            run = session.run(raw)
            records.append(run_record(run, spec))
            traces.append(run.trace.assign(run_id=run.run_id))
    prov = session_provenance(session_spec, args.session, spec_sha256)
    trace = pd.concat(traces, ignore_index=True)
    trace = trace[["run_id", *[c for c in trace.columns if c != "run_id"]]]
    write_table(trace, args.trace, prov)
    write_table(pd.DataFrame(records), args.runs, prov)
    return 0


if __name__ == "__main__":
    sys.exit(main())
