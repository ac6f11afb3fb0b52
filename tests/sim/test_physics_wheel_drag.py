"""Wheel spin-down drag (physics.wheel_drag; sim.physics.wheel_drag): a coasting wheel in
flight slows and the body takes the reaction, Δω_body = I_w Σ ΔΩ / I_yy (nose-up
positive), so spinning-down forward wheels pitch the body nose-down."""

import pybullet as pb
import pytest

from sim.physics.wheel_drag import drag_torque
from sim.vehicle import load_vehicle
from tests.sim.conftest import zero_g_world


def test_drag_torque_opposes_spin():
    p = load_vehicle().physics.wheel_drag
    assert drag_torque(p, 100.0) == pytest.approx(-(3.0 + 0.02 * 100.0), rel=1e-6)
    assert drag_torque(p, -50.0) == pytest.approx(3.0 + 0.02 * 50.0, rel=1e-6)
    assert drag_torque(p, 0.0) == 0.0


def _coast(drag_on: bool):
    """Zero g, wheels spinning at 100 rad/s relative to the body, 1 s coasting."""
    veh = load_vehicle({"physics": {"wheel_drag": {"enabled": drag_on}}})
    with zero_g_world(veh) as world:
        for j in world.wheel_joints:
            pb.resetJointState(world.body, j, 0.0, 100.0, physicsClientId=world.client)
        s0 = world.state()
        for _ in range(100):
            world.step([0.0] * 4, [0.0] * 4)
        return veh, s0, world.state()


def test_spin_down_slows_the_wheels_and_the_body_gets_the_reaction():
    veh, s0, s1 = _coast(True)
    d_spin = sum(b - a for a, b in zip(s0.wheel_speed, s1.wheel_speed, strict=True))
    assert d_spin / 4 == pytest.approx(-(3.0 + 0.02 * 100.0) / 1.2, rel=0.05)  # ≈ −4.2 rad/s
    d_rate = s1.pitch_rate - s0.pitch_rate
    assert d_rate < 0.0                                    # nose-down reaction
    assert d_rate == pytest.approx(veh.wheel_spin_inertia * d_spin / veh.pitch_inertia,
                                   rel=0.03)
    _, c0, c1 = _coast(False)
    assert c1.wheel_speed[0] == pytest.approx(c0.wheel_speed[0], abs=1e-3)
    assert abs(c1.pitch_rate - c0.pitch_rate) < 1e-4
