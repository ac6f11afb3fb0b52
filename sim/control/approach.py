"""P0 approach: proportional speed law on wheel torque and braking profiles (paper Sec. III-C, IV;
docs/platform.md, run phases and controllers).

The law acts on the horizontal forward COM speed v (m/s).  Cruise: per-wheel torque
τ = sat(K_v (v_target − v), ±τ_drive) with the 350 N·m plateau (paper Sec. IV).  A braking
profile (speed gate reshape at a_brake,shape, refusal at a_brake,stop) ramps the reference
down at the declared deceleration with a feed-forward of m a r / 4 per wheel, bounded by
the per-wheel braking torque.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from sim.vehicle import Vehicle


@dataclass
class Braking:
    """Reference ramp v_ref(t) = max(goal, v0 − a (t − t0))."""

    t0: float
    v0: float
    goal: float
    decel: float

    def reference(self, t: float) -> float:
        return max(self.goal, self.v0 - self.decel * (t - self.t0))


class SpeedController:
    """Per-wheel mean drive torque for the approach (N·m)."""

    def __init__(self, vehicle: Vehicle, target_mps: float):
        self.vehicle = vehicle
        self.target = target_mps
        self.gain = vehicle.approach["speed_gain_nm_per_mps"]
        self.braking: Braking | None = None

    def brake(self, t: float, v: float, goal: float, decel: float) -> None:
        """Start braking from speed ``v`` at time ``t`` to ``goal`` at ``decel`` (m/s²)."""
        self.braking = Braking(t0=t, v0=v, goal=goal, decel=decel)
        self.target = goal

    def torque(self, t: float, v: float) -> float:
        veh = self.vehicle
        if self.braking is None:
            tau = self.gain * (self.target - v)
            return max(-veh.drive_torque_max, min(veh.drive_torque_max, tau))
        b = self.braking
        v_ref = b.reference(t)
        ff = -veh.total_mass * b.decel * veh.wheel_radius / 4.0 if v_ref > b.goal else 0.0
        tau = ff + self.gain * (v_ref - v)
        return max(-veh.brake_torque_max, min(veh.drive_torque_max, tau))


def distribute(tau_mean: float, split_front: float | None, bound: float) -> list[float]:
    """Per-wheel torques fl fr rl rr from the mean: front wheels get 2 f τ, rear 2 (1 − f)
    τ, each clipped to ±``bound`` (torque bias: the paper's same-hardware fore/aft split,
    Table I; ``None`` is an even split)."""
    if split_front is None:
        tau = max(-bound, min(bound, tau_mean))
        return [tau, tau, tau, tau]
    front = max(-bound, min(bound, 2.0 * split_front * tau_mean))
    rear = max(-bound, min(bound, 2.0 * (1.0 - split_front) * tau_mean))
    return [front, front, rear, rear]


def latch_distance(v: float, t_act: float, a_brake_stop: float, d_margin: float) -> float:
    """d_latch = max(v t_act, v² / (2 a_brake,stop) + d_margin) before the lip (paper III-C)."""
    return max(v * t_act, v * v / (2.0 * a_brake_stop) + d_margin)


def stopping_distance(v: float, goal: float, decel: float) -> float:
    """Distance to brake from v to goal at constant deceleration (m)."""
    return max(0.0, (v * v - goal * goal) / (2.0 * decel)) if decel > 0 else math.inf
