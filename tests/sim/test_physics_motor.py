"""Motor torque–speed envelope (protocol/vehicle.yaml physics.motor; sim.physics.motor):
peak torque to the base speed, constant power above, so airborne authority falls as the
wheels spin up (paper: 1200 N·m effective airborne bound, 350 N·m plateau)."""

import pytest

from sim.physics.motor import limit
from sim.vehicle import load_vehicle
from tests.sim.conftest import zero_g_world


def test_envelope_values():
    m = load_vehicle().physics.motor
    assert m.enabled
    assert limit(m, 1200.0, 30.0) == 1200.0                   # below base speed 58.3 rad/s
    assert limit(m, 1200.0, 200.0) == pytest.approx(350.0)     # at the spin guard
    assert limit(m, 1200.0, 125.7) == pytest.approx(556.9, abs=0.1)
    assert limit(m, -1200.0, 200.0) == -1200.0                 # braking: friction brake
    assert limit(m, -1200.0, -200.0) == pytest.approx(-350.0)  # motoring in reverse


def _spin_up(motor_on: bool):
    """Zero g, +1200 N·m on all wheels from rest for 0.3 s: wheel spin per control step."""
    with zero_g_world(load_vehicle({"physics": {"motor": {"enabled": motor_on}}})) as world:
        spins = [world.state().wheel_speed[0]]
        for _ in range(30):
            world.step([1200.0] * 4, [0.0] * 4)
            spins.append(world.state().wheel_speed[0])
        return spins


def test_power_limit_lowers_airborne_wheel_acceleration_at_high_spin():
    on, off = _spin_up(True), _spin_up(False)
    accel = lambda s, k: (s[k + 1] - s[k]) / 0.01          # noqa: E731
    assert accel(on, 2) == pytest.approx(accel(off, 2), rel=0.01)   # below base speed
    high = next(k for k, w in enumerate(on) if w > 150.0)
    assert accel(on, high) < 0.6 * accel(off, high)
    assert on[-1] < 0.7 * off[-1]
