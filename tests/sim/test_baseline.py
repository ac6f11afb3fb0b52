"""Baseline prediction table (sim/control/baseline.py; docs/selector.md, baseline
prediction table)."""

from __future__ import annotations

import json
import math

import pandas as pd
import pytest

from sim.control.baseline import (
    TABLE_COLUMNS,
    VALUE_SOURCES,
    BaselineParams,
    BaselineTable,
)

WHEELS = ("fl", "fr", "rl", "rr")


def run_row(angle, speed, pitch, action="neutral", cls="tabletop", flight=1.5, wheel=40.0):
    row = dict(profile_class=cls, angle_deg=angle, speed_mps=speed, action=action,
               takeoff_pitch_rad=pitch, takeoff_pitch_rate_radps=-0.5 + pitch / 10,
               flight_time_s=flight, theta_surf_rad=0.0)
    row.update({f"takeoff_wheel_speed_radps_{c}": wheel + i for i, c in enumerate(WHEELS)})
    return row


@pytest.fixture(scope="module")
def calibration() -> pd.DataFrame:
    rows = [run_row(35.0, 12.0, p) for p in (0.50, 0.60, 0.55)]            # median 0.55
    rows += [run_row(35.0, 13.0, p, flight=f) for p, f in ((0.61, 1.6), (0.65, 1.7),
                                                           (0.90, 1.8), (0.63, 1.9))]
    rows += [run_row(35.0, 13.0, 5.0, action="static")]                      # not natural
    rows += [run_row(35.0, 13.0, math.nan)]                                  # no takeoff
    rows += [run_row(40.0, 13.0, 0.70)]
    return pd.DataFrame(rows)


@pytest.fixture(scope="module")
def table(calibration) -> BaselineTable:
    return BaselineTable.from_calibration(calibration)


def test_medians_at_calibration_points(table):
    frame = table.to_frame().set_index(["angle_deg", "speed_mps"])
    assert tuple(table.to_frame().columns) == TABLE_COLUMNS
    assert frame.loc[(35.0, 12.0), "n_runs"] == 3
    assert frame.loc[(35.0, 13.0), "n_runs"] == 4       # static and NaN rows dropped
    assert frame.loc[(35.0, 12.0), "theta0_rad"] == pytest.approx(0.55)
    assert frame.loc[(35.0, 13.0), "theta0_rad"] == pytest.approx(0.64)
    assert frame.loc[(35.0, 13.0), "flight_time_s"] == pytest.approx(1.75)
    p = table.predict("tabletop", 35.0, 13.0)
    assert p.supported and p.reason == "ok" and p.angle_deg == 35.0
    assert p.state.theta0 == pytest.approx(0.64) and p.state.flight_time == pytest.approx(1.75)
    assert p.state.wheel_speeds == (40.0, 41.0, 42.0, 43.0)


def test_linear_in_speed_and_held_within_the_tolerance(table):
    mid = table.predict("tabletop", 35.0, 12.25)
    assert mid.state.theta0 == pytest.approx(0.55 + 0.25 * (0.64 - 0.55))
    held = table.predict("tabletop", 35.0, 13.25)            # inclusive tolerance 0.25 m/s
    assert held.supported and held.state.theta0 == pytest.approx(0.64)
    near = table.predict("tabletop", 36.0, 12.25)            # snapped to the 35° row
    assert near.angle_deg == 35.0 and near.state == mid.state


@pytest.mark.parametrize("cls, angle, speed, reason", [
    ("tabletop", 35.0, 13.3, "speed_outside"),
    ("tabletop", 35.0, 11.7, "speed_outside"),
    ("tabletop", 40.0, 12.5, "speed_outside"),               # 40° is calibrated at 13 only
    ("tabletop", 31.0, 13.0, "angle_outside"),
    ("tabletop", 37.5, 13.0, "angle_ambiguous"),
    ("kicker_r35", 20.0, 15.0, "no_entry"),
])
def test_unsupported_outside(table, cls, angle, speed, reason):
    p = table.predict(cls, angle, speed)
    assert (p.supported, p.reason, p.state) == (False, reason, None)


def test_tolerances_are_parameters(calibration):
    strict = BaselineTable.from_calibration(calibration, BaselineParams(0.0, 0.0))
    assert strict.predict("tabletop", 35.0, 13.0).supported
    assert strict.predict("tabletop", 35.0, 13.01).reason == "speed_outside"
    assert strict.predict("tabletop", 35.2, 13.0).reason == "angle_outside"


def test_records_round_trip_and_are_json_safe(table):
    records = table.to_records()
    json.dumps(records, allow_nan=False)
    back = BaselineTable.from_records(records)
    assert back.to_frame().equals(table.to_frame())


def test_invalid_tables_raise(calibration, table):
    with pytest.raises(ValueError, match="lack columns"):
        BaselineTable.from_calibration(calibration.drop(columns="flight_time_s"))
    dup = pd.concat([table.to_frame(), table.to_frame().iloc[:1]])
    with pytest.raises(ValueError, match="duplicated"):
        BaselineTable(dup)
    bad = table.to_frame().assign(flight_time_s=0.0)
    with pytest.raises(ValueError, match="positive"):
        BaselineTable(bad)
    assert set(VALUE_SOURCES.values()) <= set(calibration.columns)
