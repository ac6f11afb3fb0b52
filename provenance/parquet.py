"""Provenance of every output: one dict in the Arrow schema metadata of each Parquet.

Key ``dart_s.provenance`` (docs/interfaces.md, provenance metadata) holds JSON with the protocol
profile and hash, the code version (git commit and dirty flag), package versions and
the seeds that produced the data. The simulator's sessions (``python -m sim``) and every
pipeline stage write and read their tables through this one module.
"""

import json
import os
import platform as _platform
import subprocess
import tempfile
from collections.abc import Mapping
from importlib import metadata
from pathlib import Path
from typing import Any

import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

METADATA_KEY = b"dart_s.provenance"
PACKAGES = ("numpy", "scipy", "pandas", "pyarrow", "pybullet", "snakemake", "jsonschema",
            "pyyaml")
REPO_DIR = Path(__file__).resolve().parent.parent


class ProvenanceError(ValueError):
    """A Parquet file whose provenance metadata is missing or not JSON, named by path."""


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


def write_table(frame: pd.DataFrame, path: Path, provenance: Mapping[str, Any]) -> None:
    """Write ``frame`` as Parquet with ``provenance`` in its schema metadata, atomically."""
    table = pa.Table.from_pandas(frame, preserve_index=False)
    meta = dict(table.schema.metadata or {})
    meta[METADATA_KEY] = json.dumps(dict(provenance), sort_keys=True).encode("utf-8")
    table = table.replace_schema_metadata(meta)
    _atomic_replace(Path(path), lambda tmp: pq.write_table(table, tmp))


def read_provenance(path: Path) -> dict[str, Any]:
    """The provenance dict of a Parquet file written by ``write_table``; ``ProvenanceError``
    naming the file if it has none or it is not JSON."""
    meta = pq.read_schema(path).metadata or {}
    raw = meta.get(METADATA_KEY)
    if raw is None:
        raise ProvenanceError(f"{path}: no provenance metadata ({METADATA_KEY.decode()})")
    try:
        return json.loads(raw)
    except ValueError as exc:
        raise ProvenanceError(f"{path}: provenance metadata is not JSON: {exc}") from exc
