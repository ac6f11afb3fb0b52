"""Parquet provenance helper: metadata round trip, atomic writes, code version."""

import json

import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

import provenance
from pipeline import layout
from pipeline.records.chain import ResultChain
from provenance.code import refresh_code_stamp, source_files, sources_sha256


def test_provenance_round_trip_and_no_temp_file(tmp_path):
    path = tmp_path / "deep" / "t.parquet"
    frame = pd.DataFrame({"a": [1, 2], "b": ["x", "y"]})
    provenance.write_table(frame, path, {"protocol_sha256": "f" * 64, "seeds": {"s": 1}})
    prov = provenance.read_provenance(path)
    assert prov == {"protocol_sha256": "f" * 64, "seeds": {"s": 1},
                    provenance.CONTENT_KEY: provenance.digest.table_sha256(path)}
    read, read_prov = provenance.read_frame(path)
    assert read.equals(frame) and read_prov == prov
    assert pq.read_table(path).to_pandas().equals(frame)
    assert [p.name for p in path.parent.iterdir()] == ["t.parquet"]


def test_edited_truncated_and_unprovenanced_tables_are_refused_by_name(tmp_path):
    """``read_table`` names the file of an edit that kept the metadata, of a truncated
    Parquet, and of one with no provenance; ``read_provenance`` of a truncated one too."""
    path = tmp_path / "t.parquet"
    provenance.write_table(pd.DataFrame({"a": [1.0, 2.0]}), path, {"p": 1})
    table = pq.read_table(path)
    edited = pa.table({"a": [1.0, 3.0]}).replace_schema_metadata(table.schema.metadata)
    pq.write_table(edited, path)
    with pytest.raises(provenance.ProvenanceError, match=f"{path}: content hash differs"):
        provenance.read_table(path)
    path.write_bytes(path.read_bytes()[:40])
    for read in (provenance.read_table, provenance.read_provenance):
        with pytest.raises(provenance.ProvenanceError,
                           match=f"{path}: not a readable Parquet file"):
            read(path)
    pq.write_table(pa.table({"a": [1.0]}), path)
    with pytest.raises(provenance.ProvenanceError, match=f"{path}: no provenance metadata"):
        provenance.read_table(path)


def test_code_version_outside_git_is_unknown(tmp_path):
    assert provenance.code_version(tmp_path) == {"git_commit": None, "git_dirty": None}


def test_package_versions_name_the_simulator_stack():
    versions = provenance.package_versions()
    assert {"python", "numpy", "pandas", "pyarrow", "pybullet", "scipy"} <= set(versions)


def _package(root):
    (root / "pkg" / "sub").mkdir(parents=True)
    (root / "pkg" / "a.py").write_text("A = 1\n")
    (root / "pkg" / "sub" / "b.py").write_text("B = 2\n")
    (root / "pkg" / "notes.txt").write_text("not source\n")


def test_a_code_stamp_changes_exactly_when_the_sources_do(tmp_path):
    """Rewritten (and so newer) when a source file's content changes, is added or renamed;
    untouched when a file is only touched or a non-source file changes."""
    _package(tmp_path)
    stamp = tmp_path / "results" / "code" / "pkg.json"
    assert refresh_code_stamp(stamp, tmp_path, ["pkg"])
    first = json.loads(stamp.read_text())
    assert first["files"] == 2 and first["packages"] == ["pkg"]
    (tmp_path / "pkg" / "a.py").touch()
    (tmp_path / "pkg" / "notes.txt").write_text("edited\n")
    assert not refresh_code_stamp(stamp, tmp_path, ["pkg"])
    hashes = {first["sources_sha256"]}
    for change in (lambda: (tmp_path / "pkg" / "a.py").write_text("A = 3\n"),
                   lambda: (tmp_path / "pkg" / "c.py").write_text(""),
                   lambda: (tmp_path / "pkg" / "c.py").rename(tmp_path / "pkg" / "d.py")):
        change()
        assert refresh_code_stamp(stamp, tmp_path, ["pkg"])
        hashes.add(json.loads(stamp.read_text())["sources_sha256"])
    assert len(hashes) == 4


def test_a_code_stamp_leaves_out_excluded_directories(tmp_path):
    _package(tmp_path)
    assert source_files(tmp_path, ["pkg"], ["pkg/sub"]) == ["pkg/a.py"]
    whole = sources_sha256(tmp_path, source_files(tmp_path, ["pkg"]))
    assert sources_sha256(tmp_path, ["pkg/a.py"]) != whole
    (tmp_path / "pkg" / "sub" / "b.py").write_text("B = 5\n")
    stamp = tmp_path / "stamp.json"
    refresh_code_stamp(stamp, tmp_path, ["pkg"], ["pkg/sub"])
    assert not refresh_code_stamp(stamp, tmp_path, ["pkg"], ["pkg/sub"])
    (tmp_path / "pkg" / "sub" / "b.py").write_text("B = 6\n")
    assert not refresh_code_stamp(stamp, tmp_path, ["pkg"], ["pkg/sub"])


def test_the_verified_result_set_counts_its_records_by_kind():
    keys = {"study": "s", "condition": "c", "session": 1}
    files = {layout.SESSION_SPEC.format(**keys): "1", layout.SESSION_RUNS.format(**keys): "2",
             layout.SESSION_TRACE.format(**keys): "3", layout.STUDY_RUNS.format(study="s"): "4",
             layout.STUDY_EFFECTS.format(study="s"): "5"}
    result = ResultChain(files, "f" * 64)
    assert result.counts() == {"session specs": 1, "session records": 1, "session traces": 1,
                               "tables": 2}
    assert result.summary() == ("result set verified: 5 records (1 session specs, 1 session "
                                f"records, 1 session traces, 2 tables); root hash {'f' * 64}")


def test_a_code_stamp_covers_the_c_source(tmp_path):
    """A change to the compiled kernel's C source (sim/native/forces.c) is a code change."""
    _package(tmp_path)
    (tmp_path / "pkg" / "kernel.c").write_text("int f(void) { return 1; }\n")
    (tmp_path / "pkg" / "kernel.so").write_bytes(b"\x7fELF")
    assert "pkg/kernel.c" in source_files(tmp_path, ["pkg"])
    assert "pkg/kernel.so" not in source_files(tmp_path, ["pkg"])
    stamp = tmp_path / "stamp.json"
    refresh_code_stamp(stamp, tmp_path, ["pkg"])
    (tmp_path / "pkg" / "kernel.c").write_text("int f(void) { return 2; }\n")
    assert refresh_code_stamp(stamp, tmp_path, ["pkg"])
