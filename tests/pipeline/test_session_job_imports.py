"""The session job's process (``python -m pipeline session``, rule ``session``) starts
without pandas or scipy: 0.6 s and 0.4 s of each session's start. An uncalibrated study's
session reads no calibration table, so nothing there needs them; a calibrated study's job
imports pandas when it reads its tables (``pipeline.sessions.embedding.load_tables``)."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_the_session_command_imports_neither_pandas_nor_scipy():
    code = ("import sys, pipeline.__main__, pipeline.sessions.job, pipeline.sessions.spec; "
            "print(sorted(m for m in ('pandas', 'scipy') if m in sys.modules))")
    done = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True,
                          text=True, check=True)
    assert done.stdout.strip() == "[]"
