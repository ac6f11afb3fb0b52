"""Provenance of every output: Parquet tables written atomically with a JSON provenance
dict and the content hash of their own records in their Arrow schema metadata, read back
verified (``parquet``, re-exported here); session specs written and read the same way
(``specs``); content hashes of records (``digest``) and of source code (``code``). Used
by the simulator's sessions and by every pipeline stage alike."""

from provenance.code import refresh_code_stamp
from provenance.parquet import (
    CONTENT_KEY,
    METADATA_KEY,
    PACKAGES,
    REPO_DIR,
    ProvenanceError,
    atomic_write_bytes,
    code_version,
    make,
    package_versions,
    read_frame,
    read_provenance,
    read_table,
    table_from_columns,
    table_from_records,
    write_json,
    write_table,
    written_content_sha256,
)
from provenance.specs import read_spec, write_spec

__all__ = [
    "CONTENT_KEY",
    "METADATA_KEY",
    "PACKAGES",
    "REPO_DIR",
    "ProvenanceError",
    "atomic_write_bytes",
    "code_version",
    "make",
    "package_versions",
    "read_frame",
    "read_provenance",
    "read_spec",
    "read_table",
    "refresh_code_stamp",
    "table_from_columns",
    "table_from_records",
    "write_json",
    "write_spec",
    "write_table",
    "written_content_sha256",
]
