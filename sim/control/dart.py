"""DART airborne law and spin guard (paper Sec. III-D, inherited from DART;
docs/platform.md, controllers).

Each 10 ms step in P1: T_rem from the ballistic prediction to the landing surface,
ω_ref = (θ_surf − θ) / max(T_rem, t_min), per-wheel τ = sat(K (ω_ref − ω_θ), ±τ_max),
the same on all four wheels (throttle: wheels speed up, body nose-up).  The spin guard
(200 rad/s) removes, predictively over one control step, any torque that would carry a
wheel past the guard.
"""

from __future__ import annotations

import math


def remaining_flight_time(clearance_m: float, vz_mps: float, g: float) -> float:
    """Time until the lowest wheel, now ``clearance_m`` above the landing surface and
    moving with the COM at ``vz_mps``, reaches it on a ballistic path (s)."""
    h = max(0.0, clearance_m)
    return (vz_mps + math.sqrt(vz_mps * vz_mps + 2.0 * g * h)) / g


def dart_torque(theta: float, omega: float, theta_surf: float, t_rem: float, gain: float,
                t_min: float, tau_max: float) -> float:
    """Per-wheel torque of the rate-tracking law (N·m, + speeds the wheels up)."""
    omega_ref = (theta_surf - theta) / max(t_rem, t_min)
    return max(-tau_max, min(tau_max, gain * (omega_ref - omega)))


def spin_guard(torques: list[float], wheel_speeds: tuple[float, ...], guard: float,
               dt: float, i_wheel: float, i_pitch: float) -> list[float]:
    """Clip each torque so its wheel's predicted relative spin after ``dt`` stays within
    ±``guard``.  In flight the relative spin obeys Ω̇_i = τ_i / I_w + Σ_j τ_j / I_yy
    (the body's reaction); a wheel already at the guard gets no torque raising |Ω|."""
    total = sum(torques)
    out = []
    for tau, omega in zip(torques, wheel_speeds, strict=True):
        others = (total - tau) / i_pitch
        gain = 1.0 / i_wheel + 1.0 / i_pitch
        predicted = omega + dt * (tau * gain + others)
        if predicted > guard and tau > 0.0:
            tau = max(0.0, ((guard - omega) / dt - others) / gain)
        elif predicted < -guard and tau < 0.0:
            tau = min(0.0, ((-guard - omega) / dt - others) / gain)
        out.append(tau)
    return out
