"""Airborne pitch reachability: DART's exact-pair certificate and the interval audit.

Model (paper Sec. III A; docs/platform.md, reachability): the body pitch obeys
θ̈ = α(t) with |α| ≤ a_θ, and the wheel momentum bounds the cumulative rate change,
−B↓ ≤ ω(t) − ω₀ ≤ B↑ for every t in [0, T]. Pitch and pitch rate are positive nose-up;
angles in rad, rates in rad/s.

- :func:`wheel_budgets` gives (B↑, B↓) from per-wheel spins.
- :func:`exact_pair_certificate` is DART's null-then-correct closed form for the exact
  terminal pair (θ_surf, 0): sufficient (an inner approximation), so a failure means
  "uncertified", not "unsafe"; a rate or time violation proves the pair unreachable.
- :func:`interval_reachable` decides membership in F_int (terminal rectangle
  |θ(T) − θ_surf| ≤ θ̄, |ω(T)| ≤ ω̄) for the model discretised with α piecewise constant
  over cells of at most ``dt``, as a linear program (HiGHS). Zero half-widths give the
  exact-pair test of the same discretised model.

Direction of the discretisation error: piecewise-constant controls are a subset of all
controls and the rate bound is checked at the cell ends, where the piecewise-linear ω
attains its extremes, so LP-feasible implies feasible in the continuous model. The
converse fails only near the boundary: averaging a continuous control over each cell
keeps |α| ≤ a_θ, ω at every cell end and hence the budget and ω(T), and moves θ(T) by at
most a_θ h²/4 per cell in which the control switches (h = cell length). The
null-then-correct control switches at most three times, so a state the closed form
certifies is LP-feasible once the pitch half-width is at least
:func:`certificate_theta_slack` = a_θ h² (a 4/3 margin over 3 a_θ h²/4).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    import scipy.sparse

THETA_HALF_DEFAULT = math.radians(35.0)
"""θ̄: pitch half-width of the interval terminal set (paper Sec. IV), rad."""
OMEGA_HALF_DEFAULT = math.radians(25.0)
"""ω̄: pitch-rate half-width of the interval terminal set (paper Sec. IV), rad/s."""
DT_DEFAULT = 0.01
"""Cell length of the discretised model: the 10 ms control period, s."""
EXCESS_TOL = 1e-9
"""Normalised terminal excess at or below which the LP counts as feasible (solver noise)."""


@dataclass(frozen=True)
class Budgets:
    """Directional rate budgets from wheel momentum, rad/s.

    ``b_up`` bounds the nose-up rate change the wheels can still give (throttle headroom
    up to Ω_max), ``b_down`` the nose-down change (brake headroom down to Ω_min).
    """

    b_up: float
    b_down: float


def wheel_budgets(
    wheel_speeds_radps,
    wheel_inertia,
    pitch_inertia: float,
    omega_min: float = -125.7,
    omega_max: float = 125.7,
) -> Budgets:
    """B↑ = Σ I_i [Ω_max − Ω_i]₊ / I_yy and B↓ = Σ I_i [Ω_i − Ω_min]₊ / I_yy over the
    certification envelope [Ω_min, Ω_max] (default ±125.7 rad/s, paper Sec. IV).

    Sign convention (DART law, paper Sec. III-D): Ω_i > 0 is forward roll; a throttle
    torque speeds the wheels up and its reaction pitches the body nose-up, so
    ω − ω₀ = Σ I_i ΔΩ_i / I_yy. A nose-up correction therefore spends throttle headroom
    Ω_max − Ω_i: forward wheel speed lowers B↑ and raises B↓ (at +40 rad/s on all four
    wheels with the paper's platform, B↑ ≈ 0.20 rad/s and B↓ ≈ 0.39 rad/s: nose-up is the
    tighter direction). A wheel already beyond the envelope contributes zero, not a
    negative amount.

    ``wheel_inertia`` is a scalar (same for every wheel) or one value per wheel, kg·m²;
    ``pitch_inertia`` is I_yy, kg·m²; the envelope [omega_min, omega_max] is in rad/s.
    """
    speeds = np.asarray(wheel_speeds_radps, dtype=float)
    inertia = np.broadcast_to(np.asarray(wheel_inertia, dtype=float), speeds.shape)
    if speeds.ndim != 1 or speeds.size == 0:
        raise ValueError("wheel_speeds_radps must be a non-empty 1-D sequence")
    if not (np.all(np.isfinite(speeds)) and np.all(np.isfinite(inertia))):
        raise ValueError("wheel speeds and inertias must be finite")
    if np.any(inertia < 0) or not pitch_inertia > 0:
        raise ValueError("inertias must be non-negative and pitch_inertia positive")
    if not omega_min < omega_max:
        raise ValueError("omega_min must be below omega_max")
    b_up = float(np.sum(inertia * np.maximum(omega_max - speeds, 0.0)) / pitch_inertia)
    b_down = float(np.sum(inertia * np.maximum(speeds - omega_min, 0.0)) / pitch_inertia)
    return Budgets(b_up=b_up, b_down=b_down)


@dataclass(frozen=True)
class ExactPairCertificate:
    """Result of the null-then-correct certificate (steps 1–3 of
    :func:`exact_pair_certificate`).

    ``reason``: ``ok``, ``rate_infeasible`` (ω₀ outside [−B↑, B↓]), ``time_infeasible``
    (t₁ > T) or ``residual_exceeds_envelope`` (|Δ| > D). Margins that step 1 or 2 did not
    reach are NaN. ``residual_margin`` is D − |Δ| (≥ 0 iff step 3 passes), rad.
    """

    certified: bool
    reason: str
    t1: float
    theta1: float
    t_remaining: float
    b_up_after: float
    b_down_after: float
    residual: float
    envelope: float
    residual_margin: float


def rest_to_rest_envelope(t_remaining: float, a_theta: float, budget: float) -> float:
    """D(T₁, a_θ, w): largest rest-to-rest pitch displacement in T₁ with |α| ≤ a_θ and
    peak rate w (DART Theorem 3; step 3 of the certificate), rad.

    D = a T₁²/4 when w ≥ a T₁/2 (bang-bang triangle), else w (T₁ − w/a) (trapezoid).
    """
    if budget >= a_theta * t_remaining / 2.0:
        return a_theta * t_remaining**2 / 4.0
    return budget * (t_remaining - budget / a_theta)


def _check_common(theta0, omega0, b_up, b_down, a_theta, T, theta_surf) -> None:
    values = (theta0, omega0, b_up, b_down, a_theta, T, theta_surf)
    if not all(math.isfinite(v) for v in values):
        raise ValueError(f"non-finite reachability input: {values}")
    if b_up < 0 or b_down < 0:
        raise ValueError("budgets must be non-negative")
    if not (a_theta > 0 and T > 0):
        raise ValueError("a_theta and T must be positive")


def exact_pair_certificate(
    theta0: float,
    omega0: float,
    b_up: float,
    b_down: float,
    a_theta: float,
    T: float,
    theta_surf: float = 0.0,
) -> ExactPairCertificate:
    """DART's null-then-correct closed form for the terminal pair (θ_surf, 0): sufficient,
    an inner approximation (failure means uncertified, not unsafe).

    1. rate feasibility −B↑ ≤ ω₀ ≤ B↓ and t₁ = |ω₀|/a_θ ≤ T;
    2. after nulling θ₁ = θ₀ + ω₀ t₁/2, T₁ = T − t₁, B↑' = B↑ + ω₀, B↓' = B↓ − ω₀;
    3. Δ = θ_surf − θ₁ must satisfy |Δ| ≤ D(T₁, a_θ, w), w = B↑' if Δ > 0 else B↓'.
    """
    _check_common(theta0, omega0, b_up, b_down, a_theta, T, theta_surf)
    nan = math.nan
    if not -b_up <= omega0 <= b_down:
        return ExactPairCertificate(False, "rate_infeasible", nan, nan, nan, nan, nan, nan,
                                    nan, nan)
    t1 = abs(omega0) / a_theta
    if t1 > T:
        return ExactPairCertificate(False, "time_infeasible", t1, nan, nan, nan, nan, nan,
                                    nan, nan)
    theta1 = theta0 + omega0 * t1 / 2.0
    t_rem = T - t1
    b_up_after = b_up + omega0
    b_down_after = b_down - omega0
    residual = theta_surf - theta1
    budget = b_up_after if residual > 0 else b_down_after
    envelope = rest_to_rest_envelope(t_rem, a_theta, budget)
    margin = envelope - abs(residual)
    certified = margin >= 0.0
    return ExactPairCertificate(
        certified=certified,
        reason="ok" if certified else "residual_exceeds_envelope",
        t1=t1,
        theta1=theta1,
        t_remaining=t_rem,
        b_up_after=b_up_after,
        b_down_after=b_down_after,
        residual=residual,
        envelope=envelope,
        residual_margin=margin,
    )


def discretisation(T: float, dt: float = DT_DEFAULT) -> tuple[int, float]:
    """Cells of the discretised model for flight time T: (N, h) with N = ⌈T/dt⌉ (at least
    one; a relative 1e-9 guard keeps T = k·dt at k cells) and uniform h = T/N ≤ dt.

    The horizon is therefore always exactly T; when T is not a multiple of dt the cells
    are slightly shorter than dt, never longer.
    """
    if not (T > 0 and dt > 0):
        raise ValueError("T and dt must be positive")
    n = max(1, math.ceil(T / dt * (1.0 - 1e-9)))
    return n, T / n


def certificate_theta_slack(a_theta: float, T: float, dt: float = DT_DEFAULT) -> float:
    """a_θ h²: pitch half-width (rad) under which the discretised LP accepts every state the
    closed form certifies (module docstring), with h from :func:`discretisation`."""
    _, h = discretisation(T, dt)
    return a_theta * h * h


@dataclass(frozen=True)
class IntervalResult:
    """Membership of the discretised model's initial state in the interval preimage.

    ``excess`` is the LP optimum s* = min over admissible controls of the smallest s ≥ 0
    with |θ(T) − θ_surf| ≤ θ̄ + s·35° and |ω(T)| ≤ ω̄ + s·25°/s: 0 inside, otherwise how
    far the best control misses the rectangle in units of the default half-widths
    (dimensionless). ``feasible`` = solver success and s* ≤ EXCESS_TOL. ``theta_T`` and
    ``omega_T`` are the terminal state of the optimal control (rad, rad/s).
    """

    feasible: bool
    status: int
    message: str
    excess: float
    theta_T: float
    omega_T: float
    n_steps: int
    h: float


@lru_cache(maxsize=64)
def _lp_structure(n: int) -> tuple[scipy.sparse.csr_array, np.ndarray]:
    """Inequality matrix of the LP for N cells, cached by N (the call-dependent part is
    four entries of the excess column, returned as their positions in ``data``).

    Variables r_1..r_N, then s. r_k is the cumulative rate change ω_k − ω₀ in units of
    a_θ h. Rows 0..2N−1: |r_k − r_{k−1}| ≤ 1 (|α_k| ≤ a_θ, r_0 = 0). Rows 2N..2N+3: ±ω and
    ±θ terminal rows from ω(T) − ω₀ = a_θ h r_N and θ(T) − θ₀ − ω₀ T =
    a_θ h² (Σ_{k<N} r_k + r_N / 2) (exact for piecewise-linear ω), each with coefficient
    −1 on s as a placeholder.
    """
    import scipy.sparse  # deferred: scipy costs ~0.4 s of import; only selector runs solve LPs

    diff = scipy.sparse.eye_array(n, format="csr") - scipy.sparse.eye_array(
        n, k=-1, format="csr"
    )
    omega_row = np.zeros(n)
    omega_row[-1] = 1.0
    theta_row = np.ones(n)
    theta_row[-1] = 0.5
    terminal = np.vstack([omega_row, -omega_row, theta_row, -theta_row])
    a_ub = scipy.sparse.vstack(
        [
            scipy.sparse.hstack([scipy.sparse.vstack([diff, -diff]),
                                 scipy.sparse.csr_array((2 * n, 1))]),
            scipy.sparse.csr_array(np.column_stack([terminal, -np.ones(4)])),
        ],
        format="csr",
    )
    a_ub.sort_indices()
    s_positions = a_ub.indptr[2 * n + 1 : 2 * n + 5] - 1  # s is the last column of each row
    return a_ub, s_positions


def interval_reachable(
    theta0: float,
    omega0: float,
    b_up: float,
    b_down: float,
    a_theta: float,
    T: float,
    theta_surf: float = 0.0,
    theta_half: float = THETA_HALF_DEFAULT,
    omega_half: float = OMEGA_HALF_DEFAULT,
    dt: float = DT_DEFAULT,
) -> IntervalResult:
    """Interval audit F_int (paper Sec. III C; docs/platform.md, reachability): can some
    α_k, |α_k| ≤ a_θ, piecewise constant over the N = ⌈T/dt⌉ cells of
    :func:`discretisation`, keep −B↓ ≤ ω_k − ω₀ ≤ B↑ at every cell end and reach
    |θ(T) − θ_surf| ≤ θ̄, |ω(T)| ≤ ω̄?

    Solved as one elastic LP (scipy.optimize.linprog, HiGHS) that minimises the normalised
    excess s (see :class:`IntervalResult`), so it always has a solution and reports a
    distance when the state is outside. Zero half-widths give the exact-pair test of the
    discretised model (necessary and sufficient for it). Half-widths in rad and rad/s.
    """
    _check_common(theta0, omega0, b_up, b_down, a_theta, T, theta_surf)
    if not (theta_half >= 0 and omega_half >= 0):
        raise ValueError("half-widths must be non-negative")
    n, h = discretisation(T, dt)
    cached, s_positions = _lp_structure(n)
    omega_unit = a_theta * h
    theta_unit = a_theta * h * h
    theta_free = theta0 + omega0 * T - theta_surf
    # Terminal rows scaled by their unit: ±(coef·r) − s·scale/unit ≤ (half ∓ free)/unit.
    a_ub = cached.copy()
    a_ub.data[s_positions] = [
        -OMEGA_HALF_DEFAULT / omega_unit,
        -OMEGA_HALF_DEFAULT / omega_unit,
        -THETA_HALF_DEFAULT / theta_unit,
        -THETA_HALF_DEFAULT / theta_unit,
    ]
    b_ub = np.concatenate(
        [
            np.ones(2 * n),
            [
                (omega_half - omega0) / omega_unit,
                (omega_half + omega0) / omega_unit,
                (theta_half - theta_free) / theta_unit,
                (theta_half + theta_free) / theta_unit,
            ],
        ]
    )
    bounds = [(-b_down / omega_unit, b_up / omega_unit)] * n + [(0.0, None)]
    cost = np.zeros(n + 1)
    cost[-1] = 1.0
    import scipy.optimize  # deferred: as scipy.sparse in _lp_structure

    res = scipy.optimize.linprog(cost, A_ub=a_ub, b_ub=b_ub, bounds=bounds, method="highs")
    if res.status != 0:
        return IntervalResult(False, int(res.status), str(res.message), math.nan, math.nan,
                              math.nan, n, h)
    r = res.x[:n]
    excess = max(float(res.x[-1]), 0.0)
    return IntervalResult(
        feasible=excess <= EXCESS_TOL,
        status=0,
        message=str(res.message),
        excess=excess,
        theta_T=theta_surf + theta_free + theta_unit * float(r[:-1].sum() + r[-1] / 2),
        omega_T=omega0 + omega_unit * float(r[-1]),
        n_steps=n,
        h=h,
    )
