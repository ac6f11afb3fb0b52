"""Provenance of every output: Parquet tables written atomically with a JSON provenance
dict in their Arrow schema metadata (``parquet``, re-exported here), used by the
simulator's sessions and by every pipeline stage alike."""

from provenance.parquet import (
    METADATA_KEY,
    PACKAGES,
    REPO_DIR,
    atomic_write_bytes,
    code_version,
    make,
    package_versions,
    read_provenance,
    write_json,
    write_table,
)

__all__ = [
    "METADATA_KEY",
    "PACKAGES",
    "REPO_DIR",
    "atomic_write_bytes",
    "code_version",
    "make",
    "package_versions",
    "read_provenance",
    "write_json",
    "write_table",
]
