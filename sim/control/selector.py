"""DART-S selector at the decision latch (paper Sec. III C; docs/selector.md), a pure
function.

:func:`select` maps a :class:`SelectorRequest` (coarse inputs and the predicted natural
takeoff state), the CalMap, the outcome table and :class:`SelectorParams` to a
:class:`Decision`: the ground action (``neutral``, or a candidate preset such as
``static`` / ``timed``, never an interpolated amplitude or schedule), its branch and a flat
record (one row of decisions.parquet). :func:`realized_audit` recomputes the interval and
exact-pair membership from the measured takeoff state after liftoff.

Per evaluation point (the nominal (α̂, v̂) and the four corners (α̂ ± δα, v̂ ± δv)) a
candidate preset c is *qualified* under a rule when, in this order:

1. n-safeguard: n(v) = g cos α − v²/R > n_min (R = ∞ for a tabletop);
2. CalMap supports c at the point (class box and radius);
3. outcome rules (``joint``, ``outcome_only``): the outcome table makes c eligible;
4. screen rules (``joint``, ``state_only``, ``budget_only``): the predicted natural state
   lies outside F_int and the candidate state inside it (interval LP, reach.py), where the
   candidate is the natural state shifted by the CalMap increments the rule credits:
   ``joint`` shifts θ₀, ω₀ and every wheel by ΔΩ̄; ``state_only`` shifts θ₀, ω₀ only
   (natural budgets); ``budget_only`` shifts the wheels only (natural θ₀, ω₀).

The point picks the best qualified candidate (outcome rules: largest k_preset − k_dart,
then largest preset rate, then ``candidates`` order; screen-only rules: ``candidates``
order) or ``neutral``. Variants:

- ``joint`` (default): rule joint (outcome evidence AND interval transition);
- ``outcome_only``: rule outcome_only (safeguard, support, outcome evidence; no screen);
- ``budget_only`` / ``state_only``: screen-only rules as above (no outcome evidence);
- ``forced_preset``: always ``params.forced_action``; the joint evaluation is recorded;
- ``fallback``: always ``neutral`` (abstain → DART); the joint evaluation is recorded.

For the four rule variants: a rough run-up abstains (``rough_runup``: calibration is on
smooth run-ups); if all five points pick the same action that action is taken (a preset
→ branch ``preset``; ``neutral`` → branch ``fallback``, reason ``no_qualified_candidate``);
otherwise the selector abstains (``corners_disagree``, neutral + DART). Checking the nominal
point with the corners is stricter than the paper's four corners alone.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from functools import lru_cache

from sim.control.calmap import CalMap, CalMapQuery
from sim.control.outcome import OutcomeEvidence, OutcomeTable
from sim.control.reach import (
    DT_DEFAULT,
    OMEGA_HALF_DEFAULT,
    THETA_HALF_DEFAULT,
    Budgets,
    ExactPairCertificate,
    IntervalResult,
    exact_pair_certificate,
    interval_reachable,
    wheel_budgets,
)

NEUTRAL = "neutral"
VARIANTS = ("joint", "outcome_only", "budget_only", "state_only", "forced_preset", "fallback")
RULE_VARIANTS = VARIANTS[:4]
OUTCOME_RULES = ("joint", "outcome_only")
SCREEN_CREDIT = {"joint": (True, True), "state_only": (True, False), "budget_only": (False, True)}
"""Screen rule → (credit the attitude shift Δθ₀, Δω_θ0; credit the wheel shift ΔΩ̄)."""
CORNERS = ("mm", "mp", "pm", "pp")
"""Corner labels: first letter angle (m = α̂ − δα, p = α̂ + δα), second letter speed."""
POINTS = ("nominal", *CORNERS)
WHEELS = ("fl", "fr", "rl", "rr")
"""Wheel order of a takeoff state's ``wheel_speeds``."""


