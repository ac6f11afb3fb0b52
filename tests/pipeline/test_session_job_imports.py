"""The session job's process (``python -m pipeline session``, rule ``session``) starts
without pandas or scipy: 0.6 s and 0.4 s of each session's start. An uncalibrated study's
session reads no calibration table, so nothing there needs them; a calibrated study's job
imports pandas when it reads its tables (``pipeline.sessions.embedding.load_tables``).
No job imports ``jsonschema`` before it validates something, nor the statistics jobs
``scipy.stats`` before a rank or sign test."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def _printed(code: str) -> str:
    """What ``code`` prints in a fresh interpreter started in the repository."""
    done = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True,
                          text=True, check=True)
    return done.stdout.strip()


def test_the_session_command_imports_neither_pandas_nor_scipy():
    assert _printed("import sys, pipeline.__main__, pipeline.sessions.job, "
                    "pipeline.sessions.spec; "
                    "print(sorted(m for m in ('pandas', 'scipy') if m in sys.modules))") == "[]"


def test_the_session_command_does_not_import_jsonschema():
    assert _printed("import sys, pipeline.__main__, pipeline.sessions.job, pipeline.protocol; "
                    "print('jsonschema' in sys.modules)") == "False"


def test_the_effects_command_imports_scipy_stats_only_for_a_rank_test():
    assert _printed("import sys, numpy as np, pipeline.tables.effects, analysis.stats; "
                    "before = 'scipy.stats' in sys.modules; "
                    "analysis.stats.wilcoxon_exact(np.array([1.0, 2.0, -0.5])); "
                    "print(before, 'scipy.stats' in sys.modules)") == "False True"
