"""The identification method (``protocol/identification/<name>.yaml``) as typed, frozen
objects: free parameters with their ranges, baseline conditions, targets, design
(docs/identification.md). Built once at load from the validated document; the semantic
rules are ``pipeline.protocol.rules.identification``."""

from collections.abc import Mapping
from dataclasses import dataclass

ALL_JUMPS = "all_jumps"
"""A target's ``condition`` that stands for every condition with an entry speed above 0."""


@dataclass(frozen=True)
class Parameter:
    """One free parameter: uniform over [low, high] (log-uniform for ``scale: log``)."""

    id: str
    low: float
    high: float
    scale: str
    source: str
    physical_bounds: bool = False
    """Both bounds are physical limits: the selection's edge rule does not apply."""

    def value(self, u: float) -> float:
        """The parameter at unit-cube coordinate ``u`` in [0, 1]."""
        if self.scale == "log":
            return float(self.low * (self.high / self.low) ** u)
        return float(self.low + (self.high - self.low) * u)


@dataclass(frozen=True)
class Condition:
    """One baseline run of a candidate: terrain profile, entry speed, baseline controller,
    timeout, and the noise model of the check (protocol/noise.yaml)."""

    id: str
    terrain: str
    entry_speed_mps: float
    controller: str
    timeout_s: float
    noise: str

    @property
    def is_jump(self) -> bool:
        return self.entry_speed_mps > 0.0


@dataclass(frozen=True)
class Check:
    """How a hard target is judged under nuisance: at most / at least this many of a
    condition's pairs pass the post-touchdown criterion, or every run's quantity lies
    within the target's bounds (``all_runs``)."""

    max_successes: int | None = None
    min_successes: int | None = None
    all_runs: bool = False


@dataclass(frozen=True)
class Target:
    """One target: a quantity of a condition (minus its ``reference`` condition's, for a
    paired static change) within [lower, upper]; its loss term is the distance outside
    the bounds in units of ``scale``, weighted."""

    id: str
    hard: bool
    weight: float
    quantity: str
    condition: str
    lower: float | None
    upper: float | None
    scale: float
    source: str
    reference: str | None = None
    check: Check | None = None

    def term(self, q: float, missing_term: float) -> float:
        """max(0, (lower − q) / scale, (q − upper) / scale); ``missing_term`` if q is NaN."""
        if q != q:   # NaN: the quantity does not exist for this run (no flight, incomplete)
            return float(missing_term)
        below = (self.lower - q) / self.scale if self.lower is not None else 0.0
        above = (q - self.upper) / self.scale if self.upper is not None else 0.0
        return float(max(0.0, below, above))

    def within(self, q: float) -> bool:
        """q is a number inside [lower, upper]."""
        return q == q and (self.lower is None or q >= self.lower) and (
            self.upper is None or q <= self.upper)


@dataclass(frozen=True)
class Design:
    """The search and check design (docs/identification.md, design)."""

    sobol_points: int
    sobol_batch: int
    refine_rounds: int
    refine_centres: int
    refine_step: float
    min_improvement: float
    check_candidates: int
    check_sessions: int
    check_pairs: int
    edge: float

    @property
    def sobol_batches(self) -> int:
        return -(-self.sobol_points // self.sobol_batch)


@dataclass(frozen=True)
class Identification:
    """The whole method: what is fitted, to what, how, with which seed."""

    id: str
    description: str
    seed: int
    parameters: tuple[Parameter, ...]
    conditions: tuple[Condition, ...]
    targets: tuple[Target, ...]
    missing_term: float
    design: Design

    def condition(self, condition_id: str) -> Condition:
        return next(c for c in self.conditions if c.id == condition_id)

    def target_conditions(self, target: Target) -> list[Condition]:
        """The conditions a target reads (every jump condition for ``all_jumps``)."""
        if target.condition == ALL_JUMPS:
            return [c for c in self.conditions if c.is_jump]
        return [self.condition(target.condition)]

    @property
    def parameter_ids(self) -> list[str]:
        return [p.id for p in self.parameters]

    @classmethod
    def from_doc(cls, doc: Mapping) -> "Identification":
        d, s, r, c = doc["design"], doc["design"]["sobol"], doc["design"]["refine"], \
            doc["design"]["check"]
        return cls(
            id=doc["identification"], description=doc["description"], seed=int(doc["seed"]),
            parameters=tuple(Parameter(p["id"], float(p["low"]), float(p["high"]), p["scale"],
                                       p["source"], bool(p.get("physical_bounds", False)))
                             for p in doc["parameters"]),
            conditions=tuple(Condition(k["id"], k["terrain"], float(k["entry_speed_mps"]),
                                       k["controller"], float(k["timeout_s"]), k["noise"])
                             for k in doc["conditions"]),
            targets=tuple(_target(t) for t in doc["targets"]),
            missing_term=float(doc["missing_term"]),
            design=Design(sobol_points=int(s["points"]), sobol_batch=int(s["batch"]),
                          refine_rounds=int(r["rounds"]), refine_centres=int(r["centres"]),
                          refine_step=float(r["step"]),
                          min_improvement=float(r["min_improvement"]),
                          check_candidates=int(c["candidates"]),
                          check_sessions=int(c["sessions"]),
                          check_pairs=int(c["pairs_per_session"]), edge=float(d["edge"])))


def _target(t: Mapping) -> Target:
    check = t.get("check")
    return Target(
        id=t["id"], hard=bool(t["hard"]), weight=float(t["weight"]), quantity=t["quantity"],
        condition=t["condition"],
        lower=None if t.get("lower") is None else float(t["lower"]),
        upper=None if t.get("upper") is None else float(t["upper"]),
        scale=float(t["scale"]), source=t["source"], reference=t.get("reference"),
        check=None if check is None else Check(
            max_successes=check.get("max_successes"), min_successes=check.get("min_successes"),
            all_runs=bool(check.get("all_runs", False))))
