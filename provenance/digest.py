"""Content hashes of outputs: what a record *holds*, independent of how it was written.

``table_sha256`` hashes a Parquet table's data (column names, types and values, in row
order) and not its schema metadata, so the same records written by another commit, with
another provenance dict, hash equal, and a changed value does not. ``spec_sha256`` hashes
a session spec's ``session`` and ``runs`` (what the simulator is asked to do), not its
provenance. Both are SHA-256 (FIPS 180-4) in lowercase hex.
"""

import hashlib
import json
from pathlib import Path
from typing import Any

import pyarrow as pa
import pyarrow.parquet as pq


def arrow_sha256(table: pa.Table) -> str:
    """SHA-256 of the Arrow IPC stream of ``table`` with its schema metadata removed and its
    chunks combined. The byte form depends on how the arrays' buffers were built, so it is
    taken of tables as the pinned pyarrow reads them from Parquet (``table_sha256``; the
    writer hashes its table read back, ``provenance.write_table``)."""
    table = table.replace_schema_metadata(None).combine_chunks()
    sink = pa.BufferOutputStream()
    with pa.ipc.new_stream(sink, table.schema) as writer:
        writer.write_table(table)
    return hashlib.sha256(sink.getvalue().to_pybytes()).hexdigest()


def read_parquet(source) -> pa.Table:
    """The whole Parquet table at ``source`` (a path or a buffer) as every hash takes it:
    read by ``pq.ParquetFile``, which gives the arrays ``pq.read_table`` gives (the same
    hash for every record of the default profile) without importing ``pyarrow.dataset``,
    so that a session process writing its records does not pay that import."""
    with pq.ParquetFile(source) as parquet:
        return parquet.read()


def table_sha256(path: Path) -> str:
    """The content hash of the Parquet table at ``path`` (``arrow_sha256`` of it as read,
    ``read_parquet``)."""
    return arrow_sha256(read_parquet(path))


def spec_sha256(spec: dict[str, Any]) -> str:
    """SHA-256 of a session spec's ``session`` and ``runs`` as canonical JSON (sorted keys,
    no whitespace, UTF-8)."""
    content = {"session": spec["session"], "runs": spec["runs"]}
    text = json.dumps(content, sort_keys=True, separators=(",", ":"), ensure_ascii=False)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def result_fingerprints(results: Path) -> dict[str, str]:
    """Relative path -> content hash of every Parquet table and session spec under
    ``results`` (logs, the report and images excluded)."""
    results = Path(results)
    out = {}
    for path in sorted(results.rglob("*.parquet")):
        out[path.relative_to(results).as_posix()] = table_sha256(path)
    for path in sorted((results / "specs").rglob("*.json")):
        spec = json.loads(path.read_text(encoding="utf-8"))
        out[path.relative_to(results).as_posix()] = spec_sha256(spec)
    return dict(sorted(out.items()))
