"""DART airborne law and spin guard (paper Sec. III-D; docs/platform.md, controllers)."""

import math

from tests.sim.conftest import jump_spec

WHEELS = [f"wheel_speed_radps_{c}" for c in ("fl", "fr", "rl", "rr")]
TORQUES = [f"wheel_torque_nm_{c}" for c in ("fl", "fr", "rl", "rr")]


def _p1(run):
    return run.trace[run.trace.phase == "P1"]


def test_dart_moves_landing_pitch_toward_surface(run_cached):
    natural = run_cached(jump_spec()).events
    dart = run_cached(jump_spec(airborne="dart")).events
    assert dart["complete"] and dart["theta_surf_rad"] == 0.0
    assert abs(dart["first_contact_pitch_rad"]) < abs(natural["first_contact_pitch_rad"]) / 4
    assert abs(math.degrees(dart["first_contact_pitch_rad"])) < 3.0


# The guard tests fly the 30°/13 m/s tabletop with the protocol's physics options: there the
# natural first contact is the steepest (−24°, measured on a prototype of this platform),
# DART drives the wheels hardest and the spins reach the guard (measured 199.9 rad/s
# guarded, 227.8 unguarded).  At 35°/13 the motor's power limit (physics.motor: 350 N·m left
# at 200 rad/s) keeps DART's wheels at 193 rad/s, guarded or not, so the guard never acts
# there (it did without the envelope).
GUARD_CASE = {"angle": 30.0, "speed": 13.0}


def test_guard_keeps_every_driven_wheel_below_200(run_cached):
    run = run_cached(jump_spec(airborne="dart", **GUARD_CASE))
    p1 = _p1(run)
    spins = p1[WHEELS].to_numpy()
    torques = p1[TORQUES].to_numpy()
    assert spins.max() > 195.0                       # the guard is active in this condition
    assert abs(spins).max() < 200.5                  # reaction of the other wheels only
    at_guard = abs(spins) >= 200.0
    assert (torques[at_guard] * spins[at_guard] <= 0.0).all()


def test_unguarded_ablation_exceeds_200(run_cached):
    run = run_cached(jump_spec(airborne="dart_unguarded", **GUARD_CASE))
    assert abs(_p1(run)[WHEELS].to_numpy()).max() > 205.0
    assert run.events["max_abs_wheel_speed_radps"] > 205.0


def test_spin_guard_prediction_unit():
    from sim.control.dart import spin_guard
    out = spin_guard([1200.0, 1200.0, -1200.0, 0.0], (195.0, 200.0, -199.0, 10.0), 200.0,
                     0.01, 1.2, 2043.0)
    assert 0.0 < out[0] < 1200.0 and out[1] == 0.0 and -1200.0 < out[2] < 0.0
    assert out[3] == 0.0