@dataclass(frozen=True)
class TakeoffState:
    """A takeoff state x₀ with what its audit needs (at the last ground contact;
    docs/platform.md, run phases): pitch ``theta0`` (rad), pitch rate ``omega0`` (rad/s),
    per-wheel spins ``wheel_speeds`` (rad/s, ``WHEELS``, forward roll positive), the flight
    time ``flight_time`` (s; the baseline estimate of the local condition) and the
    landing-surface pitch ``theta_surf`` (rad)."""

    theta0: float
    omega0: float
    wheel_speeds: tuple[float, ...]
    flight_time: float
    theta_surf: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "wheel_speeds", tuple(float(w) for w in self.wheel_speeds))
        values = (self.theta0, self.omega0, *self.wheel_speeds, self.flight_time,
                  self.theta_surf)
        if not self.wheel_speeds or not all(math.isfinite(v) for v in values):
            raise ValueError(f"takeoff state must be finite with wheel speeds: {self}")
        if not self.flight_time > 0:
            raise ValueError("flight_time must be positive")

    def shifted(self, d_theta0: float, d_omega0: float, d_wheel: float) -> TakeoffState:
        """The state plus an attitude shift and the same shift on every wheel."""
        return replace(self, theta0=self.theta0 + d_theta0, omega0=self.omega0 + d_omega0,
                       wheel_speeds=tuple(w + d_wheel for w in self.wheel_speeds))


@dataclass(frozen=True)
class SelectorRequest:
    """Coarse inputs at the latch (paper Sec. III C) and the predicted natural state.

    ``angle_deg``/``speed_mps``: ramp-angle estimate α̂ and approach speed v̂;
    ``angle_err_deg``/``speed_err_mps``: uncertainty bounds δα, δv (≥ 0);
    ``lip_radius_m``: convex-lip radius R (∞ for a tabletop); ``rough``: roughness flag;
    ``natural``: predicted natural takeoff state at (α̂, v̂) from the per-profile baseline
    table; ``natural_at_corners``: the same prediction at the corners in :data:`CORNERS`
    order, or None to use ``natural`` at every corner.
    """

    profile_class: str
    angle_deg: float
    speed_mps: float
    angle_err_deg: float
    speed_err_mps: float
    natural: TakeoffState
    lip_radius_m: float = math.inf
    rough: bool = False
    natural_at_corners: tuple[TakeoffState, ...] | None = None

    def __post_init__(self) -> None:
        if not all(math.isfinite(v) for v in (self.angle_deg, self.speed_mps,
                                              self.angle_err_deg, self.speed_err_mps)):
            raise ValueError("request angle, speed and their errors must be finite")
        if self.angle_err_deg < 0 or self.speed_err_mps < 0:
            raise ValueError("uncertainty bounds must be non-negative")
        if not self.lip_radius_m > 0:
            raise ValueError("lip_radius_m must be positive (math.inf for a tabletop)")
        if self.natural_at_corners is not None and len(self.natural_at_corners) != 4:
            raise ValueError("natural_at_corners needs one state per corner (mm, mp, pm, pp)")


def point_grid(angle_deg: float, speed_mps: float, angle_err_deg: float,
               speed_err_mps: float) -> tuple[tuple[str, float, float], ...]:
    """(label, angle_deg, speed_mps) of the nominal point (α̂, v̂) and the four corners
    (α̂ ± δα, v̂ ± δv) in :data:`POINTS` order."""
    a, v, da, dv = angle_deg, speed_mps, angle_err_deg, speed_err_mps
    return (("nominal", a, v), ("mm", a - da, v - dv), ("mp", a - da, v + dv),
            ("pm", a + da, v - dv), ("pp", a + da, v + dv))


def evaluation_points(request: SelectorRequest) -> tuple[tuple[str, float, float], ...]:
    """:func:`point_grid` of the request."""
    return point_grid(request.angle_deg, request.speed_mps, request.angle_err_deg,
                      request.speed_err_mps)


def normal_margin(angle_deg: float, speed_mps: float, lip_radius_m: float,
                  gravity: float = 9.81) -> float:
    """n(v) = g cos α − v²/R, the quasi-static tyre normal-load margin per unit mass on a
    convex lip (paper Sec. III C), m/s²; R = ∞ gives g cos α."""
    return gravity * math.cos(math.radians(angle_deg)) - speed_mps**2 / lip_radius_m


@dataclass(frozen=True)
class SelectorParams:
    """Selector parameters. ``n_min`` (m/s²): safeguard threshold, 2 on the R = 35 m ladder
    (paper Sec. V), profile-specific and declared in the protocol. Half-widths (rad, rad/s),
    ``a_theta`` (rad/s², 4 τ_max / I_yy), inertias (kg·m²), envelope (rad/s) and ``dt`` (s)
    feed reach.py. ``candidates``: preset ids in preference order; ``forced_action``: the
    preset of the ``forced_preset`` variant."""

    variant: str = "joint"
    candidates: tuple[str, ...] = ("static", "timed")
    forced_action: str = "static"
    n_min: float = 2.0
    gravity: float = 9.81
    theta_half: float = THETA_HALF_DEFAULT
    omega_half: float = OMEGA_HALF_DEFAULT
    a_theta: float = 4 * 1200.0 / 2043.0
    wheel_inertia: float = 1.2
    pitch_inertia: float = 2043.0
    omega_min: float = -125.7
    omega_max: float = 125.7
    dt: float = DT_DEFAULT

    def __post_init__(self) -> None:
        object.__setattr__(self, "candidates", tuple(self.candidates))
        if self.variant not in VARIANTS:
            raise ValueError(f"variant {self.variant!r} not in {VARIANTS}")
        if NEUTRAL in self.candidates or not self.candidates:
            raise ValueError("candidates must be non-empty preset ids (not 'neutral')")


