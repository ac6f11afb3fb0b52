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


def test_a_session_process_imports_neither_pandas_nor_scipy(tmp_path):
    """A session without selector runs writes its Arrow tables without pandas (0.6 s of
    the process's start) and never reaches the selector's LP (scipy); writing and hashing
    its tables imports neither ``pyarrow.compute`` (a cast) nor ``pyarrow.dataset``
    (``pq.read_table``), 0.1 s together."""
    spec = jump_spec(timeout_s=0.3)
    spec["run_id"] = "unit/s01/p1/neutral"
    path = tmp_path / "session.json"
    write_spec(path, _session([spec]))
    code = ("import sys; from sim.session_job import run_spec_file; "
            f"run_spec_file({str(path)!r}, {str(tmp_path / 'r.parquet')!r}, "
            f"{str(tmp_path / 't.parquet')!r}); "
            "print(sorted(m for m in ('pandas', 'scipy', 'pyarrow.compute', 'pyarrow.dataset')"
            " if m in sys.modules))")
    done = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True,
                          text=True, check=True)
    assert done.stdout.strip() == "[]"
    assert pd.read_parquet(tmp_path / "r.parquet").run_id.tolist() == [spec["run_id"]]


def test_session_tables_are_typed_as_their_dataframes_would_be(tmp_path):
    """The Arrow tables a session writes without pandas equal, column type and value, the
    tables ``pa.Table.from_pandas`` makes of the DataFrames of the same rows (NaN as null),
    for runs that end normally, time out, stand on flat ground and never start."""
    import pyarrow as pa

    from provenance import table_from_columns, table_from_records
    from sim.records import run_record
    from sim.session import Session
    from sim.telemetry import COLUMNS
    from tests.sim.conftest import flat_spec

    specs = [jump_spec(airborne="dart", timeout_s=2.0), jump_spec(speed=9.0, timeout_s=0.4),
             flat_spec(), flat_spec(run_id="never", entry_speed_mps=0.0, timeout_s=0.0001)]
    records, frames, columns = [], [], {"run_id": [], **{c: [] for c in COLUMNS}}
    with Session() as session:
        for i, raw in enumerate(specs):
            raw = {**raw, "run_id": f"r{i}"}
            run = session.run(raw)
            records.append(run_record(run, session.validate(raw)))
            frames.append(run.trace.assign(run_id=run.run_id))
            columns["run_id"] += [run.run_id] * len(run.telemetry)
            for name, values in run.telemetry.cols.items():
                columns[name] += values
    records[1]["only_here_int"] = 3            # a key one record lacks, of each kind
    records[2]["only_here_str"] = "x"
    records[3]["only_here_bool"] = True
    trace = pd.concat(frames, ignore_index=True)
    trace = trace[["run_id", *[c for c in trace.columns if c != "run_id"]]]

    def pandas_table(frame):
        return pa.Table.from_pandas(frame, preserve_index=False).replace_schema_metadata(None)

    ours = table_from_records(records)
    assert ours.schema == pandas_table(pd.DataFrame(records)).schema
    assert ours.equals(pandas_table(pd.DataFrame(records)))
    ours = table_from_columns(columns)
    assert ours.schema == pandas_table(trace).schema
    assert ours.equals(pandas_table(trace))


def test_pandas_still_works_after_a_table_built_without_it():
    """Once ``table_from_columns`` kept pyarrow from importing pandas, a later import of
    pandas and pyarrow's pandas conversions work as usual in the same process."""
    code = ("import sys; from provenance import table_from_columns; "
            "t = table_from_columns({'a': [1.0, float('nan')], 'b': ['x', 'y']}); "
            "assert 'pandas' not in sys.modules; import pandas as pd, pyarrow as pa; "
            "f = t.to_pandas(); assert f.a.isna().tolist() == [False, True]; "
            "assert pa.Table.from_pandas(f, preserve_index=False).equals(t); "
            "assert pa.array(pd.Series([1, 2])).to_pylist() == [1, 2]; print('ok')")
    done = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True,
                          text=True)
    assert done.stdout.strip() == "ok", done.stderr
