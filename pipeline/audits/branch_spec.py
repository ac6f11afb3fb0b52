"""The specified branch of a DART-S query, stated on the calibration tables (paper Sec.
III-C; docs/selector.md, selector and branch-fidelity audit).

The selector branch-fidelity audit (pipeline/audits/branch_fidelity.py) compares what the selector
does (``latch.decide``) with what this module says it should do. The statement below is OUR
formalisation of the paper's prose ("a preset is deployment-eligible only where local
outcome evidence is available and the operational interval transition holds; the selector
evaluates the four corners of declared ramp-angle and speed error bounds, every corner must
select the same action, CalMap must provide support within the ramp-profile class, and
outcome evidence must be within its calibrated radius; otherwise it abstains to DART"), with
the choices docs/selector.md records (the nominal point is checked with the corners; no
selection without a natural-state prediction; a rough run-up abstains). The paper defines no
audit and no expected-branch rule.

A query is a latch estimate (α̂ deg, v̂ m/s) of profile class k with the audited selector's
bounds δα, δv, lip radius R (∞ on a tabletop) and roughness flag. Its *box* is the nominal
point and the four corners (α̂ ± δα, v̂ ± δv). A preset c is **deployable** at a box point p
(angle α, speed v) iff, all read from the table rows:

1. n(v) = g cos α − v²/R > n_min;
2. CalMap support: p lies in k's support box (the angle and speed ranges of all CalMap rows
   of k) and the nearest CalMap row of (k, c) is within c's CalMap radius;
3. outcome evidence: the nearest outcome rows of (k, c) (all of them if equidistant) are
   within c's outcome radius and ``eligible``;
4. interval transition: the natural state predicted at p lies outside F_int and the natural
   state shifted by c's CalMap increments (Δθ₀, Δω_θ0 and ΔΩ̄ on every wheel) inside it.

Distances are in the selector's normalised coordinates (angle / angle scale, speed / speed
scale); the support and tolerance thresholds are inclusive within :data:`TOL`, the
safeguard is strict as stated. The **specified branch**, first match:

- rough run-up → ``fallback`` (``rough_runup``);
- a box point without a natural-state prediction (the nearest calibrated angle of k in the
  baseline table farther than the angle tolerance or not unique, or v outside that angle's
  calibrated speeds ± the speed tolerance) → ``fallback`` (``baseline_unsupported``);
- no preset deployable at any box point → ``fallback`` (``no_deployable_preset``: the
  negative branch);
- the same single preset c deployable at every box point → ``preset`` c
  (``deployable_everywhere``);
- a box point with a deployable preset and one without, or two points each with a single
  but different preset → ``abstain`` (``box_not_uniform``: the uncertainty-boundary
  abstention, neutral + DART);
- otherwise two presets are deployable at one point and only a preference between presets
  decides, which the paper does not state → ``undecided`` (``preset_preference``).

The quantities behind 4 are the tables' own interpolants and F_int's definition: the natural
state is ``BaselineTable.predict`` (linear in speed along the calibrated angle,
docs/selector.md, baseline prediction table), the shift ``CalMap.query`` (inverse-distance
weighting), and membership the interval LP ``reach.interval_reachable`` with budgets from
``reach.wheel_budgets`` (docs/platform.md, reachability). Everything else (support, radii,
evidence, baseline support, the box and the branch rule) is restated here from the rows;
nothing calls the selector's decision code (``selector.select``, ``latch.decide``).
"""

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # sim is imported where it is used (the protocol checks do not need it)
    from sim.control.latch import SelectorConfig
    from sim.control.selector import TakeoffState

PRESET, FALLBACK, ABSTAIN, UNDECIDED = "preset", "fallback", "abstain", "undecided"
BRANCHES = (PRESET, FALLBACK, ABSTAIN, UNDECIDED)
"""Specified branches; the first three are also the observed branch classes."""
NEUTRAL = "neutral"
TOL = 1e-9
"""Inclusive tolerance of the support thresholds (normalised distance, deg, m/s)."""
BOX_POINTS = ("nominal", "mm", "mp", "pm", "pp")
"""Box point labels: first letter angle (m = α̂ − δα, p = α̂ + δα), second speed."""


