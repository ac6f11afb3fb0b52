"""CalMap: paired medians, inverse-distance query, support, mirror (sim/control/calmap.py)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from sim.control.calmap import TABLE_COLUMNS, CalMap, CalMapParams, SupportScales

SHIFTS = {  # (angle_deg, speed_mps) → true paired shift (Δθ₀, Δω_θ0, ΔΩ̄) of "static"
    (30.0, 13.0): (0.060, 0.10, 4.0),
    (35.0, 13.0): (0.058, 0.12, 6.0),
    (40.0, 13.0): (0.050, 0.14, 8.0),
    (35.0, 12.0): (0.052, -0.05, 2.0),
}
TIMED = {(35.0, 11.5): (0.0, 0.16, 10.0)}


def calibration_runs(n_pairs: int = 5, seed: int = 0) -> pd.DataFrame:
    """Neutral and preset runs per pair; the preset − neutral difference of each pair is the
    true shift plus symmetric noise, so the median over pairs recovers the true shift."""
    rng = np.random.default_rng(seed)
    noise = np.linspace(-1.0, 1.0, n_pairs)  # symmetric: median is exactly 0
    rows = []
    for action, table in (("static", SHIFTS), ("timed", TIMED)):
        for (angle, speed), shift in table.items():
            for p in range(n_pairs):
                base = rng.normal([0.55, -0.6, 36.0], [0.02, 0.05, 1.0])
                e = noise[p]
                common = dict(profile_class="tabletop", angle_deg=angle, speed_mps=speed,
                              session=p % 2, pair=p)
                rows.append({**common, "action": "neutral",
                             "takeoff_pitch_rad": base[0],
                             "takeoff_pitch_rate_radps": base[1],
                             "takeoff_wheel_speed_mean_radps": base[2]})
                rows.append({**common, "action": action,
                             "takeoff_pitch_rad": base[0] + shift[0] + 0.01 * e,
                             "takeoff_pitch_rate_radps": base[1] + shift[1] + 0.02 * e,
                             "takeoff_wheel_speed_mean_radps": base[2] + shift[2] + e})
    return pd.DataFrame(rows)


@pytest.fixture(scope="module")
def calmap() -> CalMap:
    return CalMap.from_calibration(calibration_runs())


def test_returns_the_calibration_value_at_a_calibration_point(calmap):
    for (angle, speed), shift in SHIFTS.items():
        q = calmap.query("tabletop", "static", angle, speed)
        assert q.supported and q.reason == "ok" and q.distance == 0.0
        assert (q.d_theta0_rad, q.d_omega0_radps, q.d_wheel_mean_radps) == pytest.approx(shift)
    assert set(calmap.to_frame()["n_pairs"]) == {5}


def test_interpolates_between_points(calmap):
    # Midway between (35,13) and (40,13): the two nearest carry equal weight, the farther
    # points less, so the value lies strictly between the two neighbours'.
    q = calmap.query("tabletop", "static", 37.5, 13.0)
    assert q.supported and q.distance == pytest.approx(0.5)
    lo, hi = sorted((SHIFTS[(35.0, 13.0)][2], SHIFTS[(40.0, 13.0)][2]))
    assert lo < q.d_wheel_mean_radps < hi
    # inverse-distance weights, recomputed by hand
    pts = np.array(list(SHIFTS))
    d = np.hypot((pts[:, 0] - 37.5) / 5.0, (pts[:, 1] - 13.0) / 1.0)
    w = d**-2
    expected = w @ np.array(list(SHIFTS.values())) / w.sum()
    assert (q.d_theta0_rad, q.d_omega0_radps, q.d_wheel_mean_radps) == pytest.approx(expected)


def test_unsupported_outside_box_and_beyond_radius(calmap):
    outside = calmap.query("tabletop", "static", 41.0, 13.0)  # box angle range is [30, 40]
    assert not outside.supported and outside.reason == "outside_box"
    assert outside.distance == pytest.approx(0.2) and math.isnan(outside.d_theta0_rad)
    # inside the class box (speed 11.5–13) but 0.56 from the nearest static point (35, 12)
    far = calmap.query("tabletop", "static", 32.5, 12.25)
    assert not far.supported and far.reason == "beyond_radius"
    assert far.distance > 0.5
    # timing entries use r_τ = 0.25: 0.2 m/s off is supported, 0.3 m/s is not
    assert calmap.query("tabletop", "timed", 35.0, 11.7).supported
    off = calmap.query("tabletop", "timed", 35.0, 11.8)
    assert not off.supported and off.reason == "beyond_radius"
    assert off.distance == pytest.approx(0.3)
    missing = calmap.query("kicker_r35", "static", 35.0, 13.0)
    assert not missing.supported and missing.reason == "no_entry"
    assert missing.distance == math.inf


def test_nose_down_mirrors_nose_up(calmap):
    up = calmap.query("tabletop", "static", 36.0, 12.8)
    down = calmap.query("tabletop", "nose_down", 36.0, 12.8)
    assert down.mirrored and down.source_action == "static" and down.supported
    assert (down.d_theta0_rad, down.d_omega0_radps, down.d_wheel_mean_radps) == pytest.approx(
        (-up.d_theta0_rad, -up.d_omega0_radps, -up.d_wheel_mean_radps))
    assert down.distance == up.distance


def test_roundtrip_through_parquet(calmap, tmp_path):
    path = tmp_path / "calmap.parquet"
    calmap.to_frame().to_parquet(path)
    back = CalMap.from_frame(pd.read_parquet(path), calmap.params)
    assert list(back.to_frame().columns) == list(TABLE_COLUMNS)
    for angle, speed in [(35.0, 13.0), (37.5, 12.6), (41.0, 13.0)]:
        # repr: NaN shifts of unsupported queries compare equal
        assert repr(back.query("tabletop", "static", angle, speed)) == repr(
            calmap.query("tabletop", "static", angle, speed))


def test_scales_set_the_metric():
    runs = calibration_runs()
    wide = CalMap.from_calibration(runs, CalMapParams(scales=SupportScales(10.0, 2.0)))
    assert wide.query("tabletop", "static", 32.5, 12.25).supported  # 0.28 < 0.5


def test_unpaired_and_incomplete_runs_are_dropped_and_duplicates_raise():
    runs = calibration_runs()
    first = runs.index[(runs["action"] == "static") & (runs["angle_deg"] == 30.0)][0]
    runs.loc[first, "takeoff_pitch_rad"] = math.nan  # an incomplete run
    lone = runs.iloc[[0]].assign(pair=99, action="static")  # no neutral partner
    cm = CalMap.from_calibration(pd.concat([runs, lone], ignore_index=True))
    table = cm.to_frame().set_index(["action", "angle_deg", "speed_mps"])
    assert table.loc[("static", 30.0, 13.0), "n_pairs"] == 4
    with pytest.raises(ValueError, match="duplicated"):
        CalMap.from_calibration(pd.concat([runs, runs.iloc[[0]]], ignore_index=True))
    with pytest.raises(ValueError, match="radius"):
        CalMap.from_calibration(runs, CalMapParams(radius={"static": 0.5}))
