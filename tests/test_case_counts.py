"""The README states how many robustness cases `make test` runs, kind by kind; the suite
collects exactly those (tests/conftest.py counts them at the end of every run)."""

import json
import re
import subprocess
import sys
from pathlib import Path

from tests.conftest import CASE_KINDS

ROOT = Path(__file__).resolve().parents[1]
README_CASES = re.compile(r"(\d+) ([a-z][a-z0-9 -]*?) \(")


def readme_counts() -> dict[str, int]:
    """The counts of the README's robustness-cases paragraph: "<n> <kind> (…)" items."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    paragraph = text[text.index("robustness cases"):].split("\n\n")[0].replace("\n", " ")
    return {kind: int(n) for n, kind in README_CASES.findall(paragraph) if kind in CASE_KINDS}


def collected() -> dict[str, int]:
    done = subprocess.run([sys.executable, "-m", "pytest", "--collect-only", "-q",
                           "--case-counts", "-p", "no:xdist", "-m", "not slurm"], cwd=ROOT,
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stdout + done.stderr
    line = next(x for x in done.stdout.splitlines() if x.startswith("case counts: "))
    return json.loads(line.removeprefix("case counts: "))


def test_the_readme_states_the_counts_the_suite_collects():
    stated = readme_counts()
    assert set(stated) == set(CASE_KINDS), stated
    assert stated == collected()
