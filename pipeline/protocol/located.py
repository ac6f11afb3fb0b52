"""Located conditions: stage 2 of boundary location (paper Sec. V; docs/protocol.md).

A study condition may read ``{id: located, located_from: <boundary study>}`` instead of
naming a terrain and a speed. It then takes the terrain (with overrides) and the entry
speed of the stage-1 condition that the boundary study's preregistered selection rule
chose, as fixed in the stage-2 lock (``results/stage2.lock``) under ``<profile>/<boundary study>``
(``pipeline.boundary.stage2``). Its status is one of

- ``resolved``: the lock entry chose a condition; the located condition runs there;
- ``none``: the rule found no eligible point (a legitimate stage-1 outcome); the condition
  is dropped and its contrasts are reported as not run, with the lock's reason;
- ``pending``: stage 1 is not locked yet; the invocation builds stage 1 only and the next
  one stage 2 (`make run` runs two), and nothing may analyse the condition before.

The protocol hash stays over the protocol files and seeds over the condition *id*, so the
stage-1 outcome cannot steer seeds. A lock entry written under another protocol hash is
refused (the protocol was re-frozen after the lock).
"""

from collections.abc import Mapping
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from pipeline.protocol import lockfile
from pipeline.protocol.errors import ProtocolError
from pipeline.protocol.model import Condition

RESOLVED, NO_POINT, PENDING = "resolved", "none", "pending"


@dataclass(frozen=True)
class Located:
    """The stage-2 state of one located condition of one study."""

    study: str
    condition: str                 # the located condition's id in ``study``
    source: str                    # the stage-1 boundary study it is located from
    status: str                    # RESOLVED, NO_POINT or PENDING
    reason: str                    # the lock's reason, or why it is pending
    stage1_condition: str | None   # the chosen condition of ``source`` (RESOLVED only)
    stage1_sha256: str | None      # the stage-1 records hash the lock holds

    def as_record(self) -> dict[str, Any]:
        return {"source": self.source, "status": self.status, "reason": self.reason,
                "stage1_condition": self.stage1_condition,
                "stage1_sha256": self.stage1_sha256}


def read_stage2_lock(path: Path | None) -> dict[str, Any]:
    """The stage-2 lock at ``path`` (``pipeline.boundary.stage2`` writes it), or an empty
    one if there is none or ``path`` is None."""
    empty = {"format": 1, "selections": {}}
    if path is None:
        return empty
    return lockfile.read(Path(path), lambda: empty, ("selections",), "stage-2 lock")


def is_located(condition: Mapping) -> bool:
    """Whether a condition as parsed (a study file's mapping) is a located one."""
    return "located_from" in condition


def lock_key(profile: str, source: str) -> str:
    """The stage-2 lock key of a boundary study's selection."""
    return f"{profile}/{source}"


def check_source(protocol, study_id: str, index: int) -> str:
    """The boundary study a located condition names; refused unless it is another study of
    the profile with a ``boundary`` block."""
    study = protocol.declared_studies[study_id]
    source = study.conditions[index].located_from
    file = protocol.path(f"studies/{study_id}.yaml")
    where = f"conditions[{index}].located_from"
    if source == study_id:
        raise ProtocolError(file, where, "a study cannot be located from itself",
                            f"'{source}' is this study")
    if source not in protocol.declared_studies:
        raise ProtocolError(file, where, "unknown study",
                            f"'{source}' is not a study of profile '{protocol.profile}'")
    if protocol.declared_studies[source].boundary is None:
        raise ProtocolError(file, where, "not a boundary study",
                            f"'{source}' has no boundary block (stage-1 selection rule)")
    return source


def resolve(protocol, selections: Mapping[str, Any]) -> dict[tuple[str, str], Located]:
    """(study, condition) -> ``Located`` for every located condition of the profile, from
    the stage-2 lock's ``selections``. Raises ``ProtocolError`` for an entry locked under
    another protocol hash or naming a condition the boundary study does not have."""
    out = {}
    for study_id, study in protocol.declared_studies.items():
        for index, condition in enumerate(study.conditions):
            if not condition.is_located:
                continue
            source = check_source(protocol, study_id, index)
            key = lock_key(protocol.profile, source)
            entry = selections.get(key)
            if entry is None:
                out[study_id, condition.id] = Located(
                    study_id, condition.id, source, PENDING,
                    f"stage 1 '{source}' is not locked yet (the stage-2 lock has no "
                    f"entry '{key}')", None, None)
                continue
            _check_entry(protocol, key, entry, source)
            chosen = entry["chosen"]
            out[study_id, condition.id] = Located(
                study_id, condition.id, source,
                RESOLVED if chosen is not None else NO_POINT, entry["reason"],
                chosen["condition"] if chosen is not None else None, entry["stage1_sha256"])
    return out


def _check_entry(protocol, key: str, entry: Mapping, source: str) -> None:
    lock = str(protocol.stage2_lock)
    if entry["protocol_sha256"] != protocol.sha256:
        raise ProtocolError(lock, f"selections.{key}.protocol_sha256",
                            "protocol re-frozen after the stage-2 lock",
                            f"locked under {entry['protocol_sha256']}, now {protocol.sha256}; "
                            "removing the entry reruns stage 1 and is a deviation to record")
    chosen = entry["chosen"]
    conditions = set(protocol.declared_studies[source].condition_ids)
    if chosen is not None and chosen.get("condition") not in conditions:
        raise ProtocolError(lock, f"selections.{key}.chosen.condition", "unknown condition",
                            f"{chosen.get('condition')!r} is not a condition of '{source}'")


def resolved_conditions(protocol, study_id: str,
                        located: Mapping[tuple[str, str], Located]) -> list[Condition]:
    """The conditions a study runs: declared ones as they are; a resolved located one with
    the chosen stage-1 condition's terrain, overrides and speed (and ``located_from`` and
    ``stage1_condition``); a pending or point-less located one left out."""
    out = []
    for condition in protocol.declared_studies[study_id].conditions:
        if not condition.is_located:
            out.append(condition)
            continue
        state = located[study_id, condition.id]
        if state.status != RESOLVED:
            continue
        stage1 = protocol.declared_studies[state.source].condition(state.stage1_condition)
        out.append(replace(stage1, id=condition.id, located_from=state.source,
                           stage1_condition=state.stage1_condition))
    return out


def of_study(located: Mapping[tuple[str, str], Located], study_id: str) -> dict[str, Located]:
    """Condition id -> ``Located`` of one study's located conditions."""
    return {cond: state for (study, cond), state in located.items() if study == study_id}
