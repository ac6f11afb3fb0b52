"""The compiled force kernel (sim/native/forces.c) against the Python form of the same laws
(sim.physics.forces.ForceLaws): whole runs bit-identical, the quaternion map equal to
PyBullet's, the element force law in both forms, and a build from another source refused
(docs/platform.md, compiled force kernel)."""

from __future__ import annotations

import json
from types import SimpleNamespace

import numpy as np
import pybullet as pb
import pytest

import sim
import sim.native
from sim.physics.forces import ForceLaws, compiled
from sim.terrain import build_terrain, load_mesh_defaults
from sim.vehicle import load_vehicle
from tests.sim.conftest import jump_spec

# the optional suspension laws away from their defaults (sim.vehicle.OPTIONAL_SUSPENSION)
ASYMMETRIC = {"suspension": {"damper_rebound_ratio": 2.5, "stop_rebound_damping": 0.0}}

RUNS = {
    # tyre, aero, motor and drag on; a long flight with DART torque and a landing
    "tabletop 35°/13 DART": jump_spec(35.0, 13.0, airborne="dart"),
    # the lip arc and the static element preset on the face
    "kicker 20°/14 static": jump_spec(20.0, 14.0, action="static", terrain={
        "profile": "kicker", "angle_deg": 20.0, "rise_m": 3.0, "fillet_radius_m": 10.0,
        "lip_radius_m": 22.0, "lip_arc_m": 4.89, "gap_m": 15.0,
        "washboard": None}),
    # the washboard facets under the wheels before the fillet
    "washboard 35°/13": jump_spec(35.0, 13.0, terrain={
        "profile": "tabletop", "angle_deg": 35.0, "rise_m": 3.0, "fillet_radius_m": 10.0,
        "lip_radius_m": None, "lip_arc_m": None, "gap_m": 15.0,
        "washboard": {"amplitude_m": 0.04, "wavelength_m": 2.0, "count": 8}}),
    # a 2.5 : 1 damper and a compression-only bump stop through a hard landing
    "tabletop 35°/13 DART, 2.5:1 damper, hydraulic stop": jump_spec(
        35.0, 13.0, airborne="dart", vehicle=ASYMMETRIC),
}


@pytest.mark.parametrize("name", list(RUNS))
def test_compiled_run_is_bit_identical_to_the_python_laws(name):
    spec = RUNS[name]
    runs = {}
    for forces in ("compiled", "python"):
        with sim.Session(forces=forces) as session:
            runs[forces] = session.run(spec)
    compiled, python = runs["compiled"], runs["python"]
    assert compiled.events["complete"], compiled.events["reason"]
    assert len(compiled.trace) > 500
    assert compiled.trace.equals(python.trace)
    assert (json.dumps(compiled.events, sort_keys=True, default=repr)
            == json.dumps(python.events, sort_keys=True, default=repr))


def test_the_optional_suspension_laws_change_the_run(run_cached):
    """The non-default run above is not the nominal one: the options reach both forms."""
    nominal = run_cached(RUNS["tabletop 35°/13 DART"])
    changed = run_cached(RUNS["tabletop 35°/13 DART, 2.5:1 damper, hydraulic stop"])
    assert changed.events["complete"], changed.events["reason"]
    assert not changed.trace.equals(nominal.trace)


def _fake_pybullet(states, efforts: list) -> SimpleNamespace:
    """A stand-in for the pybullet module: getJointStates returns ``states``,
    setJointMotorControlArray appends the efforts to ``efforts``, stepSimulation does
    nothing (the world without tyre and aero calls nothing else)."""
    return SimpleNamespace(
        TORQUE_CONTROL=pb.TORQUE_CONTROL, WORLD_FRAME=pb.WORLD_FRAME,
        getJointStates=lambda *args, **kw: states,
        setJointMotorControlArray=lambda *args, forces, **kw: efforts.extend(forces),
        stepSimulation=lambda **kw: None, getLinkStates=None, applyExternalForce=None,
        getBasePositionAndOrientation=None, getBaseVelocity=None)


