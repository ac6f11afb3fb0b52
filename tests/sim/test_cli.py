"""``python -m sim`` on a two-run session (docs/interfaces.md, session spec)."""

import json
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from provenance import read_provenance, write_spec
from tests.sim.conftest import jump_spec

ROOT = Path(__file__).resolve().parents[2]


def _session(runs):
    return {"session": {"study": "unit", "condition": "c35_13", "session": 1, "seed": 123,
                        "nuisance": {"friction_scale": 0.98, "damper_scale": 1.02}},
            "provenance": {"protocol_sha256": "abc123", "code_version": "test"},
            "runs": runs}


def _cli(tmp_path, session, edit=None):
    """Run ``python -m sim`` on ``session`` written as the pipeline writes specs; ``edit``
    (bytes -> bytes) alters the written file first."""
    path = tmp_path / "session.json"
    write_spec(path, session)
    if edit is not None:
        path.write_bytes(edit(path.read_bytes()))
    runs, trace = tmp_path / "out" / "runs.parquet", tmp_path / "out" / "trace.parquet"
    proc = subprocess.run([sys.executable, "-m", "sim", str(path), "--runs", str(runs),
                           "--trace", str(trace)], cwd=ROOT, capture_output=True, text=True)
    return proc, runs, trace


def test_two_run_session_writes_both_files(tmp_path):
    ok = jump_spec()
    ok["run_id"] = "unit/s01/p1/neutral"
    ok["meta"] = {"study": "unit", "pair": 1, "arm": "neutral", "order": 0}
    ok["nuisance"] = {"entry_speed_offset_mps": 0.02, "start_offset_m": 0.1}
    short = jump_spec(airborne="dart", timeout_s=0.5)
    short["run_id"] = "unit/s01/p1/dart"
    short["meta"] = {"study": "unit", "pair": 1, "arm": "dart", "order": 1}
    proc, runs_path, trace_path = _cli(tmp_path, _session([ok, short]))
    assert proc.returncode == 0, proc.stderr
    runs = pd.read_parquet(runs_path)
    trace = pd.read_parquet(trace_path)
    assert list(runs.run_id) == [ok["run_id"], short["run_id"]]
    assert list(runs.complete) == [True, False]
    assert list(runs.reason) == ["ok", "timeout"]
    assert runs.nuisance_friction_scale.tolist() == [0.98, 0.98]
    assert runs.nuisance_entry_speed_offset_mps.tolist() == [0.02, 0.0]
    assert {"arm", "pair", "entry_speed_target_mps", "controller_action",
            "controller_airborne", "takeoff_wheel_speed_radps_rr"} <= set(runs.columns)
    assert trace.columns[0] == "run_id"
    assert set(trace.run_id) == {ok["run_id"], short["run_id"]}
    assert (trace[trace.run_id == short["run_id"]].t_s.max()) < 0.51
    for path in (runs_path, trace_path):
        prov = read_provenance(path)
        assert prov["protocol_sha256"] == "abc123" and prov["session_seed"] == 123
        assert prov["pybullet_version"] and prov["numpy_version"]
        spec = json.loads((tmp_path / "session.json").read_text())
        assert prov["inputs"] == {str(tmp_path / "session.json"):
                                  spec["provenance"]["content_sha256"]}
    assert not list(runs_path.parent.glob("*.tmp"))


def test_invalid_run_spec_writes_nothing(tmp_path):
    bad = jump_spec(controller={"action": "nope", "airborne": "none"})
    proc, runs_path, trace_path = _cli(tmp_path, _session([bad]))
    assert proc.returncode == 2
    assert "controller.action" in proc.stderr
    assert not runs_path.exists() and not trace_path.exists()


def _edited_seed(data: bytes) -> bytes:
    spec = json.loads(data)
    spec["session"]["seed"] += 1
    return json.dumps(spec).encode()


@pytest.mark.case("tampered records")
@pytest.mark.parametrize("edit, says", [
    (lambda data: data[: len(data) // 2], "not valid JSON"),
    (lambda data: b"\xff" + data, "not UTF-8"),
    (lambda data: b"[]", "not a session spec"),
    (_edited_seed, "content hash differs"),
], ids=["truncated", "not-utf8", "not-an-object", "edited"])
def test_a_spec_that_does_not_read_back_is_refused_by_name(tmp_path, edit, says):
    """A truncated, garbled or edited spec is refused naming the file and the rule, and
    nothing is simulated or written."""
    spec = jump_spec(timeout_s=0.2)
    spec["run_id"] = "unit/s01/p1/neutral"
    proc, runs_path, trace_path = _cli(tmp_path, _session([spec]), edit)
    assert proc.returncode == 2
    assert f"{tmp_path / 'session.json'}: {says}" in proc.stderr
    assert "rule session" in proc.stderr
    assert not runs_path.exists() and not trace_path.exists()
