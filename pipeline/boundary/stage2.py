"""The stage-2 lock: the located confirmatory conditions, fixed once from stage-1 data.

``results/stage2.lock`` (JSON; ``pipeline.layout.STAGE2_LOCK``), published with the
results it governs::

    {"format": 1,
     "selections": {"<profile>/<selection id>": {
         "protocol_sha256": ..., "stage1_sha256": ..., "rule": {...},
         "chosen": {...} | null, "reason": ..., "code_version": {...}}}}

The first time a selection is made its entry is written; afterwards the same protocol
and the same stage-1 data give the same entry back (idempotent), and anything else is
refused: a changed stage-1 result, a changed rule, or a protocol re-freeze after the lock.
So the located condition cannot be re-picked after seeing stage-2 data (paper Sec. V
locates the boundary before the confirmatory runs at it). The lock holds no wall-clock
time: the DAG orders it (every stage-2 session spec depends on the stage-1 table whose
job writes the entry).

The stage-1 hash is over the *records* of the stage-1 run tables (values and column
names, rows in run-id order), not over Parquet bytes or provenance metadata, so a rerun
of the same sessions with the same code hashes equal and a changed record does not.
"""

import fcntl
import json
import math
from pathlib import Path
from typing import Any

import pandas as pd

import provenance
from pipeline.boundary.selection import Selection
from pipeline.protocol import located, lockfile
from pipeline.protocol.canonical import sha256_of
from pipeline.protocol.errors import ProtocolError


def json_safe(value: Any) -> Any:
    """A JSON-safe cell: NaN/NA → None, numpy scalars → Python, containers recursively."""
    if isinstance(value, list | tuple):
        return [json_safe(v) for v in value]
    if hasattr(value, "tolist") and not isinstance(value, str):
        return json_safe(value.tolist())
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return None
    if pd.api.types.is_scalar(value) and pd.isna(value):
        return None
    return value


def records_sha256(tables: dict[str, pd.DataFrame]) -> str:
    """SHA-256 of the stage-1 run tables' records, by study id (see module docstring)."""
    content = {}
    for study, frame in sorted(tables.items()):
        ordered = frame.sort_values("run_id", kind="stable")[sorted(frame.columns)]
        content[study] = {"columns": list(ordered.columns),
                          "rows": [[json_safe(v) for v in row]
                                   for row in ordered.itertuples(index=False)]}
    return sha256_of(content)


def lock_selection(path: Path, key: str, protocol_sha256: str, stage1_sha256: str,
                   selection: Selection) -> dict[str, Any]:
    """Write the entry for ``key`` in the lock at ``path`` the first time; return the
    locked entry. The read-modify-write holds an exclusive ``flock`` on a sibling file, so
    two boundary jobs of one invocation cannot lose each other's entry.

    Raises ``ProtocolError`` if ``key`` is locked with another protocol hash, stage-1
    hash or rule: the stage-2 conditions were fixed from other data.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    current = {"protocol_sha256": protocol_sha256, "stage1_sha256": stage1_sha256,
               **json.loads(json.dumps(selection.as_record(), default=json_safe))}
    with open(path.with_name(f".{path.name}.flock"), "w") as guard:
        fcntl.flock(guard, fcntl.LOCK_EX)
        lock = located.read_stage2_lock(path)
        entry = lock["selections"].get(key)
        if entry is not None:
            for name, rule in (
                    ("protocol_sha256", "protocol re-frozen after the stage-2 lock"),
                    ("stage1_sha256", "stage-1 result changed after the stage-2 lock"),
                    ("rule", "selection rule changed after the stage-2 lock")):
                if entry[name] != current[name]:
                    raise ProtocolError(str(path), f"selections.{key}.{name}", rule,
                                        f"locked {entry[name]!r}, now {current[name]!r}; "
                                        "the located conditions stand as locked")
            return entry
        entry = {**current, "code_version": provenance.code_version()}
        lock["selections"][key] = entry
        lockfile.write(path, lock)
    return entry