@dataclass(frozen=True)
class Query:
    """A latch estimate: profile class, ramp angle α̂ (deg), speed v̂ (m/s), lip radius R
    (m, ``math.inf`` on a tabletop) and the roughness flag."""

    profile_class: str
    angle_deg: float
    speed_mps: float
    lip_radius_m: float = math.inf
    rough: bool = False


@dataclass(frozen=True)
class Expected:
    """The specified branch (:data:`BRANCHES`), its ground action (``neutral``, a preset
    id, or ``""`` when undecided), the rule that gave it (module docstring) and the presets
    deployable at each box point with the first condition each other candidate fails
    (``nominal=static (timed: outcome); mm=- (static: calmap, timed: calmap); ...``)."""

    branch: str
    action: str
    reason: str
    points: str


def box(query: Query, angle_err_deg: float, speed_err_mps: float
        ) -> tuple[tuple[str, float, float], ...]:
    """(label, angle deg, speed m/s) of the nominal point and the four corners."""
    a, v, da, dv = query.angle_deg, query.speed_mps, angle_err_deg, speed_err_mps
    return (("nominal", a, v), ("mm", a - da, v - dv), ("mp", a - da, v + dv),
            ("pm", a + da, v - dv), ("pp", a + da, v + dv))


def _distances(rows, angle_deg: float, speed_mps: float, scales) -> np.ndarray:
    return np.hypot((rows["angle_deg"].to_numpy(float) - angle_deg) / scales.angle_deg,
                    (rows["speed_mps"].to_numpy(float) - speed_mps) / scales.speed_mps)


def calmap_supports(cfg: "SelectorConfig", action: str, angle_deg: float,
                    speed_mps: float) -> bool:
    """Condition 2: inside the class's CalMap support box and within the action's CalMap
    radius of its nearest CalMap row."""
    table = cfg.calmap.table
    rows = table[table["profile_class"] == cfg.profile_class]
    own = rows[rows["action"] == action]
    if own.empty:
        return False
    in_box = (rows["angle_deg"].min() - TOL <= angle_deg <= rows["angle_deg"].max() + TOL
              and rows["speed_mps"].min() - TOL <= speed_mps <= rows["speed_mps"].max() + TOL)
    nearest = _distances(own, angle_deg, speed_mps, cfg.calmap.params.scales).min()
    return bool(in_box and nearest <= cfg.calmap.params.radius[action] + TOL)


def outcome_eligible(cfg: "SelectorConfig", action: str, angle_deg: float,
                     speed_mps: float) -> bool:
    """Condition 3: the nearest outcome rows of (class, action) within the action's outcome
    radius and all ``eligible`` (the rule's verdict stored with the table)."""
    frame = cfg.outcome.to_frame()
    own = frame[(frame["profile_class"] == cfg.profile_class) & (frame["action"] == action)]
    if own.empty:
        return False
    dist = _distances(own, angle_deg, speed_mps, cfg.outcome.params.scales)
    nearest = dist <= dist.min() + TOL
    return bool(dist.min() <= cfg.outcome.params.radius[action] + TOL
                and own["eligible"].to_numpy(bool)[nearest].all())


def baseline_supports(cfg: "SelectorConfig", angle_deg: float, speed_mps: float) -> bool:
    """A natural-state prediction exists: the nearest calibrated angle of the class in the
    baseline rows is unique and within the angle tolerance, and the speed is within that
    angle's calibrated speeds ± the speed tolerance."""
    table = cfg.baseline.table
    rows = table[table["profile_class"] == cfg.profile_class]
    if rows.empty:
        return False
    angles = np.unique(rows["angle_deg"].to_numpy(float))
    gap = np.abs(angles - angle_deg)
    nearest = angles[gap <= gap.min() + TOL]
    if gap.min() > cfg.baseline.params.angle_tol_deg + TOL or len(nearest) > 1:
        return False
    speeds = rows.loc[rows["angle_deg"] == nearest[0], "speed_mps"]
    tol = cfg.baseline.params.speed_tol_mps + TOL
    return bool(speeds.min() - tol <= speed_mps <= speeds.max() + tol)


