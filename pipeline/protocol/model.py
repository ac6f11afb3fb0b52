"""The protocol as typed, frozen objects, built once at load from validated documents.

``pipeline.protocol.loader`` parses each file, validates it against its JSON Schema and the
semantic rules (``pipeline.protocol.rules``), then builds these objects; no code outside
the loader and the rules reads the parsed YAML. Field names are those of the protocol
files (docs/protocol.md), so ``study.pairs_per_session`` is the file's
``pairs_per_session``. Open-ended parameter trees (controller params, vehicle and terrain
overrides, the selection rule's fields) are ``FrozenMap``: read-only, and a plain ``dict``
again when deep-copied, so they merge and serialise as the session spec needs.
"""

import copy
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any


class FrozenMap(dict):
    """A read-only ``dict`` (nested values frozen too). JSON encodes it as a dict, and
    ``copy.deepcopy`` returns a plain, mutable ``dict`` deep copy."""

    def _refuse(self, *args: Any, **kwargs: Any):
        raise TypeError("protocol values are read-only (FrozenMap)")

    __setitem__ = __delitem__ = _refuse
    clear = pop = popitem = setdefault = update = _refuse
    __ior__ = _refuse

    def __deepcopy__(self, memo: dict) -> dict:
        return {k: copy.deepcopy(v, memo) for k, v in self.items()}

    def __copy__(self) -> dict:
        return dict(self)

    def __reduce__(self):
        return (dict, (dict(self),))

    __hash__ = None  # mutable-looking mappings are not hashable


def freeze(value: Any) -> Any:
    """``value`` with every mapping a ``FrozenMap`` and every list a tuple."""
    if isinstance(value, Mapping):
        return FrozenMap({k: freeze(v) for k, v in value.items()})
    if isinstance(value, list | tuple):
        return tuple(freeze(v) for v in value)
    return value


def thaw(value: Any) -> Any:
    """The plain-JSON form of a frozen value: dicts and lists again."""
    if isinstance(value, Mapping):
        return {k: thaw(v) for k, v in value.items()}
    if isinstance(value, tuple | list):
        return [thaw(v) for v in value]
    return value


def _map(doc: Mapping, key: str) -> FrozenMap | None:
    return freeze(doc[key]) if key in doc else None


@dataclass(frozen=True)
class Controller:
    """One controller of ``controllers.yaml``: ground action, airborne law, speed gate
    (paper Sec. III-C, IV) and its default params."""

    id: str
    description: str
    action: str
    airborne: str
    speed_gate: bool
    params: FrozenMap

    @classmethod
    def from_doc(cls, controller_id: str, doc: Mapping) -> "Controller":
        return cls(controller_id, doc.get("description", ""), doc["action"], doc["airborne"],
                   bool(doc["speed_gate"]), freeze(doc.get("params", {})))


@dataclass(frozen=True)
class Arm:
    """One arm of a study: a controller of ``controllers.yaml`` and the params merged over
    the controller's own."""

    id: str
    controller: str
    params: FrozenMap

    @classmethod
    def from_doc(cls, doc: Mapping) -> "Arm":
        return cls(doc["id"], doc["controller"], freeze(doc.get("params", {})))


@dataclass(frozen=True)
class Condition:
    """One condition of a study: a terrain profile of ``terrain.yaml`` (with overrides) at
    an entry speed, or a located condition (``located_from`` a boundary study) whose
    terrain and speed the stage-2 lock fixes (``pipeline.protocol.located``); a resolved
    located condition carries both, and the stage-1 condition it took them from."""

    id: str
    terrain: str | None = None
    entry_speed_mps: float | None = None
    terrain_overrides: FrozenMap | None = None
    located_from: str | None = None
    stage1_condition: str | None = None

    @property
    def is_located(self) -> bool:
        return self.located_from is not None

    @classmethod
    def from_doc(cls, doc: Mapping) -> "Condition":
        return cls(doc["id"], doc.get("terrain"), doc.get("entry_speed_mps"),
                   _map(doc, "terrain_overrides"), doc.get("located_from"))


@dataclass(frozen=True)
class OutcomeRule:
    """A preset is eligible at a calibration point iff k_preset - k_dart >=
    ``min_success_difference`` and k_preset / n_preset >= ``min_preset_rate`` (paper
    Sec. III-C, post-touchdown criterion)."""

    min_success_difference: int
    min_preset_rate: float


@dataclass(frozen=True)
class GateRule:
    """A calibration point is feasible for the DART speed gate iff at least
    ``min_success_rate`` of its DART-arm runs land, and, if given, first-contact pitch is
    within ``max_landing_pitch_error_deg`` of the landing surface (our thresholds)."""

    min_success_rate: float
    max_landing_pitch_error_deg: float | None = None


@dataclass(frozen=True)
class PerturbationAudit:
    """The selector perturbation audit of a calibration study (paper Sec. V): the named
    selector's decision over a grid of angle- and speed-estimate errors."""

    controller: str
    params: FrozenMap
    angle_error_deg: tuple[float, ...]
    speed_error_mps: tuple[float, ...]


@dataclass(frozen=True)
class BranchFidelityAudit:
    """The selector branch-fidelity audit of a calibration study (paper Sec. V): the named
    joint selector's branch on a query suite against the specified branch."""

    controller: str
    params: FrozenMap
    boundary_inset: float


