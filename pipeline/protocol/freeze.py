"""Preregistration lock: ``protocol/prereg.lock`` (JSON).

Layout::

    {"format": 1,
     "canonical_form": "<how hashes are computed>",
     "profiles": {"<profile>": {"protocol_sha256": ..., "files": {"<rel>": sha256},
                               "code_version": {...}, "sequence": n}},
     "history": [{"sequence": n, "profile": ..., "protocol_sha256": ...,
                  "previous_sha256": ... | null, "previous_entry_sha256": ... | null,
                  "files_sha256": ... | null, "changed": {"modified": [...],
                  "added": [...], "removed": [...]}, "code_version": {...},
                  "frozen_at_utc": ..., "reason": ..., "entry_sha256": ...}, ...]}

The first freeze of a profile preregisters it; every later freeze of the same
profile is a deviation and is listed as such in the report.

The history is an append-only hash chain per profile (:func:`check_lock`, run whenever
the lock is read): ``entry_sha256`` is the canonical hash of the entry without it;
``previous_sha256`` and ``previous_entry_sha256`` repeat the ``protocol_sha256`` and
``entry_sha256`` of the profile's previous entry (null in its first); ``files_sha256`` is
the canonical hash of the per-file map frozen with the entry, so ``profiles[p]`` must
agree with ``p``'s last entry. Sequences strictly increase through the file (they are
global to it and may have gaps). An entry edited, deleted or moved, a per-file hash
garbled, or a profile entry out of step with its history is refused naming the field.
In a git checkout the history must also begin with the committed lock's history
(:func:`check_committed`), so even a consistently rehashed rewrite is refused.
"""

import datetime as _dt
import json
import re
import subprocess
from pathlib import Path
from typing import Any

import provenance
from pipeline.protocol import design, loader, lockfile
from pipeline.protocol.canonical import sha256_of
from pipeline.protocol.errors import ProtocolError

LOCK_NAME = "prereg.lock"
CANONICAL_FORM = ("SHA-256 of UTF-8 JSON with sorted keys, separators ',' ':', no ASCII "
                  "escaping, of the parsed YAML; the protocol hash is over the mapping "
                  "{path relative to protocol/: parsed content} of the profile's files")


def lock_path(root: Path) -> Path:
    return Path(root) / LOCK_NAME


def _empty_lock() -> dict[str, Any]:
    return {"format": 1, "canonical_form": CANONICAL_FORM, "profiles": {}, "history": []}


def read_lock(root: Path) -> dict[str, Any]:
    """The lock, checked whole (:func:`check_lock`) and against the committed one
    (:func:`check_committed`), or an empty one if none was written."""
    path = lock_path(root)
    lock = lockfile.read(path, _empty_lock, ("profiles", "history"), "lock")
    check_lock(lock, path)
    check_committed(lock, path)
    return lock


def committed_lock(path: Path) -> dict[str, Any] | None:
    """The lock at ``path`` as committed at git ``HEAD``; None where there is none to compare
    with (not a git checkout, git not installed, the lock not committed, or its committed
    text not a JSON object)."""
    path = Path(path)
    try:
        shown = subprocess.run(["git", "-C", str(path.parent), "show", f"HEAD:./{path.name}"],
                               capture_output=True, timeout=30)
    except (OSError, subprocess.SubprocessError):
        return None
    if shown.returncode != 0:
        return None
    try:
        lock = json.loads(shown.stdout.decode("utf-8"))
    except ValueError:
        return None
    return lock if isinstance(lock, dict) else None


def check_committed(lock: dict[str, Any], path: Path | str) -> None:
    """Refuse a lock whose history does not begin with the committed lock's history.

    The committed history (git ``HEAD``, :func:`committed_lock`) may only be extended: a
    new freeze appends an entry, and nothing committed is rewritten, deleted or reordered,
    even as a consistent new chain (which :func:`check_lock` alone cannot tell from the
    original). Outside a git checkout only the chain is checked."""
    committed = committed_lock(Path(path))
    history = committed.get("history") if committed else None
    if not isinstance(history, list):
        return
    current = lock["history"]
    for i, entry in enumerate(history):
        if i >= len(current) or current[i] != entry:
            sequence = entry.get("sequence") if isinstance(entry, dict) else None
            what = "is missing" if i >= len(current) else "differs"
            raise ProtocolError(str(path), f"history[{i}]", ALTERED,
                                f"the committed lock's entry {i} (sequence {sequence}) "
                                f"{what} here: the committed history was rewritten; "
                                f"{_RESTORE}")


