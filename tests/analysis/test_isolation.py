"""analysis/ never imports PyBullet, sim/ or pipeline/ (docs/interfaces.md)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_analysis_imports_no_simulator_or_pipeline():
    code = (
        "import sys\n"
        "import analysis, analysis.stats, analysis.cfc, analysis.endpoints, analysis.contrasts\n"
        "import analysis.across, analysis.condition_contrasts, analysis.cross_study\n"
        "bad = sorted(m for m in sys.modules if m.split('.')[0] in "
        "('pybullet', 'pybullet_data', 'sim', 'pipeline', 'snakemake'))\n"
        "print(bad)\n"
        "sys.exit(1 if bad else 0)\n"
    )
    res = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True,
                         text=True, timeout=60)
    assert res.returncode == 0, res.stdout + res.stderr