@dataclass(frozen=True)
class CalibrationBlock:
    """What makes a study a calibration study: its ramp-profile classes and the rules that
    turn its run table into the selector's and the speed gate's tables."""

    profile_classes: FrozenMap
    outcome_rule: OutcomeRule
    gate_rule: GateRule | None = None
    perturbation_audit: PerturbationAudit | None = None
    branch_fidelity: BranchFidelityAudit | None = None

    @classmethod
    def from_doc(cls, doc: Mapping) -> "CalibrationBlock":
        gate = doc.get("gate_rule")
        audit = doc.get("perturbation_audit")
        fidelity = doc.get("branch_fidelity")
        return cls(
            freeze(doc["profile_classes"]), OutcomeRule(**doc["outcome_rule"]),
            GateRule(**gate) if gate is not None else None,
            PerturbationAudit(audit["controller"], freeze(audit.get("params", {})),
                              tuple(audit["angle_error_deg"]),
                              tuple(audit["speed_error_mps"])) if audit is not None else None,
            BranchFidelityAudit(fidelity["controller"], freeze(fidelity.get("params", {})),
                                fidelity["boundary_inset"]) if fidelity is not None else None)


@dataclass(frozen=True)
class BoundaryBlock:
    """What makes a study a stage-1 boundary-location scan (paper Sec. V): arm A (DART),
    arm B (preset + DART), a success endpoint and the preregistered selection rule
    (``pipeline.boundary.SelectionRule`` reads ``selection``)."""

    baseline_arm: str
    treatment_arm: str
    endpoint: str
    selection: FrozenMap


@dataclass(frozen=True)
class Study:
    """One study file: conditions x arms in ``sessions`` sessions of ``pairs_per_session``
    paired repetitions (every arm once per pair, in a seeded order; paper Sec. IV)."""

    id: str
    description: str
    seed: int
    noise: str
    sessions: int
    pairs_per_session: int
    timeout_s: float
    physics_dt_s: float
    conditions: tuple[Condition, ...]
    arms: tuple[Arm, ...]
    vehicle_overrides: FrozenMap | None = None
    calibration: CalibrationBlock | None = None
    boundary: BoundaryBlock | None = None
    calibrated_by: str | None = None

    @classmethod
    def from_doc(cls, doc: Mapping) -> "Study":
        boundary = doc.get("boundary")
        return cls(
            doc["study"], doc["description"], doc["seed"], doc["noise"], doc["sessions"],
            doc["pairs_per_session"], doc["timeout_s"], doc["physics_dt_s"],
            tuple(Condition.from_doc(c) for c in doc["conditions"]),
            tuple(Arm.from_doc(a) for a in doc["arms"]), _map(doc, "vehicle_overrides"),
            CalibrationBlock.from_doc(doc["calibration"]) if "calibration" in doc else None,
            BoundaryBlock(boundary["baseline_arm"], boundary["treatment_arm"],
                          boundary["endpoint"], freeze(boundary["selection"]))
            if boundary is not None else None,
            doc.get("calibrated_by"))

    @property
    def arm_ids(self) -> list[str]:
        return [a.id for a in self.arms]

    @property
    def condition_ids(self) -> list[str]:
        return [c.id for c in self.conditions]

    def arm(self, arm_id: str) -> Arm:
        """The arm ``arm_id`` (KeyError if the study has none)."""
        for arm in self.arms:
            if arm.id == arm_id:
                return arm
        raise KeyError(arm_id)

    def condition(self, condition_id: str) -> Condition:
        """The condition ``condition_id`` (KeyError if the study has none)."""
        for condition in self.conditions:
            if condition.id == condition_id:
                return condition
        raise KeyError(condition_id)

    @property
    def has_located(self) -> bool:
        return any(c.is_located for c in self.conditions)


@dataclass(frozen=True)
class Family:
    """One claim family (Holm within it; paper Sec. IV): the contrasts of one ``study``,
    or of several ``studies`` (a cross-study family, every contrast a sum of terms).
    ``contrasts`` are the files' contrast entries; ``Protocol.contrasts`` turns them into
    the contrast specs the statistics read (docs/interfaces.md, contrast specs)."""

    id: str
    description: str
    contrasts: tuple[FrozenMap, ...]
    study: str | None = None
    studies: tuple[str, ...] = field(default=())

    @property
    def is_cross_study(self) -> bool:
        return self.study is None

    @classmethod
    def from_doc(cls, doc: Mapping) -> "Family":
        return cls(doc["family"], doc["description"],
                   tuple(freeze(c) for c in doc["contrasts"]), doc.get("study"),
                   tuple(doc.get("studies", ())))


@dataclass(frozen=True)
class Replay:
    """One side-view replay a profile names: the ``arms`` of pair ``pair`` of session
    ``session`` of a study condition, re-simulated and drawn (results/replays/)."""

    study: str
    condition: str
    arms: tuple[str, ...]
    session: int
    pair: int

    @classmethod
    def from_doc(cls, doc: Mapping) -> "Replay":
        return cls(doc["study"], doc["condition"], tuple(doc["arms"]), doc["session"],
                   doc["pair"])
