"""Aerodynamic load (physics.aero; sim.physics.aero).  Documented directions: drag opposes
the airspeed, so the car takes off slower and flies shorter; the cross-flow pitching
moment (centre of pressure aft of the COM) turns the nose toward the relative wind, so
with the nose above the flight path (α > 0, most of a tabletop flight) it pitches the nose
down."""

import pybullet as pb
import pytest

from sim.physics.aero import body_force, pitching_moment
from sim.vehicle import load_vehicle
from tests.sim.conftest import jump_spec, zero_g_world

AERO_OFF = {"physics": {"aero": {"enabled": False}}}


def test_force_and_moment_signs():
    p = load_vehicle().physics.aero
    fx, fy, fz = body_force(p, (13.0, 0.0, -5.0))          # nose 21° above the path
    assert fx < 0.0 and fy == 0.0 and fz > 0.0
    assert fx == pytest.approx(-0.5 * 1.2 * 1.17 * 169.0)
    assert pitching_moment(p, (13.0, 0.0, -5.0)) < 0.0     # nose-down toward the wind
    assert pitching_moment(p, (13.0, 0.0, 5.0)) > 0.0


def _flight(run, steps=None):
    """Events, flight distance, and the pitch-rate change over the first ``steps`` P1 rows
    (all of them by default)."""
    ev, tr = run.events, run.trace
    p1 = tr[tr.phase == "P1"]
    window = p1 if steps is None else p1.iloc[:steps]
    rate_change = window.pitch_rate_radps.iloc[-1] - window.pitch_rate_radps.iloc[0]
    return ev, p1.x_m.iloc[-1] - p1.x_m.iloc[0], rate_change


def test_aero_lowers_takeoff_speed_and_flight_distance(run_cached):
    on, dist_on, _ = _flight(run_cached(jump_spec()))
    off, dist_off, _ = _flight(run_cached(jump_spec(vehicle=AERO_OFF)))
    assert on["takeoff_v_mps"] < off["takeoff_v_mps"]
    assert dist_on < dist_off


@pytest.mark.parametrize("aero", [True, False])
def test_aero_pitches_the_nose_toward_the_relative_wind_in_flight(aero):
    """In zero g, the body level and flying at 13 m/s forward and 5 m/s down (the nose
    above the flight path, α = 21°), nothing but aero acts on the pitch: it turns the nose
    down (pitch rate < 0) with aero on and leaves it at rest without.  (A whole run cannot
    show this cleanly: aero also changes the takeoff state and the wheels' spin-down, which
    move the in-flight pitch rate by as much.)"""
    veh = load_vehicle(None if aero else AERO_OFF)
    with zero_g_world(veh) as world:
        pb.resetBaseVelocity(world.body, (13.0, 0.0, -5.0), (0.0, 0.0, 0.0),
                             physicsClientId=world.client)
        for _ in range(50):
            world.step([0.0] * 4, [0.0] * 4)
        rate = world.state().pitch_rate
    if aero:
        assert rate < -5e-4   # measured -1.5e-3 rad/s (the drag at the chassis offsets part)
    else:
        assert abs(rate) < 1e-6


def test_aero_flight_passes_the_time_base_check(run_cached):
    """With aero on, the preset flight at 35°/13 read Δt_eff = 9.857 ms by the drag-free
    formula (1.43 % off: excluded); with the logged aero impulse it is the 10 ms period."""
    from analysis.endpoints import run_endpoints

    run = run_cached(jump_spec(action="static"))
    assert run.trace.aero_dvz_mps.abs().max() > 0.01
    out = run_endpoints(run.trace, run.events)
    assert out["timebase_ok"]
    assert out["dt_eff_s"] == pytest.approx(0.01, rel=0.002)
    off = run_cached(jump_spec(action="static", vehicle=AERO_OFF))
    assert (off.trace.aero_dvz_mps == 0.0).all()
