"""Torque–speed envelope of a wheel motor: peak torque up to the base speed, constant
power above it.

Quantity: the largest driving torque (N·m) the motor can give at wheel spin Ω relative to
the hub, τ_env(Ω) = min(τ_peak, P / |Ω|), the standard envelope of a permanent-magnet
traction motor (constant torque to the base speed Ω_b = P / τ_peak, field weakening above).
It bounds only the motoring quadrant (τ Ω > 0); a torque opposing the spin is taken by the
friction brake and is not power-limited.  Coefficients and how they reconcile the paper's
350 N·m plateau and 1200 N·m airborne bound: docs/platform.md.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Motor:
    enabled: bool
    peak_torque_nm: float
    peak_power_w: float


def limit(p: Motor, torque_nm: float, spin_radps: float) -> float:
    """``torque_nm`` clipped to the motor envelope at ``spin_radps`` (N·m)."""
    if torque_nm * spin_radps <= 0.0:
        return torque_nm
    bound = min(p.peak_torque_nm, p.peak_power_w / abs(spin_radps))
    return max(-bound, min(bound, torque_nm))
