"""The compiled force kernel (sim/native/forces.c) against the Python form of the same laws
(sim.physics.forces.ForceLaws): whole runs bit-identical, the quaternion map equal to
PyBullet's, and a build from another source refused (docs/platform.md, compiled force
kernel)."""

from __future__ import annotations

import json

import numpy as np
import pybullet as pb
import pytest

import sim
import sim.native
from tests.sim.conftest import jump_spec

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
