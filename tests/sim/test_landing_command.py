"""The landing-end element command ``controller.params.landing_u`` (docs/platform.md;
paper Sec. V-C, Table I "landing-end variants"): applied from the apex through P2, it
leaves everything up to the apex as it was, and the in-air stroke it makes turns the
body only by the internal reaction (total angular momentum is conserved).

Runs: the 20 deg / 13 m/s tabletop of ``landing_end_20_13``, nose-up preset released at
liftoff (airborne_u = 0), without and with a landing command; no nuisance, so the two
runs are identical until the command differs."""

import math

import numpy as np
import pytest

from sim.vehicle import CORNERS, load_vehicle
from tests.sim.conftest import jump_spec

ZERO = [0.0, 0.0, 0.0, 0.0]
LIFT = [1.0, 1.0, 1.0, 1.0]
NOSE_DOWN = [-1.0, -1.0, 1.0, 1.0]
CMD = [f"stroke_cmd_{c}" for c in CORNERS]
ELEMENT = [f"element_u_{c}" for c in CORNERS]


def _spec(landing_u=None) -> dict:
    params = {"airborne_u": ZERO}
    if landing_u is not None:
        params["landing_u"] = landing_u
    return jump_spec(angle=20.0, speed=13.0, action="static",
                     controller={"action": "static", "airborne": "none", "params": params})


def _row(run, key: str) -> int:
    return round(run.events[key] / 0.01)


def test_landing_command_starts_at_the_apex_and_leaves_takeoff_untouched(run_cached):
    ref, lift = run_cached(_spec()), run_cached(_spec(LIFT))
    assert ref.events["complete"] and lift.events["complete"]
    assert math.isnan(ref.events["landing_cmd_t_s"])
    assert lift.events["landing_cmd_t_s"] == lift.events["apex_t_s"]
    for key, value in ref.events.items():
        if key.startswith(("takeoff_", "liftoff_", "latch_", "apex_")):
            assert lift.events[key] == value, key
    apex = _row(lift, "apex_t_s")
    assert apex == _row(ref, "apex_t_s")
    a, b = ref.trace, lift.trace
    # the state and every command up to the apex; the apex row's command is the first
    # landing command (a row holds the command applied over the following step)
    same = [c for c in a.columns if c not in CMD]
    assert a.loc[:apex, same].equals(b.loc[:apex, same])
    assert a.loc[:apex - 1, CMD].equals(b.loc[:apex - 1, CMD])
    assert (b.loc[apex:, CMD].to_numpy() == LIFT).all()
    assert (a.loc[apex:, CMD].to_numpy() == ZERO).all()
    # the element state leaves the reference's path on the step after the apex (the front
    # elements, still slewing down from the released preset, turn back up at 2 /s)
    n = min(len(a), len(b))
    moved = np.flatnonzero((a.loc[:n - 1, ELEMENT].to_numpy()
                            != b.loc[:n - 1, ELEMENT].to_numpy()).any(axis=1))
    assert moved[0] == apex + 1
    assert b.loc[apex + 1, "element_u_fl"] == pytest.approx(b.loc[apex, "element_u_fl"] + 0.02)


def test_in_air_nose_down_stroke_turns_the_body_by_the_internal_reaction(run_cached):
    """Nose-down landing command (front retract, rear extend) against the reference, at the
    last step before either first contact: the body pitch difference is the momentum
    exchange of the unsprung masses, Δθ = Σ m_u x_i Δq_i / I_yy (x_i corner position,
    Δq_i the extra stroke since the apex, + extends), nose-down and well under 1 deg."""
    veh = load_vehicle()
    ref, nd = run_cached(_spec()), run_cached(_spec(NOSE_DOWN))
    apex = _row(nd, "apex_t_s")
    k = min(_row(ref, "first_contact_t_s"), _row(nd, "first_contact_t_s")) - 1
    assert (nd.trace.loc[apex:k, "phase"] == "P1").all()
    a, b = ref.trace, nd.trace
    dq = [(b.at[k, f"stroke_m_{c}"] - b.at[apex, f"stroke_m_{c}"])
          - (a.at[k, f"stroke_m_{c}"] - a.at[apex, f"stroke_m_{c}"]) for c in CORNERS]
    m_u = veh.hub_mass + veh.wheel_mass
    predicted = sum(m_u * x * d for x, d in zip(veh.corner_x, dq, strict=True)) / veh.pitch_inertia
    measured = b.at[k, "pitch_rad"] - a.at[k, "pitch_rad"]
    assert predicted < -0.002                  # the stroke happened, in the air
    assert measured == pytest.approx(predicted, rel=0.2)
    assert -math.radians(1.0) < measured < 0.0