@dataclass(frozen=True)
class StateAudit:
    """Interval (F_int) and exact-pair audits of one takeoff state (docs/platform.md,
    reachability): budgets from its wheels, the interval LP, DART's closed-form certificate
    and the zero-width LP."""

    state: TakeoffState
    budgets: Budgets
    interval: IntervalResult
    exact: ExactPairCertificate
    exact_lp: IntervalResult

    def record(self, prefix: str) -> dict:
        """Flat columns ``<prefix>_...`` (see :func:`audit_columns`). The per-wheel spins
        are those the audit used: for a chosen action the predicted natural wheel plus the
        calibrated mean-wheel shift (paper Sec. III-A), for the realized audit the measured
        takeoff spins, so the two give the paper's wheel-spin audit (Sec. V, Table I)."""
        return {
            f"{prefix}_theta0_rad": self.state.theta0,
            f"{prefix}_omega0_radps": self.state.omega0,
            f"{prefix}_wheel_mean_radps": sum(self.state.wheel_speeds)
            / len(self.state.wheel_speeds),
            **{f"{prefix}_wheel_speed_radps_{c}": w
               for c, w in zip(WHEELS, self.state.wheel_speeds, strict=True)},
            f"{prefix}_b_up_radps": self.budgets.b_up,
            f"{prefix}_b_down_radps": self.budgets.b_down,
            f"{prefix}_interval_feasible": self.interval.feasible,
            f"{prefix}_interval_excess": self.interval.excess,
            f"{prefix}_exact_certified": self.exact.certified,
            f"{prefix}_exact_reason": self.exact.reason,
            f"{prefix}_exact_lp_feasible": self.exact_lp.feasible,
        }


def audit_columns(prefix: str) -> tuple[str, ...]:
    """Column names of :meth:`StateAudit.record` for ``prefix``."""
    names = ("theta0_rad", "omega0_radps", "wheel_mean_radps",
             *(f"wheel_speed_radps_{c}" for c in WHEELS), "b_up_radps", "b_down_radps",
             "interval_feasible", "interval_excess", "exact_certified", "exact_reason",
             "exact_lp_feasible")
    return tuple(f"{prefix}_{n}" for n in names)


def _budgets(state: TakeoffState, params: SelectorParams) -> Budgets:
    return wheel_budgets(state.wheel_speeds, params.wheel_inertia, params.pitch_inertia,
                         params.omega_min, params.omega_max)


@lru_cache(maxsize=1024)
def _interval(state: TakeoffState, params: SelectorParams, theta_half: float,
              omega_half: float) -> IntervalResult:
    """Interval LP of ``state``; memoised (pure), since a request meets the same natural
    and candidate states at several points and in its audits."""
    b = _budgets(state, params)
    return interval_reachable(state.theta0, state.omega0, b.b_up, b.b_down, params.a_theta,
                              state.flight_time, state.theta_surf, theta_half, omega_half,
                              params.dt)


def audit_state(state: TakeoffState, params: SelectorParams) -> StateAudit:
    """Interval and exact-pair audits of ``state`` under ``params``."""
    b = _budgets(state, params)
    exact = exact_pair_certificate(state.theta0, state.omega0, b.b_up, b.b_down,
                                   params.a_theta, state.flight_time, state.theta_surf)
    return StateAudit(state, b, _interval(state, params, params.theta_half, params.omega_half),
                      exact, _interval(state, params, 0.0, 0.0))


def realized_audit(takeoff: TakeoffState, params: SelectorParams) -> StateAudit:
    """Realized audit after liftoff (docs/selector.md, audits): membership from the measured
    x₀ with its measured per-wheel spins (not the mean-wheel approximation).
    ``takeoff.flight_time`` is the T the caller declares (the baseline flight-time estimate
    of the local condition). ``.record("realized")`` gives the decisions-table columns."""
    return audit_state(takeoff, params)


