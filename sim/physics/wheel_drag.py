"""Wheel spin-down drag: bearing, residual brake and motor drag torque on each wheel.

Quantity: torque on the wheel about its spin axis (N·m), reacting on the hub (hence the
body) through the joint, τ = −(T_c tanh(Ω / Ω_s) + c_v Ω) for the spin Ω relative to the
hub.  T_c is the speed-independent (Coulomb) part: wheel-bearing friction plus the residual
drag of released brake pads; c_v the speed-proportional part: motor iron and windage
losses.  The tanh with a small Ω_s (numerical) makes the Coulomb part smooth through
Ω = 0.  Coefficients: docs/platform.md.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class WheelDrag:
    enabled: bool
    coulomb_nm: float
    viscous_nms: float          # N·m per rad/s
    smoothing_radps: float


def drag_torque(p: WheelDrag, spin_radps: float) -> float:
    """Drag torque on a wheel spinning at ``spin_radps`` relative to its hub (N·m)."""
    return -(p.coulomb_nm * math.tanh(spin_radps / p.smoothing_radps)
             + p.viscous_nms * spin_radps)
