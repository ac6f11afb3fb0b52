"""Regenerate ci_records.json: the content hash of every record of a finished ci run.

    python tests/workflow/reference/make_ci_records.py RESULTS_DIR

``test_workflow.py::test_ci_records_equal_the_reference`` compares a fresh ci run with
this file, so a refactor that changes any record, bit for bit, fails. Regenerate it only
when a change is meant to move records (a trajectory, a statistic), and say which in the
commit and in CHANGELOG.md.
"""

import json
import sys
from pathlib import Path

from provenance.digest import result_fingerprints

HERE = Path(__file__).resolve().parent


def main(results: str) -> None:
    text = json.dumps(result_fingerprints(Path(results)), indent=1, sort_keys=True) + "\n"
    (HERE / "ci_records.json").write_text(text, encoding="utf-8")


if __name__ == "__main__":
    main(sys.argv[1])
