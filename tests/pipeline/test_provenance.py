"""Parquet provenance helper: metadata round trip, atomic writes, code version."""

import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

import provenance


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
