"""Provenance of every output: one dict in the Arrow schema metadata of each Parquet.

Key ``dart_s.provenance`` (docs/interfaces.md, provenance metadata) holds JSON with the protocol
profile and hash, the code version (git commit and dirty flag), package versions and
the seeds that produced the data. The simulator's sessions (``python -m sim``) and every
pipeline stage write and read their tables through this one module.

Every table records the content hash of its own records (``content_sha256``:
``digest.arrow_sha256`` of the table as it reads back, metadata excluded), and
``read_table`` refuses a file whose records no longer hash to it, or that does not parse,
naming the file: an edited, truncated or replaced record is not used silently.
"""

from __future__ import annotations

import functools
import json
import math
import os
import platform as _platform
import subprocess
import sys
import tempfile
import types
from collections.abc import Mapping, Sequence
from importlib import metadata
from pathlib import Path
from typing import TYPE_CHECKING, Any

import pyarrow as pa
import pyarrow.parquet as pq

from provenance import digest

if TYPE_CHECKING:
    import pandas as pd

METADATA_KEY = b"dart_s.provenance"
PACKAGES = ("numpy", "scipy", "pandas", "pyarrow", "pybullet", "snakemake", "jsonschema",
            "pyyaml")
REPO_DIR = Path(__file__).resolve().parent.parent


CONTENT_KEY = "content_sha256"
"""Provenance key of a table's own content hash."""


class ProvenanceError(ValueError):
    """A Parquet file that does not parse, has no (or no JSON) provenance metadata, or whose
    records differ from the content hash its writer recorded; the message names the file."""


def code_version(repo: Path = REPO_DIR) -> dict[str, Any]:
    """Git commit and dirty flag of ``repo``; ``None`` for both outside a git checkout."""
    def git(*args: str) -> str | None:
        try:
            done = subprocess.run(["git", "-C", str(repo), *args], capture_output=True,
                                  text=True, check=True, timeout=30)
        except (OSError, subprocess.SubprocessError):
            return None
        return done.stdout.strip()

    inside = git("rev-parse", "--show-toplevel")
    if inside is None or Path(inside).resolve() != repo.resolve():
        return {"git_commit": None, "git_dirty": None}
    commit = git("rev-parse", "--verify", "--quiet", "HEAD")
    status = git("status", "--porcelain", "--untracked-files=normal")
    return {"git_commit": commit or None, "git_dirty": None if status is None else bool(status)}


def package_versions() -> dict[str, str | None]:
    """Installed versions of the packages that shape the data, plus Python's."""
    versions: dict[str, str | None] = {"python": _platform.python_version()}
    for name in PACKAGES:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = None
    return versions


def make(protocol, **extra: Any) -> dict[str, Any]:
    """The provenance dict of an output produced under ``protocol`` (any object with the
    ``profile`` and ``sha256`` of a loaded protocol)."""
    return {"protocol_profile": protocol.profile, "protocol_sha256": protocol.sha256,
            "code_version": code_version(), "packages": package_versions(), **extra}


def _atomic_replace(path: Path, write) -> None:
    """Call ``write(tmp)`` on a temp file beside ``path``, then rename it into place; the
    temp file is removed if writing fails, so a reader sees the old file or the new one."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.close(fd)
    try:
        write(tmp)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def atomic_write_bytes(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` atomically (temp file beside it, then rename)."""
    _atomic_replace(Path(path), lambda tmp: Path(tmp).write_bytes(data))


def write_json(path: Path, value: Any) -> None:
    """Write ``value`` at ``path`` as JSON (two-space indent, sorted keys, final newline),
    atomically: the form of session specs and of the locks."""
    text = json.dumps(value, indent=2, sort_keys=True) + "\n"
    atomic_write_bytes(Path(path), text.encode("utf-8"))


def written_content_sha256(table: pa.Table) -> str:
    """The content hash ``table`` will have once written: ``digest.arrow_sha256`` of it
    written to Parquet in memory and read back (the form every reader hashes)."""
    sink = pa.BufferOutputStream()
    pq.write_table(table, sink)
    return digest.arrow_sha256(digest.read_parquet(pa.BufferReader(sink.getvalue())))


def _column(values: list) -> pa.Array:
    """One column as ``pa.Table.from_pandas(pd.DataFrame(...))`` types it: strings as
    large_string, booleans as bool, numbers as int64 when all are integers and none is
    missing, else as double (also when every value is missing); anything else as Arrow
    infers it; a missing value (None or NaN) as null.  Arrow infers the type first (in C);
    in the three cases where pandas types differently the column is converted again with
    pandas' type (not cast: a cast imports ``pyarrow.compute``, a tenth of a second of a
    session process's start)."""
    array = pa.array(values, from_pandas=True)
    if pa.types.is_string(array.type):
        return pa.array(values, type=pa.large_string(), from_pandas=True)
    if pa.types.is_null(array.type) or (pa.types.is_int64(array.type) and array.null_count):
        return pa.array(values, type=pa.float64(), from_pandas=True)
    return array


