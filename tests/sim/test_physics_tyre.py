"""Tyre contact (physics.tyre; sim.physics.tyre): a progressive radial spring-damper and a
brush tangential force replace the rigid wheel contact.  Documented directions: the
nominal car sits at the declared loaded radius; a 1 m drop onto flat ground deflects the
tyre by a few centimetres (the rigid contact: none; PyBullet soft contact sank 25 cm) and
the peak chassis deceleration falls (compliance in series with the suspension); a hard landing
bottoms the tyres on the rigid, inelastic rim contact and loses energy (an explicit stiff
bottoming spring-damper here returned more energy than it received: the car left the
ground again at +11 m/s and flipped at 40°/13 m/s)."""

import itertools

import pybullet as pb
import pytest

from sim.physics.tyre import normal_force, rim_radius, static_deflection, tangential_force
from sim.terrain import build_terrain, load_mesh_defaults
from sim.vehicle import GRAVITY_MPS2, load_vehicle
from sim.world import World


def test_force_laws():
    p = load_vehicle().physics.tyre
    assert normal_force(p, -0.01, 5.0) == 0.0                    # off the ground: no pull
    assert normal_force(p, 0.001, -10.0) == 0.0                  # never pulls when unloading
    d = static_deflection(p, 3400.0)
    assert normal_force(p, d, 0.0) == pytest.approx(3400.0)
    slide = [0.0, 0.0]
    fx, fy = tangential_force(p, slide, (1.0, 0.0), 0.001, 500.0)
    assert fx == pytest.approx(-500.0) and fy == 0.0             # sliding at μ F_n
    assert p.longitudinal_stiffness_npm * slide[0] == pytest.approx(500.0 - 1000.0)


def _drop(tyre_on: bool, height_m: float = 1.0):
    client = pb.connect(pb.DIRECT)
    try:
        veh = load_vehicle({"physics": {"tyre": {"enabled": tyre_on}}})
        world = World(client, veh, build_terrain({"profile": "flat"}, load_mesh_defaults()),
                      0.001, 1)
        world.place(0.0, 0.0, height=height_m)
        vz, wheel_z, deflection = [], [], []
        for _ in range(800):
            world.step([0.0] * 4, [0.0] * 4)
            s = world.state()
            vz.append(s.vel[2])
            wheel_z.append(min(p[2] for p in s.wheel_pos))
            deflection.append(max(s.tyre_deflection))
        peak_g = max(b - a for a, b in itertools.pairwise(vz)) / 0.001 / GRAVITY_MPS2
        return veh, min(wheel_z), max(deflection), peak_g
    finally:
        pb.disconnect(physicsClientId=client)


def test_static_ride_height_is_the_loaded_radius(run_cached):
    from tests.sim.conftest import flat_spec
    tr = run_cached(flat_spec()).trace
    assert tr.z_m.iloc[-1] == pytest.approx(tr.z_m.iloc[0], abs=1e-3)
    assert tr.z_m.iloc[-1] == pytest.approx(0.627, abs=2e-3)     # chassis COM at static ride height


def test_tyre_deflects_on_landing_and_lowers_peak_deceleration():
    veh, wheel_z_tyre, defl, peak_tyre = _drop(True)
    _, wheel_z_rigid, defl_rigid, peak_rigid = _drop(False)
    assert defl_rigid == 0.0 and wheel_z_rigid == pytest.approx(veh.wheel_radius, abs=2e-3)
    assert 0.03 < defl < 0.10                                  # measured 0.069 m from 1 m
    assert wheel_z_tyre == pytest.approx(veh.wheel_radius + veh.tyre_reference_deflection
                                         - defl, abs=1e-3)
    assert peak_tyre < 0.7 * peak_rigid                         # measured 8.2 g vs 15.7 g


def test_rim_is_the_rigid_contact_inside_the_tyre():
    veh = load_vehicle()
    free = veh.wheel_radius + veh.tyre_reference_deflection
    assert rim_radius(veh.physics.tyre, free) == pytest.approx(free - 0.12)
    assert f'<sphere radius="{rim_radius(veh.physics.tyre, free)!r}"/>' in veh.urdf()
    rigid = load_vehicle({"physics": {"tyre": {"enabled": False}}})
    assert f'<sphere radius="{rigid.wheel_radius!r}"/>' in rigid.urdf()


def test_hard_landing_is_dissipative(run_cached):
    """40°/13 m/s with the nose-up preset (first contact at −10.7 m/s, rear first): the
    landing bottoms the suspension and the tyres.  Measured: the mass-averaged vertical
    velocity rebounds to +3.6 m/s (restitution 0.33: the elastic energy stored in the
    bottomed tyres, ≈ 4 × 2.6 kJ, and springs comes back; with rigid wheel contacts +0.6 m/s),
    the vertical plus pitch kinetic energy falls from 79.5 kJ to at most 8.9 kJ from 0.1 s
    after contact on (rigid contacts: 63.9 → 11.0 kJ), and the pitch rate stays at or below
    5.5 rad/s (the super-elastic state: −13 rad/s, then a flip)."""
    from tests.sim.conftest import jump_spec
    run = run_cached(jump_spec(angle=40.0, speed=13.0, action="static"))
    ev, tr = run.events, run.trace
    assert ev["complete"]
    before = tr[tr.t_s <= ev["first_contact_t_s"]].iloc[-1]
    post = tr[tr.phase == "P2"]
    v_in = before.vz_massavg_mps
    assert v_in < -10.0
    assert post.vz_massavg_mps.max() < 0.4 * -v_in
    assert post.pitch_rate_radps.abs().max() < 6.0
    assert post.pitch_rad.abs().max() < 0.5
    veh = load_vehicle()

    def energy(rows):   # vertical and pitch kinetic energy of the whole car (J)
        return (0.5 * veh.total_mass * rows.vz_massavg_mps ** 2
                + 0.5 * veh.pitch_inertia * rows.pitch_rate_radps ** 2)

    after = post[post.t_s > ev["first_contact_t_s"] + 0.1]
    assert energy(after).max() < 0.15 * energy(before)
