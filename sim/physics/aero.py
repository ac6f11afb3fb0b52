"""Aerodynamic load on the body: cross-flow drag and the pitching moment it makes.

Quantity: force on the chassis (N) from the airspeed (still air: the COM velocity), with
per-axis cross-flow drag in body axes (Hoerner, *Fluid-Dynamic Drag*, 1965, ch. 3: the
normal-force component of an inclined bluff body follows the cross-flow velocity),
F_b = −½ ρ (CdA_x u|u|, CdA_y v|v|, CdA_z w|w|), applied at the centre of pressure
x_cp on the body x axis.  The body-z (cross-flow) force at x_cp gives the pitching moment
M = x_cp F_z (nose-up positive); with x_cp < 0 it turns the nose toward the relative wind
(weathercock-stable), so a body whose nose is above its flight path (angle of attack
α = atan2(−w, u) > 0) is pitched nose-down.  Coefficients: docs/platform.md.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Aero:
    enabled: bool
    air_density_kgpm3: float
    drag_area_x_m2: float       # C_d A along the body x axis (frontal)
    drag_area_y_m2: float       # side
    drag_area_z_m2: float       # plan (cross-flow through the underside / roof)
    centre_of_pressure_x_m: float   # cross-flow centre of pressure, + forward of the chassis COM


def body_force(p: Aero, vel_body: tuple[float, float, float]) -> tuple[float, float, float]:
    """Aerodynamic force in body axes (N) for the COM velocity ``vel_body`` in body axes."""
    u, v, w = vel_body
    half_rho = 0.5 * p.air_density_kgpm3
    return (-half_rho * p.drag_area_x_m2 * u * abs(u),
            -half_rho * p.drag_area_y_m2 * v * abs(v),
            -half_rho * p.drag_area_z_m2 * w * abs(w))


def pitching_moment(p: Aero, vel_body: tuple[float, float, float]) -> float:
    """Nose-up pitching moment about the chassis COM (N·m) of the cross-flow force."""
    return p.centre_of_pressure_x_m * body_force(p, vel_body)[2]
