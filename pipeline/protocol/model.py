"""The protocol as typed, frozen objects, built once at load from validated documents.

``pipeline.protocol.loader`` parses each file, validates it against its JSON Schema and the
semantic rules (``pipeline.protocol.rules``), then builds these objects; no code outside
the loader and the rules reads the parsed YAML. Field names are those of the protocol
files (docs/protocol.md), so ``study.pairs_per_session`` is the file's
``pairs_per_session``. Open-ended parameter trees (controller params, vehicle and terrain
overrides, the selection rule's fields) are ``FrozenMap`` and ``FrozenList``: read-only,
equal to the dicts and lists they froze, and plain ones again when deep-copied, so they
merge and serialise as the session spec needs.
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


class FrozenList(list):
    """A read-only ``list`` (the protocol's sequences): equal to the list it froze, JSON
    encodes it as an array, and ``copy.deepcopy`` returns a plain, mutable ``list``."""

    def _refuse(self, *args: Any, **kwargs: Any):
        raise TypeError("protocol values are read-only (FrozenList)")

    __setitem__ = __delitem__ = __iadd__ = __imul__ = _refuse
    append = extend = insert = pop = remove = clear = sort = reverse = _refuse

    def __deepcopy__(self, memo: dict) -> list:
        return [copy.deepcopy(v, memo) for v in self]

    def __copy__(self) -> list:
        return list(self)

    def __reduce__(self):
        return (list, (list(self),))

    __hash__ = None


def freeze(value: Any) -> Any:
    """``value`` with every mapping a ``FrozenMap`` and every list a ``FrozenList``."""
    if isinstance(value, Mapping):
        return FrozenMap({k: freeze(v) for k, v in value.items()})
    if isinstance(value, list | tuple):
        return FrozenList(freeze(v) for v in value)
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
class CalibrationBlock:
    """What makes a study a calibration study (paper Sec. III-C): its ramp-profile classes
    (terrain profile -> class, the key of the selector's tables) and the rule blocks that
    turn its run table into tables, each read by its stage into that stage's rule object:
    ``outcome_rule`` (the selector's outcome evidence), ``gate_rule`` (the DART speed
    gate, ``pipeline.calibration.gatetable.GateRule``), ``perturbation_audit`` and
    ``branch_fidelity`` (the query-only audits, ``pipeline.audits``)."""

    profile_classes: FrozenMap
    outcome_rule: FrozenMap
    gate_rule: FrozenMap | None = None
    perturbation_audit: FrozenMap | None = None
    branch_fidelity: FrozenMap | None = None

    @classmethod
    def from_doc(cls, doc: Mapping) -> "CalibrationBlock":
        return cls(freeze(doc["profile_classes"]), freeze(doc["outcome_rule"]),
                   _map(doc, "gate_rule"), _map(doc, "perturbation_audit"),
                   _map(doc, "branch_fidelity"))

    def as_record(self) -> dict[str, Any]:
        """The block as the study file gives it (plain JSON; absent blocks left out)."""
        return {name: thaw(value) for name, value in vars(self).items() if value is not None}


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
class Term:
    """One term of a cross-study contrast: weight x (arm_a - arm_b) effect of a condition
    of a study."""

    study: str
    condition: str
    arm_a: str
    arm_b: str
    weight: float


@dataclass(frozen=True)
class Contrast:
    """One prespecified contrast of a claim family (docs/statistics.md): at one
    ``condition`` either arm_a - arm_b or a zero-sum ``weights`` combination of arms;
    across ``conditions`` a zero-sum combination of arm_a - arm_b effects; across studies
    a zero-sum sum of ``terms``. ``gates`` names a gate set of ``gates.yaml``."""

    id: str
    status: str
    endpoint: str
    alternative: str
    gates: str
    condition: str | None = None
    arm_a: str | None = None
    arm_b: str | None = None
    weights: FrozenMap | None = None
    conditions: FrozenMap | None = None
    terms: tuple[Term, ...] | None = None

    @property
    def confirmatory(self) -> bool:
        return self.status == "confirmatory"

    @property
    def across(self) -> bool:
        """Whether the contrast combines several conditions or studies (tested over
        session tuples, not at one condition)."""
        return self.conditions is not None or self.terms is not None

    def as_record(self) -> dict[str, Any]:
        """The contrast as the claims file gives it (plain JSON; absent fields left out)."""
        out = {}
        for name, value in vars(self).items():
            if value is None:
                continue
            out[name] = [vars(t) for t in value] if name == "terms" else thaw(value)
        return out

    @classmethod
    def from_doc(cls, doc: Mapping) -> "Contrast":
        terms = doc.get("terms")
        return cls(doc["id"], doc["status"], doc["endpoint"], doc["alternative"], doc["gates"],
                   doc.get("condition"), doc.get("arm_a"), doc.get("arm_b"),
                   _map(doc, "weights"), _map(doc, "conditions"),
                   tuple(Term(**t) for t in terms) if terms is not None else None)


@dataclass(frozen=True)
class Family:
    """One claim family (Holm within it; paper Sec. IV): the contrasts of one ``study``,
    or of several ``studies`` (a cross-study family, every contrast a sum of terms)."""

    id: str
    description: str
    contrasts: tuple[Contrast, ...]
    study: str | None = None
    studies: tuple[str, ...] = field(default=())

    @property
    def is_cross_study(self) -> bool:
        return self.study is None

    @classmethod
    def from_doc(cls, doc: Mapping) -> "Family":
        return cls(doc["family"], doc["description"],
                   tuple(Contrast.from_doc(c) for c in doc["contrasts"]), doc.get("study"),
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
