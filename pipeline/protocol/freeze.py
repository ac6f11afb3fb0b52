"""Preregistration lock: ``protocol/prereg.lock`` (JSON).

Layout::

    {"format": 1,
     "canonical_form": "<how hashes are computed>",
     "profiles": {"<profile>": {"protocol_sha256": ..., "files": {"<rel>": sha256},
                               "code_version": {...}, "sequence": n}},
     "history": [{"sequence": n, "profile": ..., "protocol_sha256": ...,
                  "previous_sha256": ... | null, "changed": {"modified": [...],
                  "added": [...], "removed": [...]}, "code_version": {...},
                  "frozen_at_utc": ..., "reason": ...}, ...]}

The first freeze of a profile preregisters it; every later freeze of the same
profile is a deviation and is listed as such in the report.
"""

import datetime as _dt
import json
from pathlib import Path
from typing import Any

import provenance
from pipeline.protocol import design, loader, lockfile
from pipeline.protocol.errors import ProtocolError

LOCK_NAME = "prereg.lock"
CANONICAL_FORM = ("SHA-256 of UTF-8 JSON with sorted keys, separators ',' ':', no ASCII "
                  "escaping, of the parsed YAML; the protocol hash is over the mapping "
                  "{path relative to protocol/: parsed content} of the profile's files")


def lock_path(root: Path) -> Path:
    return Path(root) / LOCK_NAME


def read_lock(root: Path) -> dict[str, Any]:
    """The lock, or an empty one if none has been written."""
    return lockfile.read(lock_path(root), lambda: {"format": 1, "canonical_form": CANONICAL_FORM,
                                                   "profiles": {}, "history": []},
                         ("profiles", "history"), "lock")


def file_changes(frozen: dict[str, str], current: dict[str, str]) -> dict[str, list[str]]:
    """Files modified, added and removed between two per-file hash maps."""
    return {"modified": sorted(k for k in current if k in frozen and frozen[k] != current[k]),
            "added": sorted(k for k in current if k not in frozen),
            "removed": sorted(k for k in frozen if k not in current)}


def describe_changes(changes: dict[str, list[str]]) -> str:
    parts = [f"{kind}: {', '.join(files)}" for kind, files in changes.items() if files]
    return "; ".join(parts) or "no file differs (hash scheme changed)"


def freeze(root: Path = loader.PROTOCOL_DIR, profiles: list[str] | None = None,
           reason: str = "") -> list[dict[str, Any]]:
    """Validate and freeze ``profiles`` (all by default); return the new history entries.

    Every profile is loaded and design-checked before anything is written, so an
    invalid profile freezes nothing. A profile whose hash is unchanged is left alone.
    """
    root = Path(root)
    names = profiles or loader.available_profiles(root)
    loaded = [loader.load(name, root) for name in names]
    for proto in loaded:
        design.check(proto)
    lock = read_lock(root)
    version = provenance.code_version()
    now = _dt.datetime.now(_dt.UTC).replace(microsecond=0).isoformat()
    entries = []
    for proto in loaded:
        previous = lock["profiles"].get(proto.profile)
        if previous and previous["protocol_sha256"] == proto.sha256:
            continue
        sequence = len(lock["history"]) + 1
        entry = {"sequence": sequence, "profile": proto.profile,
                 "protocol_sha256": proto.sha256,
                 "previous_sha256": previous["protocol_sha256"] if previous else None,
                 "changed": file_changes(previous["files"] if previous else {},
                                         proto.file_hashes),
                 "code_version": version, "frozen_at_utc": now, "reason": reason}
        lock["history"].append(entry)
        lock["profiles"][proto.profile] = {"protocol_sha256": proto.sha256,
                                           "files": proto.file_hashes,
                                           "code_version": version, "sequence": sequence}
        entries.append(entry)
    lock["format"] = 1
    lock["canonical_form"] = CANONICAL_FORM
    if entries:
        lockfile.write(lock_path(root), lock)
    return entries


def verify(proto: loader.Protocol) -> dict[str, Any]:
    """Refuse a protocol that differs from its frozen version; return the lock entry."""
    path = str(lock_path(proto.root))
    lock = read_lock(proto.root)
    entry = lock["profiles"].get(proto.profile)
    if entry is None:
        raise ProtocolError(path, f"profiles.{proto.profile}", "profile was never frozen",
                            "run `make freeze` (python -m pipeline freeze) before running")
    if entry["protocol_sha256"] != proto.sha256:
        changes = file_changes(entry["files"], proto.file_hashes)
        raise ProtocolError(path, f"profiles.{proto.profile}.protocol_sha256",
                            "protocol differs from the frozen one",
                            f"{describe_changes(changes)}; revert, or re-freeze with "
                            "`make freeze` (recorded as a deviation)")
    return entry


def load_frozen(profile: str, root: Path = loader.PROTOCOL_DIR,
                stage2_lock: Path | None = None) -> loader.Protocol:
    """The profile, validated, refused unless it equals its frozen version and passes the
    design check: what every pipeline job runs under."""
    proto = loader.load(profile, root, stage2_lock=stage2_lock)
    verify(proto)
    design.check(proto)
    return proto


def stamp_content(proto: loader.Protocol) -> dict[str, Any]:
    """The protocol stamp: profile, hash, per-file hashes and the design-check rows."""
    return {"profile": proto.profile, "protocol_sha256": proto.sha256,
            "files": proto.file_hashes, "design": design.design_rows(proto)}


def refresh_stamp(proto: loader.Protocol, path: Path) -> bool:
    """Write the stamp at ``path`` unless it already records this protocol hash.

    Every data job depends on the stamp, so rewriting it (after a re-freeze, or a revert
    to an earlier freeze) makes the whole DAG rerun by modification time, without relying
    on Snakemake's metadata; an unchanged protocol leaves it, and everything, untouched.
    Returns True if the stamp was written.
    """
    path = Path(path)
    if path.is_file():
        try:
            if json.loads(path.read_text(encoding="utf-8")).get("protocol_sha256") == \
                    proto.sha256:
                return False
        except ValueError:
            pass
    text = json.dumps(stamp_content(proto), indent=2, sort_keys=True) + "\n"
    provenance.atomic_write_bytes(path, text.encode("utf-8"))
    return True


def deviations(root: Path, profile: str) -> list[dict[str, Any]]:
    """Every freeze of ``profile`` after its first (the preregistration)."""
    history = [e for e in read_lock(root)["history"] if e["profile"] == profile]
    return history[1:]
