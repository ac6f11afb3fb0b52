"""Parquet provenance helper: metadata round trip, atomic writes, code version."""

import pandas as pd
import pyarrow.parquet as pq

import provenance


def test_provenance_round_trip_and_no_temp_file(tmp_path):
    path = tmp_path / "deep" / "t.parquet"
    frame = pd.DataFrame({"a": [1, 2], "b": ["x", "y"]})
    provenance.write_table(frame, path, {"protocol_sha256": "f" * 64, "seeds": {"s": 1}})
    assert provenance.read_provenance(path) == {"protocol_sha256": "f" * 64, "seeds": {"s": 1}}
    assert pq.read_table(path).to_pandas().equals(frame)
    assert [p.name for p in path.parent.iterdir()] == ["t.parquet"]


def test_code_version_outside_git_is_unknown(tmp_path):
    assert provenance.code_version(tmp_path) == {"git_commit": None, "git_dirty": None}


def test_package_versions_name_the_simulator_stack():
    versions = provenance.package_versions()
    assert {"python", "numpy", "pandas", "pyarrow", "pybullet", "scipy"} <= set(versions)
