"""Momentum exchange in flight (docs/platform.md, reachability: the wheel budgets): a wheel-torque
pulse in zero g changes the body pitch rate by Σ I_w ΔΩ / I_yy (nose-up positive) and conserves
total angular momentum. Runs with the protocol's physics options (motor envelope, spin-down drag,
aero: zero airspeed here), which change ΔΩ but not the exchange."""

import numpy as np
import pybullet as pb
import pytest

from sim.vehicle import load_vehicle
from tests.sim.conftest import zero_g_world


def angular_momentum(client: int, body: int, joints: tuple[int, ...]) -> np.ndarray:
    """Total angular momentum about the system COM from every link's COM state."""
    parts = []
    pos, orn = pb.getBasePositionAndOrientation(body, physicsClientId=client)
    vel, ang = pb.getBaseVelocity(body, physicsClientId=client)
    parts.append((-1, pos, orn, vel, ang))
    for j, st in zip(joints, pb.getLinkStates(body, joints, computeLinkVelocity=1,
                                               computeForwardKinematics=1,
                                               physicsClientId=client), strict=True):
        parts.append((j, st[0], st[1], st[6], st[7]))
    masses = [pb.getDynamicsInfo(body, j, physicsClientId=client)[0] for j, *_ in parts]
    com = sum(m * np.asarray(p[1]) for m, p in zip(masses, parts, strict=True)) / sum(masses)
    vcom = sum(m * np.asarray(p[3]) for m, p in zip(masses, parts, strict=True)) / sum(masses)
    total = np.zeros(3)
    for m, (j, p, o, v, w) in zip(masses, parts, strict=True):
        inertia = np.diag(pb.getDynamicsInfo(body, j, physicsClientId=client)[2])
        rot = np.asarray(pb.getMatrixFromQuaternion(o)).reshape(3, 3)
        total += m * np.cross(np.asarray(p) - com, np.asarray(v) - vcom)
        total += rot @ inertia @ rot.T @ np.asarray(w)
    return total


@pytest.fixture(name="zero_g_world")
def zero_g_world_fixture():
    veh = load_vehicle()
    with zero_g_world(veh) as world:
        for j in world.susp_joints:   # springs unloaded in zero g: start at free extension
            pb.resetJointState(world.body, j, veh.free_extension, 0.0,
                               physicsClientId=world.client)
        yield world


def test_wheel_torque_pulse_changes_pitch_rate_by_momentum_exchange(zero_g_world):
    world = zero_g_world
    veh = world.vehicle
    s0 = world.state()
    l0 = angular_momentum(world.client, world.body, world.all_joints)
    for _ in range(30):                       # +1200 N·m on all wheels for 0.3 s
        world.step([1200.0] * 4, [0.0] * 4)
    for _ in range(10):                       # then coast
        world.step([0.0] * 4, [0.0] * 4)
    s1 = world.state()
    d_spin = sum(b - a for a, b in zip(s0.wheel_speed, s1.wheel_speed, strict=True))
    predicted = veh.wheel_spin_inertia * d_spin / veh.pitch_inertia
    measured = s1.pitch_rate - s0.pitch_rate
    assert measured > 0.3                     # throttle → nose-up (0.70 without the motor
                                              # envelope, 0.43 with it)
    assert measured == pytest.approx(predicted, rel=0.02)
    wheel_momentum = veh.wheel_spin_inertia * d_spin
    drift = np.linalg.norm(angular_momentum(world.client, world.body, world.all_joints) - l0)
    assert drift / wheel_momentum < 0.005


def test_element_stroke_in_zero_g_turns_the_body_by_the_internal_reaction(zero_g_world):
    """A nose-down element stroke (front retract, rear extend; the landing-end command of
    landing_end_20_13) in flight: total angular momentum stays at its initial zero, and the
    body turns nose-down by the unsprung masses' exchange Σ m_u x_i Δq_i / I_yy."""
    world = zero_g_world
    veh = world.vehicle
    s0 = world.state()
    l0 = angular_momentum(world.client, world.body, world.all_joints)
    peak = 0.0
    for _ in range(100):                      # 1 s: the 2 /s slew and the spring settle
        world.step([0.0] * 4, [-1.0, -1.0, 1.0, 1.0])
        peak = max(peak, abs(world.state().pitch_rate))
    s1 = world.state()
    dq = [b - a for a, b in zip(s0.stroke, s1.stroke, strict=True)]
    m_u = veh.hub_mass + veh.wheel_mass
    predicted = sum(m_u * x * d for x, d in zip(veh.corner_x, dq, strict=True)) / veh.pitch_inertia
    measured = s1.pitch - s0.pitch
    assert dq[0] < -0.05 and dq[2] > 0.04     # front retracted, rear extended
    assert measured == pytest.approx(predicted, rel=0.02)
    assert -np.radians(1.0) < measured < 0.0
    drift = np.linalg.norm(angular_momentum(world.client, world.body, world.all_joints) - l0)
    assert drift / (veh.pitch_inertia * peak) < 0.005