RIGID = {"physics": {p: {"enabled": False} for p in ("tyre", "aero", "motor", "wheel_drag")}}


@pytest.mark.parametrize(("ratio", "fraction"), [(1.0, 1.0), (2.5, 0.0), (2.5, 0.4)])
def test_element_force_law_on_either_side_of_zero_velocity(ratio, fraction):
    """One sub-step's element forces at u = 0, q̇ = ±0.5 m/s, outside the stops (q = 0)
    and 2 cm into the bump stop, against the law written out, in both forms: the damper
    2c/(1+r) in compression and 2rc/(1+r) in rebound; the bump stop's damping times the
    fraction in rebound only."""
    veh = load_vehicle({**RIGID, "suspension": {"damper_rebound_ratio": ratio,
                                                "stop_rebound_damping": fraction}})
    terrain = build_terrain({"profile": "flat"}, load_mesh_defaults())
    c = veh.damper_rate * 0.9                     # as a session's damper_scale passes it
    bump_on = veh.travel_bump + veh.stop_zone
    q_bump = bump_on - 0.02
    corners = [(0.0, -0.5), (0.0, 0.5), (q_bump, -0.5), (q_bump, 0.5)]
    states = [(q, qd, (0.0,) * 6, 0.0) for q, qd in corners] + [(0.0, 0.0, (0.0,) * 6, 0.0)] * 4
    expected = []
    for q, qd in corners:
        rate = (2.0 * ratio * c if qd > 0 else 2.0 * c) / (1.0 + ratio)
        f = veh.spring_rate * (veh.free_extension - q) - rate * qd
        if q < bump_on:
            pen = bump_on - q
            d = veh.stop_damping / veh.stop_zone * (fraction if qd > 0 else 1.0)
            f += veh.stop_coeff * pen ** 2 - d * pen * qd
        expected.append(f)
    efforts = {}
    for name, form in (("python", ForceLaws), ("compiled", compiled)):
        laws = form(veh, terrain, 0.001, c, 1.0, veh.total_mass)
        efforts[name] = []
        laws.bind(_fake_pybullet(states, efforts[name]), 0, 0, range(8), range(4, 8))
        laws.step([0.0] * 4, [0.0] * 4, 1)
    assert efforts["compiled"] == efforts["python"]
    assert efforts["python"][:4] == pytest.approx(expected, rel=1e-12)
    assert efforts["python"][4:] == [0.0] * 4
    if ratio == 1.0 and fraction == 1.0:      # today's law, bit for bit
        for (q, qd), f in zip(corners, efforts["python"][:4], strict=True):
            today = veh.spring_rate * (veh.free_extension + veh.wheel_offset(0.0) - q) - c * qd
            if q < bump_on:
                pen = bump_on - q
                today += veh.stop_coeff * pen * pen - veh.stop_damping / veh.stop_zone * pen * qd
            assert f == today


def test_quaternion_map_is_pybullets():
    """Bullet's btMatrix3x3::setRotation, as pybullet.getMatrixFromQuaternion, bit for bit
    (unit and non-unit quaternions)."""
    kernel = sim.native.load()
    rng = np.random.default_rng(3)
    for q in rng.normal(size=(20_000, 4)).tolist():
        assert kernel.matrix_from_quaternion(q) == pb.getMatrixFromQuaternion(q)


def test_a_kernel_built_from_another_source_is_refused(tmp_path, monkeypatch):
    edited = tmp_path / "forces.c"
    edited.write_bytes(sim.native.SOURCE.read_bytes() + b"/* edited */\n")
    monkeypatch.setattr(sim.native, "SOURCE", edited)
    sim.native.load.cache_clear()
    try:
        with pytest.raises(sim.native.NativeKernelError, match=r"built from another forces\.c"):
            sim.native.load()
        with pytest.raises(sim.native.NativeKernelError):
            sim.Session()            # before any run: no run is recorded as failed
    finally:
        sim.native.load.cache_clear()


def test_the_law_forms_are_named():
    with pytest.raises(ValueError, match="forces: must be one of"):
        sim.Session(forces="fortran")