def in_f_int(state: "TakeoffState", cfg: "SelectorConfig") -> bool:
    """F_int membership of a takeoff state (interval LP with its own wheel budgets and the
    audited selector's half-widths, a_θ, inertias, envelope and dt; docs/platform.md,
    reachability)."""
    # deferred: sim loads PyBullet (~0.8 s); every pipeline command imports this module
    from sim.control.reach import interval_reachable, wheel_budgets

    p = cfg.params
    budgets = wheel_budgets(state.wheel_speeds, p.wheel_inertia, p.pitch_inertia,
                            p.omega_min, p.omega_max)
    return interval_reachable(state.theta0, state.omega0, budgets.b_up, budgets.b_down,
                              p.a_theta, state.flight_time, state.theta_surf, p.theta_half,
                              p.omega_half, p.dt).feasible


def transition_holds(cfg: "SelectorConfig", action: str, angle_deg: float,
                     speed_mps: float) -> bool:
    """Condition 4 at a supported point: natural prediction outside F_int, natural plus
    the action's CalMap increments inside."""
    natural = cfg.baseline.predict(cfg.profile_class, angle_deg, speed_mps).state
    shift = cfg.calmap.query(cfg.profile_class, action, angle_deg, speed_mps)
    candidate = natural.shifted(shift.d_theta0_rad, shift.d_omega0_radps,
                                shift.d_wheel_mean_radps)
    return not in_f_int(natural, cfg) and in_f_int(candidate, cfg)


def point_checks(cfg: "SelectorConfig", query: Query, angle_deg: float,
                 speed_mps: float) -> dict[str, str]:
    """Per candidate preset at one box point: ``ok`` (deployable) or the first condition it
    fails: ``n_safeguard`` (1), ``calmap`` (2), ``outcome`` (3), ``transition`` (4)."""
    params = cfg.params
    n = params.gravity * math.cos(math.radians(angle_deg)) - speed_mps**2 / query.lip_radius_m
    out = {}
    for c in params.candidates:
        if n <= params.n_min:
            out[c] = "n_safeguard"
        elif not calmap_supports(cfg, c, angle_deg, speed_mps):
            out[c] = "calmap"
        elif not outcome_eligible(cfg, c, angle_deg, speed_mps):
            out[c] = "outcome"
        elif not transition_holds(cfg, c, angle_deg, speed_mps):
            out[c] = "transition"
        else:
            out[c] = "ok"
    return out


def _points_text(checks: dict[str, dict[str, str]]) -> str:
    """``nominal=static; mm=- (static: outcome, timed: calmap); ...``."""
    parts = []
    for label, by_preset in checks.items():
        ok = sorted(c for c, r in by_preset.items() if r == "ok")
        failed = ", ".join(f"{c}: {r}" for c, r in by_preset.items() if r != "ok")
        parts.append(f"{label}={'+'.join(ok) or '-'}" + (f" ({failed})" if failed else ""))
    return "; ".join(parts)


def expected_branch(cfg: "SelectorConfig", query: Query) -> Expected:
    """The specified branch of ``query`` under the audited selector configuration ``cfg``
    (its tables, class, bounds and parameters; module docstring)."""
    points = box(query, cfg.angle_err_deg, cfg.speed_err_mps)
    if query.rough:
        return Expected(FALLBACK, NEUTRAL, "rough_runup", "")
    if not all(baseline_supports(cfg, a, v) for _, a, v in points):
        return Expected(FALLBACK, NEUTRAL, "baseline_unsupported", "")
    checks = {label: point_checks(cfg, query, a, v) for label, a, v in points}
    sets = {label: frozenset(c for c, r in by_preset.items() if r == "ok")
            for label, by_preset in checks.items()}
    text = _points_text(checks)
    distinct = set(sets.values())
    if distinct == {frozenset()}:
        return Expected(FALLBACK, NEUTRAL, "no_deployable_preset", text)
    if len(distinct) == 1 and len(only := next(iter(distinct))) == 1:
        return Expected(PRESET, next(iter(only)), "deployable_everywhere", text)
    if frozenset() in distinct or all(len(s) == 1 for s in distinct):
        return Expected(ABSTAIN, NEUTRAL, "box_not_uniform", text)
    return Expected(UNDECIDED, "", "preset_preference", text)
