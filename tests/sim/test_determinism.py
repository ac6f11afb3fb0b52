"""Determinism (docs/platform.md, determinism; the injected nuisance is then the only
variation between repetitions): the same spec gives an identical trace in one process,
across resetSimulation, and in a fresh process."""

import json
import subprocess
import sys
from pathlib import Path

import pandas as pd

import sim
from tests.sim.conftest import jump_spec

ROOT = Path(__file__).resolve().parents[2]
RUN_SPEC = jump_spec(speed=12.0, action="static", airborne="dart",
                     nuisance={"friction_scale": 0.97, "entry_speed_offset_mps": 0.03})


def test_identical_in_process_and_across_reset():
    first = sim.simulate(RUN_SPEC)
    with sim.Session() as session:
        session.run(jump_spec(speed=15.0))           # another run first: history must not leak
        second = session.run(RUN_SPEC)
    pd.testing.assert_frame_equal(first.trace, second.trace, check_exact=True)
    assert json.dumps(first.events, sort_keys=True) == json.dumps(second.events, sort_keys=True)


def test_identical_in_fresh_process(tmp_path):
    out = tmp_path / "trace.parquet"
    code = ("import json, sys, sim; spec = json.loads(sys.argv[1]); "
            "sim.simulate(spec).trace.to_parquet(sys.argv[2])")
    subprocess.run([sys.executable, "-c", code, json.dumps(RUN_SPEC), str(out)], cwd=ROOT,
                   check=True, capture_output=True)
    here = sim.simulate(RUN_SPEC).trace
    pd.testing.assert_frame_equal(pd.read_parquet(out), here, check_exact=True)
