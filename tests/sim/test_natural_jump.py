"""Natural 35°/13 m/s tabletop jump (paper Fig. 3; docs/findings.md, the platform): a
prototype of this platform measured takeoff pitch 33.3°, rate −0.665 rad/s (front leaves
first), flight 1.55 s."""

import math

from tests.sim.conftest import jump_spec


def test_natural_jump_takeoff_and_landing(run_cached):
    ev = run_cached(jump_spec()).events
    assert ev["complete"] and ev["reason"] == "ok"
    assert abs(math.degrees(ev["takeoff_pitch_rad"]) - 35.0) < 5.0
    assert ev["takeoff_pitch_rate_radps"] < 0.0            # front leaves first: nose-down
    assert ev["takeoff_t_s"] < ev["liftoff_t_s"] < ev["apex_t_s"] < ev["first_contact_t_s"]
    assert 1.0 < ev["first_contact_t_s"] - ev["takeoff_t_s"] < 2.5
    assert ev["first_contact_pitch_rad"] < 0.0              # lands nose-down uncontrolled
    assert ev["latch_x_m"] < ev["fillet_start_x_m"] < ev["face_start_x_m"] < ev["lip_x_m"]
    assert abs(ev["entry_speed_mps"] - 13.0) < 0.05


def test_trace_phases_and_columns(run_cached):
    run = run_cached(jump_spec())
    tr = run.trace
    assert list(tr.phase.drop_duplicates()) == ["P0", "P1", "P2"]
    assert tr.t_s.diff().dropna().round(9).eq(0.01).all()
    p1 = tr[tr.phase == "P1"]
    assert not p1[[f"contact_{c}" for c in ("fl", "fr", "rl", "rr")]].to_numpy().any()
    assert tr.t_s.iloc[-1] - run.events["first_contact_t_s"] >= 2.0 - 1e-9


def test_nose_up_preset_raises_takeoff_pitch(run_cached):
    natural = run_cached(jump_spec()).events
    preset = run_cached(jump_spec(action="static")).events
    gain = math.degrees(preset["takeoff_pitch_rad"] - natural["takeoff_pitch_rad"])
    assert gain > 1.0
    assert preset["preset_done_before_fillet"]
    assert preset["first_contact_pitch_rad"] > natural["first_contact_pitch_rad"]


def test_timed_preset_releases_and_restores_before_liftoff(run_cached):
    ev = run_cached(jump_spec(speed=11.5, action="timed")).events
    assert ev["action_executed"] == "timed"
    assert ev["pulse_start_t_s"] < ev["pulse_end_t_s"] < ev["liftoff_t_s"]
    assert abs(ev["pulse_end_t_s"] - ev["pulse_start_t_s"] - 0.12) < 0.011


def test_torque_bias_splits_drive_on_the_ramp(run_cached):
    run = run_cached(jump_spec(action="torque_bias"))
    on_ramp = run.trace[(run.trace.x_m > 0.5) & (run.trace.phase == "P0")]
    assert len(on_ramp) > 20
    assert (on_ramp.wheel_torque_nm_fl < on_ramp.wheel_torque_nm_rl).all()
    assert on_ramp.wheel_torque_nm_fl.max() <= 0.5 * 350.0 + 1e-9
    assert run.events["complete"]


def test_events_are_flat_and_json_serialisable(run_cached):
    import json

    from sim.telemetry import COLUMNS, EVENT_DEFAULTS
    run = run_cached(jump_spec())
    assert set(EVENT_DEFAULTS) <= set(run.events)
    assert all(isinstance(v, bool | int | float | str) for v in run.events.values())
    json.dumps(run.events)
    assert tuple(run.trace.columns) == COLUMNS
