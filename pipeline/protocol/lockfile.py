"""Reading and writing the project's two JSON locks, ``prereg.lock`` and ``stage2.lock``.

Both are JSON objects with a ``format`` field, written key-sorted with a two-space indent
and a final newline, atomically (a reader sees the old lock or the new one). A lock that
does not parse, or lacks a field it must have, is refused as a ``ProtocolError`` naming
the file and the field.
"""

import json
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any

import provenance
from pipeline.protocol.errors import ProtocolError


def read(path: Path, empty: Callable[[], dict[str, Any]], required: Iterable[str],
         what: str) -> dict[str, Any]:
    """The lock at ``path``, or ``empty()`` if there is none; refused if it is not a JSON
    object with every ``required`` field. ``what`` names the lock in the message."""
    path = Path(path)
    if not path.is_file():
        return empty()
    try:
        lock = json.loads(path.read_text(encoding="utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ProtocolError(str(path), "", f"{what} is not valid JSON", str(exc)) from exc
    if not isinstance(lock, dict):
        raise ProtocolError(str(path), "", f"{what} is not a JSON object")
    for key in required:
        if key not in lock:
            raise ProtocolError(str(path), key, "lock field missing")
    return lock


def write(path: Path, lock: dict[str, Any]) -> None:
    """Write ``lock`` at ``path`` (canonical layout, atomically)."""
    provenance.write_json(Path(path), lock)