class _PandasDeferred(types.ModuleType):
    """Stands in for pandas while pyarrow's Cython layer first looks for it: any use of it
    is an ImportError."""

    def __getattr__(self, name: str):
        raise ImportError("pandas is deferred in this process")


@functools.cache
def _pyarrow_without_pandas() -> None:
    """Keep pyarrow from importing pandas (0.6 s) in a process that has not imported it.

    pyarrow 26 imports pandas on its first conversion of a Python object twice over: its
    Cython layer (to ask whether the input is a pandas object) and its C++ layer (pandas'
    NA and NaT types, to recognise them as nulls). Both remember a failed import: so one
    conversion while pandas is a stand-in that raises ImportError, and one while
    ``import pandas`` fails outright (``sys.modules["pandas"] = None``), leave pyarrow
    taking inputs as not pandas. Our inputs are lists of Python and numpy scalars. Calls
    that need pandas (``from_pandas``, ``to_pandas``) still import it when made; only
    pandas' own NA scalar in a list is then not recognised.

    A no-op once pandas is imported, as in a session with selector runs (its tables are
    DataFrames), and after its first call (cached: pyarrow keeps what it learnt).
    tests/sim/test_cli.py checks a session process without pandas, tables equal to the
    pandas-built ones, and pandas working afterwards.
    """
    if "pandas" in sys.modules:
        return
    try:
        for stand_in in (_PandasDeferred("pandas"), None):
            sys.modules["pandas"] = stand_in
            try:
                pa.array([0.0])
            except ImportError:
                pass
    finally:
        del sys.modules["pandas"]


def table_from_columns(columns: Mapping[str, list]) -> pa.Table:
    """The Arrow table of equal-length column lists, typed as pandas would type a DataFrame
    of them (``_column``), without importing pandas (0.6 s of a session process's start)."""
    _pyarrow_without_pandas()
    return pa.table({name: _column(list(values)) for name, values in columns.items()})


def table_from_records(records: Sequence[Mapping[str, Any]]) -> pa.Table:
    """The Arrow table of ``records`` as ``pd.DataFrame(records)`` would make it: columns in
    order of first appearance, a key a record lacks as missing (null)."""
    names: dict[str, None] = {}
    for record in records:
        names.update(dict.fromkeys(record))
    return table_from_columns({k: [r.get(k, math.nan) for r in records] for k in names})


def write_table(frame: pd.DataFrame | pa.Table, path: Path, provenance: Mapping[str, Any]
                ) -> None:
    """Write ``frame`` (a DataFrame, or an Arrow table built by ``table_from_columns`` /
    ``table_from_records``) as Parquet with ``provenance`` and its content hash in its
    schema metadata, atomically."""
    table = frame if isinstance(frame, pa.Table) else pa.Table.from_pandas(frame,
                                                                        preserve_index=False)
    record = {**provenance, CONTENT_KEY: written_content_sha256(table)}
    meta = dict(table.schema.metadata or {})
    meta[METADATA_KEY] = json.dumps(record, sort_keys=True).encode("utf-8")
    table = table.replace_schema_metadata(meta)
    _atomic_replace(Path(path), lambda tmp: pq.write_table(table, tmp))


def _provenance_in(meta: Mapping[bytes, bytes] | None, path: Path) -> dict[str, Any]:
    raw = (meta or {}).get(METADATA_KEY)
    if raw is None:
        raise ProvenanceError(f"{path}: no provenance metadata ({METADATA_KEY.decode()})")
    try:
        return json.loads(raw)
    except ValueError as exc:
        raise ProvenanceError(f"{path}: provenance metadata is not JSON: {exc}") from exc


def read_provenance(path: Path) -> dict[str, Any]:
    """The provenance dict of a Parquet file written by ``write_table`` (records not
    read); ``ProvenanceError`` naming the file if it does not parse or has none."""
    try:
        meta = pq.read_schema(path).metadata
    except (OSError, pa.ArrowException) as exc:
        raise ProvenanceError(f"{path}: not a readable Parquet file: {exc}") from exc
    return _provenance_in(meta, path)


def read_table(path: Path) -> tuple[pa.Table, dict[str, Any]]:
    """The table at ``path`` and its provenance, its records verified against the content
    hash its writer recorded; ``ProvenanceError`` naming the file otherwise."""
    try:
        table = pq.read_table(path)
    except (OSError, pa.ArrowException) as exc:
        raise ProvenanceError(f"{path}: not a readable Parquet file: {exc}") from exc
    prov = _provenance_in(table.schema.metadata, path)
    recorded = prov.get(CONTENT_KEY)
    if recorded is None:
        raise ProvenanceError(f"{path}: no content hash recorded ({CONTENT_KEY})")
    found = digest.arrow_sha256(table)
    if found != recorded:
        raise ProvenanceError(f"{path}: content hash differs from the one recorded by its "
                              f"writer ({CONTENT_KEY} {recorded}, records now hash to {found})")
    return table, prov


def read_frame(path: Path) -> tuple[pd.DataFrame, dict[str, Any]]:
    """``read_table`` as a pandas DataFrame."""
    table, prov = read_table(path)
    return table.to_pandas(), prov
