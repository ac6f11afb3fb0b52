"""Code stamps: one small file per set of source packages, rewritten only when their
content changes, so that a rule depends on one file instead of every source file.

A stamp records ``sources_sha256``: the SHA-256 (FIPS 180-4) over every source file of its
packages in path order, each as its path relative to the repository, a NUL, its byte
length, a NUL and its bytes (so no two file sets hash alike by concatenation). Snakemake
reruns a rule when an input is newer than its outputs; a stamp's modification time changes
exactly when the code it covers does (a touched or reverted-and-restored file reruns
nothing), independently of Snakemake's metadata in ``.snakemake/``.
"""

import hashlib
import json
from collections.abc import Iterable
from pathlib import Path

from provenance.parquet import atomic_write_bytes

SOURCE_SUFFIXES = (".py", ".c")
"""What a stamp covers: the Python sources and the C source of the compiled force kernel
(sim/native/forces.c; the built module is checked against it when loaded)."""


def source_files(root: Path, packages: Iterable[str], exclude: Iterable[str] = ()
                 ) -> list[str]:
    """The source files (``SOURCE_SUFFIXES``) of ``packages`` (directories relative to
    ``root``), without those under an ``exclude`` directory, as sorted POSIX paths relative
    to ``root``."""
    root = Path(root)
    skipped = tuple(f"{e.rstrip('/')}/" for e in exclude)
    files = {p.relative_to(root).as_posix() for package in packages
             for p in (root / package).rglob("*") if p.suffix in SOURCE_SUFFIXES
             and p.is_file()}
    return sorted(f for f in files if not f.startswith(skipped))


def sources_sha256(root: Path, files: Iterable[str]) -> str:
    """The content hash of ``files`` (paths relative to ``root``), as the module says."""
    digest = hashlib.sha256()
    for rel in sorted(files):
        data = (Path(root) / rel).read_bytes()
        digest.update(rel.encode("utf-8") + b"\0" + str(len(data)).encode() + b"\0" + data)
    return digest.hexdigest()


def refresh_code_stamp(path: Path, root: Path, packages: Iterable[str],
                       exclude: Iterable[str] = ()) -> bool:
    """Write the stamp of ``packages`` at ``path`` unless it already records their current
    hash; True if it was written."""
    files = source_files(root, packages, exclude)
    text = json.dumps({"packages": sorted(packages), "exclude": sorted(exclude),
                       "files": len(files), "sources_sha256": sources_sha256(root, files)},
                      indent=2, sort_keys=True) + "\n"
    path = Path(path)
    if path.is_file() and path.read_text(encoding="utf-8") == text:
        return False
    atomic_write_bytes(path, text.encode("utf-8"))
    return True