@dataclass(frozen=True)
class CandidateCheck:
    """One candidate at one point. ``natural_inside``/``candidate_inside`` are None when the
    rule has no screen or CalMap gave no shift. ``reason``: ``ok``, ``n_safeguard``,
    ``calmap_<reason>``, ``outcome_<reason>``, ``natural_inside``, ``candidate_outside``."""

    action: str
    calmap: CalMapQuery
    outcome: OutcomeEvidence
    natural_inside: bool | None
    candidate_inside: bool | None
    qualified: bool
    reason: str


@dataclass(frozen=True)
class PointDecision:
    """The decision at one evaluation point (nominal or a corner)."""

    label: str
    angle_deg: float
    speed_mps: float
    n_margin: float
    n_refused: bool
    action: str
    checks: tuple[CandidateCheck, ...]


@dataclass(frozen=True)
class Decision:
    """The selector's output. ``branch``: ``preset``, ``fallback`` (neutral + DART) or
    ``forced``; ``record``: flat row of decisions.parquet (:func:`decision_columns`)."""

    action: str
    branch: str
    reason: str
    points: tuple[PointDecision, ...]
    natural_audit: StateAudit
    chosen_audit: StateAudit | None
    record: dict


def _check_candidate(action, label_point, state, natural_inside, n_refused, rule, request,
                     calmap, outcome, params) -> CandidateCheck:
    _, angle, speed = label_point
    cq = calmap.query(request.profile_class, action, angle, speed)
    ev = outcome.lookup(request.profile_class, action, angle, speed)
    nat_in = cand_in = None
    if rule in SCREEN_CREDIT and cq.supported:
        credit_att, credit_wheel = SCREEN_CREDIT[rule]
        candidate = state.shifted(cq.d_theta0_rad if credit_att else 0.0,
                                  cq.d_omega0_radps if credit_att else 0.0,
                                  cq.d_wheel_mean_radps if credit_wheel else 0.0)
        nat_in = natural_inside
        cand_in = _interval(candidate, params, params.theta_half, params.omega_half).feasible
    if n_refused:
        reason = "n_safeguard"
    elif not cq.supported:
        reason = f"calmap_{cq.reason}"
    elif rule in OUTCOME_RULES and not ev.eligible:
        reason = f"outcome_{ev.reason}"
    elif nat_in:
        reason = "natural_inside"
    elif cand_in is False:
        reason = "candidate_outside"
    else:
        reason = "ok"
    return CandidateCheck(action, cq, ev, nat_in, cand_in, reason == "ok", reason)


def _best(checks: tuple[CandidateCheck, ...], rule: str) -> str:
    qualified = [(i, c) for i, c in enumerate(checks) if c.qualified]
    if not qualified:
        return NEUTRAL

    def key(item):
        i, c = item
        if rule in OUTCOME_RULES:
            ev = c.outcome
            return (-(ev.k_preset - ev.k_dart), -ev.k_preset / ev.n_preset, i)
        return (i,)

    return min(qualified, key=key)[1].action


def _evaluate_point(point, state, rule, request, calmap, outcome, params) -> PointDecision:
    label, angle, speed = point
    n = normal_margin(angle, speed, request.lip_radius_m, params.gravity)
    n_refused = n <= params.n_min
    natural_inside = (_interval(state, params, params.theta_half, params.omega_half).feasible
                      if rule in SCREEN_CREDIT else None)
    checks = tuple(
        _check_candidate(c, point, state, natural_inside, n_refused, rule, request, calmap,
                         outcome, params)
        for c in params.candidates
    )
    return PointDecision(label, angle, speed, n, n_refused, _best(checks, rule), checks)


def decision_columns(candidates: tuple[str, ...]) -> tuple[str, ...]:
    """Ordered keys of :attr:`Decision.record` for the given candidate ids."""
    per_candidate = ("check_reason", "calmap_supported", "calmap_reason", "calmap_distance",
                     "d_theta0_rad", "d_omega0_radps", "d_wheel_mean_radps",
                     "outcome_eligible", "outcome_reason", "outcome_distance",
                     "outcome_source")
    return (
        "variant", "profile_class", "angle_deg", "speed_mps", "angle_err_deg",
        "speed_err_mps", "lip_radius_m", "rough",
        "action", "branch", "reason", "uncertainty_decision",
        *(f"{p}_action" for p in POINTS),
        "n_margin_mps2", "n_margin_min_mps2", "n_refused",
        "evidence_source", "calmap_support_distance",
        *(f"{c}_{k}" for c in candidates for k in per_candidate),
        "flight_time_s", "theta_surf_rad",
        *audit_columns("natural"), *audit_columns("chosen"),
    )