ALTERED = "deviation record altered"
"""The rule of every refusal of a history or profile entry that is out of its chain."""

MALFORMED = "lock field malformed"

_SHA256 = re.compile(r"[0-9a-f]{64}")
_CHAIN_FIELDS = ("previous_entry_sha256", "files_sha256", "entry_sha256")
_RESTORE = "the history is append-only; restore prereg.lock from version control"


def entry_hash(entry: dict[str, Any]) -> str:
    """The ``entry_sha256`` of a history entry: canonical hash of it without that field."""
    return sha256_of({k: v for k, v in entry.items() if k != "entry_sha256"})


def files_hash(files: dict[str, str]) -> str:
    """The ``files_sha256`` of a per-file hash map (canonical JSON: sorted by path)."""
    return sha256_of(files)


def _is_sha256(value: Any) -> bool:
    return isinstance(value, str) and _SHA256.fullmatch(value) is not None


def _is_sequence(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and value >= 1


def _check_shape(path: str, field: str, value: dict[str, Any],
                 checks: dict[str, tuple[Any, str]]) -> None:
    """Refuse ``value`` unless a mapping whose every key in ``checks`` passes its test."""
    if not isinstance(value, dict):
        raise ProtocolError(path, field, MALFORMED, "not a JSON object")
    for key, (test, wanted) in checks.items():
        if key not in value:
            raise ProtocolError(path, f"{field}.{key}", "lock field missing", wanted)
        if not test(value[key]):
            raise ProtocolError(path, f"{field}.{key}", MALFORMED,
                                f"{value[key]!r} is not {wanted}")


_HEX = (_is_sha256, "a SHA-256 (64 lowercase hex digits)")
_HEX_OR_NULL = (lambda v: v is None or _is_sha256(v), "a SHA-256 or null")
_OBJECT = (lambda v: isinstance(v, dict), "a JSON object")
_TEXT = (lambda v: isinstance(v, str), "a string")
_ENTRY_SHAPE = {
    "sequence": (_is_sequence, "a positive integer"),
    "profile": (lambda v: isinstance(v, str) and v != "", "a profile name"),
    "protocol_sha256": _HEX, "previous_sha256": _HEX_OR_NULL,
    "previous_entry_sha256": _HEX_OR_NULL, "files_sha256": _HEX_OR_NULL,
    "entry_sha256": _HEX,
    "changed": (lambda v: isinstance(v, dict) and set(v) == {"modified", "added", "removed"}
                and all(isinstance(f, list) and all(isinstance(x, str) for x in f)
                        for f in v.values()),
                "{modified, added, removed} lists of paths"),
    "code_version": _OBJECT, "frozen_at_utc": _TEXT, "reason": _TEXT,
}
_PROFILE_SHAPE = {"protocol_sha256": _HEX, "files": _OBJECT, "code_version": _OBJECT,
                  "sequence": (_is_sequence, "a positive integer")}


def check_lock(lock: dict[str, Any], path: Path | str) -> None:
    """Refuse a lock whose history is not an intact chain or whose profiles disagree with it.

    Checked: ``history`` is a list of well-formed entries with strictly increasing
    ``sequence``; each entry's ``entry_sha256`` is its hash (nothing was edited); each
    entry's ``previous_sha256`` / ``previous_entry_sha256`` are those of the previous entry
    of its profile, null only in its first (nothing was deleted or moved); ``profiles``
    names exactly the profiles of the history, and each agrees with its last entry
    (``sequence``, ``protocol_sha256``, ``code_version``, and ``files`` hashing to its
    ``files_sha256``, every per-file hash 64 lowercase hex digits).
    """
    path = str(path)
    history, profiles = lock.get("history"), lock.get("profiles")
    if not isinstance(history, list):
        raise ProtocolError(path, "history", MALFORMED, "not a list of freezes")
    if not isinstance(profiles, dict):
        raise ProtocolError(path, "profiles", MALFORMED, "not a JSON object")
    last: dict[str, tuple[int, dict[str, Any]]] = {}
    sequence = 0
    for i, entry in enumerate(history):
        field = f"history[{i}]"
        _check_shape(path, field, entry, _ENTRY_SHAPE)
        if entry["sequence"] <= sequence:
            raise ProtocolError(path, f"{field}.sequence", ALTERED,
                                f"sequence {entry['sequence']} follows {sequence}: entries "
                                f"were reordered or rewritten; {_RESTORE}")
        sequence = entry["sequence"]
        if entry["entry_sha256"] != entry_hash(entry):
            raise ProtocolError(path, f"{field}.entry_sha256", ALTERED,
                                f"the entry (sequence {sequence}) hashes to "
                                f"{entry_hash(entry)}, not to its entry_sha256: it was "
                                f"edited after it was written; {_RESTORE}")
        profile = entry["profile"]
        prior = last.get(profile)
        want_entry = prior[1]["entry_sha256"] if prior else None
        want_protocol = prior[1]["protocol_sha256"] if prior else None
        where = (f"history[{prior[0]}] (sequence {prior[1]['sequence']})" if prior
                 else "no earlier entry")
        for key, want in (("previous_entry_sha256", want_entry),
                          ("previous_sha256", want_protocol)):
            if entry[key] != want:
                raise ProtocolError(path, f"{field}.{key}", ALTERED,
                                    f"profile {profile!r} sequence {sequence} chains to "
                                    f"{entry[key]}, but its previous entry is {where} "
                                    f"({want}): an entry of the profile was deleted or "
                                    f"moved; {_RESTORE}")
        last[profile] = (i, entry)
    for name in sorted(set(profiles) | set(last)):
        field = f"profiles.{name}"
        if name not in profiles:
            raise ProtocolError(path, field, ALTERED,
                                f"the history freezes {name!r} but profiles has no entry")
        if name not in last:
            raise ProtocolError(path, field, ALTERED,
                                f"{name!r} has no history entry (its preregistration and "
                                f"deviations were deleted); {_RESTORE}")
        frozen = profiles[name]
        _check_shape(path, field, frozen, _PROFILE_SHAPE)
        for rel, digest in frozen["files"].items():
            if not _is_sha256(digest):
                raise ProtocolError(path, f"{field}.files.{rel}", MALFORMED,
                                    f"{digest!r} is not a SHA-256 (64 lowercase hex digits)")
        i, entry = last[name]
        for key in ("sequence", "protocol_sha256", "code_version"):
            if frozen[key] != entry[key]:
                raise ProtocolError(path, f"{field}.{key}", ALTERED,
                                    f"{frozen[key]!r} differs from the last history entry "
                                    f"of the profile, history[{i}] ({entry[key]!r})")
        if files_hash(frozen["files"]) != entry["files_sha256"]:
            raise ProtocolError(path, f"{field}.files", ALTERED,
                                f"the per-file hashes hash to {files_hash(frozen['files'])}, "
                                f"not to files_sha256 of history[{i}] "
                                f"({entry['files_sha256']}); {_RESTORE}")


def migrate_to_chain(lock: dict[str, Any], path: Path | str) -> dict[str, Any]:
    """One-off migration (2026-12-17) of a lock written before the chain fields.

    Adds ``previous_entry_sha256``, ``files_sha256`` and ``entry_sha256`` to every history
    entry, in order, leaving every existing field as it is. ``files_sha256`` is the hash of
    ``profiles[p].files`` for the last entry of each profile and null for earlier ones,
    whose per-file maps the old lock did not keep. The result is checked whole
    (:func:`check_lock`), so a history that did not chain by ``previous_sha256`` is refused
    rather than sealed. Refused if an entry already has a chain field.
    """
    lock = json.loads(json.dumps(lock))
    history = lock.get("history")
    if not isinstance(history, list) or not isinstance(lock.get("profiles"), dict):
        raise ProtocolError(str(path), "history", MALFORMED, "not a lock to migrate")
    last_index = {e.get("profile"): i for i, e in enumerate(history) if isinstance(e, dict)}
    previous: dict[str, str] = {}
    for i, entry in enumerate(history):
        present = [k for k in _CHAIN_FIELDS if isinstance(entry, dict) and k in entry]
        if not isinstance(entry, dict) or present:
            raise ProtocolError(str(path), f"history[{i}]", "lock already migrated",
                                f"has {', '.join(present) or 'no object'}")
        profile = entry.get("profile")
        frozen = lock["profiles"].get(profile)
        entry["previous_entry_sha256"] = previous.get(profile)
        entry["files_sha256"] = (files_hash(frozen["files"]) if last_index[profile] == i
                                 and isinstance(frozen, dict)
                                 and isinstance(frozen.get("files"), dict) else None)
        entry["entry_sha256"] = entry_hash(entry)
        previous[profile] = entry["entry_sha256"]
    check_lock(lock, path)
    return lock


def migrate_lock_file(path: Path) -> None:
    """Rewrite the lock at ``path`` with :func:`migrate_to_chain` (run once per lock)."""
    lock = lockfile.read(Path(path), _empty_lock, ("profiles", "history"), "lock")
    lockfile.write(Path(path), migrate_to_chain(lock, path))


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

    Every profile is loaded and design-checked, and the existing lock checked whole
    (:func:`check_lock`), before anything is written, so an invalid profile or an altered
    deviation record freezes nothing. A profile whose hash is unchanged is left alone. A new
    entry's sequence follows the highest in the lock and chains to the profile's last entry.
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
        prior = next((e for e in reversed(lock["history"]) if e["profile"] == proto.profile),
                     None)
        sequence = max((e["sequence"] for e in lock["history"]), default=0) + 1
        entry = {"sequence": sequence, "profile": proto.profile,
                 "protocol_sha256": proto.sha256,
                 "previous_sha256": previous["protocol_sha256"] if previous else None,
                 "previous_entry_sha256": prior["entry_sha256"] if prior else None,
                 "files_sha256": files_hash(proto.file_hashes),
                 "changed": file_changes(previous["files"] if previous else {},
                                         proto.file_hashes),
                 "code_version": version, "frozen_at_utc": now, "reason": reason}
        entry["entry_sha256"] = entry_hash(entry)
        lock["history"].append(entry)
        lock["profiles"][proto.profile] = {"protocol_sha256": proto.sha256,
                                           "files": proto.file_hashes,
                                           "code_version": version, "sequence": sequence}
        entries.append(entry)
    lock["format"] = 1
    lock["canonical_form"] = CANONICAL_FORM
    if entries:
        check_lock(lock, lock_path(root))
        lockfile.write(lock_path(root), lock)
    return entries


def verify(proto: loader.Protocol) -> dict[str, Any]:
    """Refuse a protocol that differs from its frozen version, or a lock whose deviation
    record does not check (:func:`check_lock`); return the lock's profile entry."""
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
                stage2_lock: Path | None = None, revalidate: bool = True) -> loader.Protocol:
    """The profile, validated, refused unless it equals its frozen version and passes the
    design check: what every pipeline job runs under.

    The frozen-version check comes first: a protocol edited without a re-freeze also
    disagrees with every stage-2 lock entry, and the refusal must name the edited file, not
    blame the lock.

    ``revalidate=False`` (the workflow's jobs, thousands per profile) verifies the protocol by
    its frozen hash instead of re-validating it: the files are parsed strictly and their
    hash must equal the frozen one, which the workflow validated and design-checked with
    this code when it was parsed (``workflow/rules/protocol.smk``), before any job."""
    proto = loader.load(profile, root, validate=revalidate)
    verify(proto)
    if stage2_lock is not None:
        proto = loader.with_stage2_lock(proto, stage2_lock)
    if revalidate:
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


def profile_history(root: Path, profile: str) -> list[dict[str, Any]]:
    """Every freeze of ``profile``, oldest first (empty if it was never frozen)."""
    return [e for e in read_lock(root)["history"] if e["profile"] == profile]


def deviations(root: Path, profile: str) -> list[dict[str, Any]]:
    """Every freeze of ``profile`` after its first (the preregistration)."""
    return profile_history(root, profile)[1:]


def frozen_entry(protocol) -> dict:
    """The lock entry the protocol matches (``freeze.verify``), with its UTC time."""
    entry = verify(protocol)
    frozen = next((e for e in profile_history(protocol.root, protocol.profile)
                   if e["sequence"] == entry["sequence"]), None)
    return frozen or {"sequence": entry["sequence"], "frozen_at_utc": "-", "reason": "",
                      "code_version": entry.get("code_version", "-")}
