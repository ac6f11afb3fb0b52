"""Endpoints on synthetic traces with known answers (paper Sec. IV;
docs/statistics.md, endpoints; docs/interfaces.md, run table)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from analysis.cfc import cfc_filter
from analysis.endpoints import (
    ENDPOINT_COLUMNS,
    EndpointParams,
    find_events,
    run_endpoints,
    vertical_accel_g,
)

DEG = math.pi / 180


def endpoints(make_trace, make_record, complete=True, params=None, **kw):
    trace, info = make_trace(**kw)
    out = run_endpoints(trace, make_record(complete, info["face_start_x_m"]), params)
    return out, trace, info


def test_columns_are_the_interface(make_trace, make_record):
    out, _, _ = endpoints(make_trace, make_record)
    assert tuple(out) == ENDPOINT_COLUMNS
    expected = {
        "liftoff", "first_contact_ok", "post_touchdown_ok", "window_complete", "tumble",
        "first_contact_pitch_rad", "first_contact_roll_rad", "first_contact_t_s",
        "flight_time_s", "takeoff_v_mps", "takeoff_pitch_rad", "takeoff_pitch_rate_radps",
        "takeoff_wheel_speed_radps_fl", "takeoff_wheel_speed_radps_fr",
        "takeoff_wheel_speed_radps_rl", "takeoff_wheel_speed_radps_rr",
        "takeoff_wheel_speed_mean_radps", "timebase_ok", "dt_eff_s", "peak_decel_g",
        "peak_decel_cfc10_g", "max_abs_wheel_speed_radps", "wheel_over_125_7",
        "wheel_over_200", "wheel_over_221_2", "liftoff_window_s", "max_abs_roll_post_rad",
    }
    assert set(out) == expected


def test_ballistic_arc_known_answers(make_trace, make_record):
    out, trace, info = endpoints(make_trace, make_record, vz0=6.0, fc_after_apex=40)
    ev = find_events(trace, info["face_start_x_m"], EndpointParams())
    assert (ev.liftoff, ev.takeoff, ev.apex, ev.first_contact) == (
        info["liftoff"], info["takeoff"], info["apex"], info["first_contact"])
    assert ev.apex == 120 + math.ceil(6.0 / (9.81 * 0.01))
    assert out["liftoff"] is True
    assert out["first_contact_ok"] is True
    assert out["post_touchdown_ok"] is True
    assert out["window_complete"] is True
    assert out["tumble"] is False
    assert out["first_contact_t_s"] == pytest.approx(info["first_contact"] * 0.01)
    assert out["flight_time_s"] == pytest.approx((info["first_contact"] - 120) * 0.01)
    assert out["first_contact_pitch_rad"] == pytest.approx(-0.2)
    assert out["takeoff_v_mps"] == pytest.approx(info["takeoff_v"])
    assert out["takeoff_pitch_rad"] == 0.5
    assert out["takeoff_pitch_rate_radps"] == -0.4
    assert [out[f"takeoff_wheel_speed_radps_{c}"] for c in ("fl", "fr", "rl", "rr")] == [
        40.0, 41.0, 42.0, 43.0]
    assert out["takeoff_wheel_speed_mean_radps"] == 41.5
    assert out["timebase_ok"] is True
    assert out["dt_eff_s"] == pytest.approx(0.01, rel=1e-12)
    assert out["liftoff_window_s"] == pytest.approx(0.03)   # front leaves 3 steps early
    assert out["max_abs_wheel_speed_radps"] == 43.0
    assert not (out["wheel_over_125_7"] or out["wheel_over_200"] or out["wheel_over_221_2"])
    assert out["max_abs_roll_post_rad"] == 0.0


def test_peak_deceleration(make_trace, make_record):
    out, trace, info = endpoints(make_trace, make_record)
    k = info["first_contact"]
    v_before = trace["vz_massavg_mps"].iat[k - 1]
    assert out["peak_decel_g"] == pytest.approx(-v_before / 0.01 / 9.80665)
    acc = vertical_accel_g(trace["t_s"].to_numpy(), trace["vz_massavg_mps"].to_numpy())
    filt = cfc_filter(acc, 100.0, 10)
    assert out["peak_decel_cfc10_g"] == pytest.approx(filt[k - 1:k - 1 + 200].max())
    assert 0 < out["peak_decel_cfc10_g"] < out["peak_decel_g"]


def test_first_contact_bounds(make_trace, make_record):
    out, _, _ = endpoints(make_trace, make_record, theta_fc=-36 * DEG)
    assert out["first_contact_ok"] is False and out["post_touchdown_ok"] is False
    out, _, _ = endpoints(make_trace, make_record, theta_fc=-34.9 * DEG)
    assert out["first_contact_ok"] is True
    out, _, _ = endpoints(make_trace, make_record, roll_fc=31 * DEG)
    assert out["first_contact_ok"] is False


def test_roll_excursion_in_window_fails_post_touchdown_only(make_trace, make_record):
    out, _, _ = endpoints(make_trace, make_record, post_roll=32 * DEG)
    assert out["first_contact_ok"] is True
    assert out["post_touchdown_ok"] is False
    assert out["tumble"] is False
    assert out["max_abs_roll_post_rad"] == pytest.approx(32 * DEG)


def test_tumble(make_trace, make_record):
    out, _, _ = endpoints(make_trace, make_record, post_pitch=90 * DEG)
    assert out["tumble"] is True
    assert out["first_contact_ok"] is True
    assert out["post_touchdown_ok"] is False
    out, _, _ = endpoints(make_trace, make_record, post_roll=81 * DEG)
    assert out["tumble"] is True


def test_incomplete_window(make_trace, make_record):
    # exactly 200 steps from first contact: complete; 199: incomplete
    out, _, _ = endpoints(make_trace, make_record, n_post=200)
    assert out["window_complete"] is True
    out, _, _ = endpoints(make_trace, make_record, n_post=199)
    assert out["window_complete"] is False
    assert out["first_contact_ok"] is True
    assert out["post_touchdown_ok"] is False


def test_corrupted_time_base(make_trace, make_record):
    """Half the physics time per control step: Δt_eff = 5 ms, flagged."""
    out, _, _ = endpoints(make_trace, make_record, dt_physics=0.005, vz0=3.0)
    assert out["timebase_ok"] is False
    assert out["dt_eff_s"] == pytest.approx(0.005, rel=1e-9)
    # tolerance is a parameter
    out, _, _ = endpoints(make_trace, make_record, dt_physics=0.0102,
                          params={"timebase_rtol": 0.03})
    assert out["timebase_ok"] is True
    out, _, _ = endpoints(make_trace, make_record, dt_physics=0.0102)
    assert out["timebase_ok"] is False


def test_incomplete_run_fails_every_success_endpoint(make_trace, make_record):
    out, _, _ = endpoints(make_trace, make_record, complete=False)
    assert out["first_contact_ok"] is False
    assert out["post_touchdown_ok"] is False
    assert out["window_complete"] is False
    assert out["liftoff"] is True                      # measured facts still reported
    assert out["first_contact_pitch_rad"] == pytest.approx(-0.2)


def test_no_liftoff(make_trace, make_record):
    trace, info = make_trace()
    for c in ("fl", "fr", "rl", "rr"):
        trace[f"contact_{c}"] = True
    out = run_endpoints(trace, make_record(True, info["face_start_x_m"]))
    assert out["liftoff"] is False
    assert out["first_contact_ok"] is False and out["post_touchdown_ok"] is False
    assert math.isnan(out["first_contact_t_s"]) and math.isnan(out["takeoff_v_mps"])
    assert out["timebase_ok"] is True and math.isnan(out["dt_eff_s"])
    assert math.isnan(out["peak_decel_g"])


def test_liftoff_needs_the_ramp_face_and_three_steps(make_trace, make_record):
    trace, info = make_trace()
    # a 5-step wheel-free bump on the run-up before the face: not a liftoff
    # a 2-step wheel-free hop on the face: not a liftoff either
    for c in ("fl", "fr", "rl", "rr"):
        trace.loc[40:44, f"contact_{c}"] = False
        trace.loc[105:106, f"contact_{c}"] = False
    ev = find_events(trace, info["face_start_x_m"], EndpointParams())
    assert ev.liftoff == info["liftoff"]
    # without the face gate the bump would be taken
    ev = find_events(trace, math.nan, EndpointParams())
    assert ev.liftoff == 40


def test_chassis_contact_counts_as_first_contact(make_trace, make_record):
    out, _, info = endpoints(make_trace, make_record, body_contact_only=True)
    assert out["first_contact_t_s"] == pytest.approx(info["first_contact"] * 0.01)


@pytest.mark.parametrize("peak, over", [
    (125.7, (False, False, False)),
    (130.0, (True, False, False)),
    (200.0, (True, False, False)),
    (-210.0, (True, True, False)),
    (221.3, (True, True, True)),
])
def test_hard_limit_audit(make_trace, make_record, peak, over):
    out, _, _ = endpoints(make_trace, make_record, wheel_peak=peak)
    assert out["max_abs_wheel_speed_radps"] == abs(peak)
    assert (out["wheel_over_125_7"], out["wheel_over_200"], out["wheel_over_221_2"]) == over


def test_params_from_mapping_and_bad_params():
    assert EndpointParams.from_mapping({"window_s": 1.0}).window_steps == 100
    with pytest.raises(ValueError, match="unknown endpoint parameter"):
        EndpointParams.from_mapping({"window_sec": 1.0})
    with pytest.raises(ValueError, match="must be positive"):
        EndpointParams(window_s=-1.0)
    with pytest.raises(ValueError, match="finite number"):
        EndpointParams(cfc=math.nan)


def test_shorter_window_parameter(make_trace, make_record):
    out, _, _ = endpoints(make_trace, make_record, n_post=150, params={"window_s": 1.5})
    assert out["window_complete"] is True


def test_bad_trace_and_record(make_trace, make_record):
    trace, info = make_trace()
    rec = make_record(True, info["face_start_x_m"])
    with pytest.raises(ValueError, match=r"missing column\(s\) \['vz_massavg_mps'\]"):
        run_endpoints(trace.drop(columns="vz_massavg_mps"), rec)
    with pytest.raises(ValueError, match="strictly increasing"):
        run_endpoints(trace.iloc[::-1], rec)
    with pytest.raises(ValueError, match="'complete'"):
        run_endpoints(trace, {"face_start_x_m": 0.0})
    with pytest.raises(ValueError, match="face_start_x_m"):
        run_endpoints(trace, {"complete": True})
    with pytest.raises(ValueError, match="DataFrame"):
        run_endpoints(trace.to_dict(), rec)


def test_record_may_be_a_series(make_trace, make_record):
    import pandas as pd
    trace, info = make_trace()
    out = run_endpoints(trace, pd.Series(make_record(True, info["face_start_x_m"])))
    assert out["post_touchdown_ok"] is True


def test_nan_tail_of_a_blown_up_run(make_trace, make_record):
    trace, info = make_trace()
    k = info["first_contact"] + 20
    trace.loc[k:, ["vz_massavg_mps", "pitch_rad", "roll_rad"]] = np.nan
    out = run_endpoints(trace, make_record(False, info["face_start_x_m"]))
    assert out["post_touchdown_ok"] is False
    assert np.isfinite(out["peak_decel_g"])


@pytest.mark.parametrize("empty", [None, "frame", "no-columns"])
def test_run_without_trace_rows_is_an_endpoint_failure(make_trace, make_record, empty):
    import pandas as pd
    trace, _ = make_trace()
    t = {None: None, "frame": trace.iloc[:0], "no-columns": pd.DataFrame()}[empty]
    out = run_endpoints(t, make_record(False))
    assert tuple(out) == ENDPOINT_COLUMNS
    assert not (out["liftoff"] or out["first_contact_ok"] or out["post_touchdown_ok"]
                or out["window_complete"] or out["wheel_over_221_2"])
    assert out["timebase_ok"] is True and math.isnan(out["dt_eff_s"])