def select(request: SelectorRequest, calmap: CalMap, outcome: OutcomeTable,
           params: SelectorParams | None = None) -> Decision:
    """The DART-S decision for ``request`` (module docstring gives the semantics)."""
    params = params or SelectorParams()
    variant = params.variant
    rule = variant if variant in RULE_VARIANTS else "joint"
    corners = request.natural_at_corners or (request.natural,) * 4
    states = (request.natural, *corners)
    points = tuple(_evaluate_point(p, s, rule, request, calmap, outcome, params)
                   for p, s in zip(evaluation_points(request), states, strict=True))
    actions = {p.action for p in points}
    consistent = len(actions) == 1

    if variant == "forced_preset":
        action, branch, reason = params.forced_action, "forced", "forced_variant"
    elif variant == "fallback":
        action, branch, reason = NEUTRAL, "fallback", "fallback_variant"
    elif request.rough:
        action, branch, reason = NEUTRAL, "fallback", "rough_runup"
    elif not consistent:
        action, branch, reason = NEUTRAL, "fallback", "corners_disagree"
    elif points[0].action == NEUTRAL:
        action, branch, reason = NEUTRAL, "fallback", "no_qualified_candidate"
    else:
        action, branch, reason = points[0].action, "preset", "ok"

    nominal = points[0]
    by_action = {c.action: c for c in nominal.checks}
    natural_audit = audit_state(request.natural, params)
    if action == NEUTRAL:
        chosen_audit = natural_audit
        evidence_source = "none"
        support_distance = min(c.calmap.distance for c in nominal.checks)
    else:
        cq = by_action[action].calmap if action in by_action else calmap.query(
            request.profile_class, action, request.angle_deg, request.speed_mps)
        support_distance = cq.distance
        chosen_audit = audit_state(request.natural.shifted(
            cq.d_theta0_rad, cq.d_omega0_radps, cq.d_wheel_mean_radps), params
        ) if cq.supported else None
        if branch == "forced":
            evidence_source = "forced"
        elif rule in OUTCOME_RULES:
            evidence_source = by_action[action].outcome.source
        else:
            evidence_source = f"reachability:{rule}"

    record = {
        "variant": variant, "profile_class": request.profile_class,
        "angle_deg": request.angle_deg, "speed_mps": request.speed_mps,
        "angle_err_deg": request.angle_err_deg, "speed_err_mps": request.speed_err_mps,
        "lip_radius_m": request.lip_radius_m, "rough": request.rough,
        "action": action, "branch": branch, "reason": reason,
        "uncertainty_decision": "consistent" if consistent else "abstain",
        **{f"{p.label}_action": p.action for p in points},
        "n_margin_mps2": nominal.n_margin,
        "n_margin_min_mps2": min(p.n_margin for p in points),
        "n_refused": any(p.n_refused for p in points),
        "evidence_source": evidence_source, "calmap_support_distance": support_distance,
    }
    for c in nominal.checks:
        record.update({
            f"{c.action}_check_reason": c.reason,
            f"{c.action}_calmap_supported": c.calmap.supported,
            f"{c.action}_calmap_reason": c.calmap.reason,
            f"{c.action}_calmap_distance": c.calmap.distance,
            f"{c.action}_d_theta0_rad": c.calmap.d_theta0_rad,
            f"{c.action}_d_omega0_radps": c.calmap.d_omega0_radps,
            f"{c.action}_d_wheel_mean_radps": c.calmap.d_wheel_mean_radps,
            f"{c.action}_outcome_eligible": c.outcome.eligible,
            f"{c.action}_outcome_reason": c.outcome.reason,
            f"{c.action}_outcome_distance": c.outcome.distance,
            f"{c.action}_outcome_source": c.outcome.source,
        })
    record["flight_time_s"] = request.natural.flight_time
    record["theta_surf_rad"] = request.natural.theta_surf
    record.update(natural_audit.record("natural"))
    record.update(chosen_audit.record("chosen") if chosen_audit is not None
                  else dict.fromkeys(audit_columns("chosen"), math.nan))
    record = {k: record[k] for k in decision_columns(params.candidates)}
    return Decision(action, branch, reason, points, natural_audit, chosen_audit, record)
