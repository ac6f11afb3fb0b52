"""Time-step convergence (docs/findings.md, the platform: time step): 1 ms physics against
0.5 ms at 35°/13 m/s.

With the protocol's physics options (tyre force in place of the rigid wheel contact;
docs/platform.md) the measured 1 ms − 0.5 ms differences are: takeoff speed +0.08 %, pitch
+0.01 %, pitch rate at the last-contact step +0.40 %, wheel spins −0.06 / −0.29 % (fl / rl),
flight time 0.00 %, pitch rate 0.1 s into the flight +0.29 %.  With rigid wheel contacts
the last-contact pitch rate was 2.39 % apart (a sub-step shift of the rear-wheel release
inside the lift-off window); the smooth tyre force release removes that.
"""

import pytest

from tests.sim.conftest import jump_spec


@pytest.fixture(scope="module")
def pair(run_cached):
    return run_cached(jump_spec()), run_cached(jump_spec(physics_dt_s=0.0005))


@pytest.mark.parametrize("key", ["takeoff_v_mps", "takeoff_pitch_rad",
                                 "takeoff_wheel_speed_radps_fl",
                                 "takeoff_wheel_speed_radps_rl"])
def test_takeoff_state_within_1_percent(pair, key):
    coarse, fine = (run.events for run in pair)
    assert coarse[key] == pytest.approx(fine[key], rel=0.01)


def test_flight_time_and_flight_pitch_rate_within_1_percent(pair):
    flight, rate = [], []
    for run in pair:
        ev, tr = run.events, run.trace
        flight.append(ev["first_contact_t_s"] - ev["takeoff_t_s"])
        row = tr.iloc[(tr.t_s - (ev["liftoff_t_s"] + 0.1)).abs().argmin()]
        assert row.phase == "P1"
        rate.append(row.pitch_rate_radps)
    assert flight[0] == pytest.approx(flight[1], rel=0.01)
    assert rate[0] == pytest.approx(rate[1], rel=0.01)


def test_last_contact_pitch_rate_within_1_percent(pair):
    coarse, fine = (run.events for run in pair)
    assert coarse["takeoff_pitch_rate_radps"] == pytest.approx(
        fine["takeoff_pitch_rate_radps"], rel=0.01)
