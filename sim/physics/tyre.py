"""Tyre contact: a progressive radial spring-damper and a brush-type tangential spring,
in place of the rigid wheel–ground contact.

Quantities (per wheel, SI):
- radial deflection δ = r_free − d of the wheel, with d the distance from the wheel centre
  to the nearest point of the ground profile and r_free = r_loaded + δ_ref (the tyre is
  its declared loaded radius at the nominal static load);
- normal force F_n = k δ + k₂ δ² + c δ̇ ≥ 0 along the contact normal (no pull); past the
  bottoming deflection δ_b the rim reaches the road through the squeezed tread: that rim
  impact is a rigid, fully inelastic PyBullet contact of a sphere of radius r_free − δ_b
  (``rim_radius``; sim.vehicle gives the wheel that collision shape), so the solver, with
  the true effective mass, removes the approach velocity (a stiff explicit spring-damper
  here was unstable on the light wheel and returned more energy than it received);
- tangential force from a brush (bristle) model of the tread: the contact patch slides by
  s (2-vector, longitudinal and lateral in the contact plane) under the rim-point slip
  velocity v_s, F_t = −(k_t s + c_t v_s), limited to μ F_n (Coulomb sliding, the bristle
  then follows) — Dahl / LuGre-type friction without the stick-slip memory.
The tyre forces act on the wheel link at the contact point, so the wheel spin and the body
get the friction torque and its reaction through the joints.  Coefficients:
docs/platform.md.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class Tyre:
    enabled: bool
    stiffness_npm: float
    progressive_npm2: float
    damping_nspm: float
    bottoming_deflection_m: float
    longitudinal_stiffness_npm: float
    lateral_stiffness_npm: float
    tangential_damping_nspm: float


def normal_force(p: Tyre, deflection_m: float, deflection_rate_mps: float) -> float:
    """Radial tyre force (N, ≥ 0) at deflection δ and rate δ̇ (both + compressing)."""
    if deflection_m <= 0.0:
        return 0.0
    f = (p.stiffness_npm + p.progressive_npm2 * deflection_m) * deflection_m \
        + p.damping_nspm * deflection_rate_mps
    return max(0.0, f)


def rim_radius(p: Tyre, free_radius_m: float) -> float:
    """Radius (m) of the rigid rim contact: the free radius less the bottoming deflection."""
    return free_radius_m - p.bottoming_deflection_m


def static_deflection(p: Tyre, load_n: float) -> float:
    """Deflection δ (m) at which the spring part carries ``load_n``: k δ + k₂ δ² = load."""
    k, k2 = p.stiffness_npm, p.progressive_npm2
    if k2 == 0.0:
        return load_n / k
    return (-k + math.sqrt(k * k + 4.0 * k2 * load_n)) / (2.0 * k2)


def tangential_force(p: Tyre, slide: list[float], slip: tuple[float, float], dt: float,
                     limit_n: float) -> tuple[float, float]:
    """Brush force (longitudinal, lateral; N) for slip velocity ``slip`` (m/s) over ``dt``.

    ``slide`` (m, the bristle deflection) is advanced in place; when the spring-damper
    force passes ``limit_n`` = μ F_n the patch slides and the bristle is reset to carry
    exactly the limit.
    """
    stiff = (p.longitudinal_stiffness_npm, p.lateral_stiffness_npm)
    c = p.tangential_damping_nspm
    force = [0.0, 0.0]
    for a in (0, 1):
        slide[a] += slip[a] * dt
        force[a] = -(stiff[a] * slide[a] + c * slip[a])
    mag = math.sqrt(force[0] * force[0] + force[1] * force[1])   # not hypot: as forces.c
    if mag > limit_n:
        scale = limit_n / mag
        for a in (0, 1):
            force[a] *= scale
            slide[a] = -(force[a] + c * slip[a]) / stiff[a]
    return force[0], force[1]
