"""The ballistic-estimate report section (pipeline/report/sections/ballistic.py) against
hand-computed values."""

import math
from types import SimpleNamespace

import pandas as pd
import pytest

from pipeline.protocol.model import Arm, Condition, Controller, Study, freeze
from pipeline.report.inputs import StudyData
from pipeline.report.render.document import Heading, Table
from pipeline.report.sections import ballistic

# (session, pair): preset-minus-natural takeoff pitch (deg), pitch rate (deg/s), natural
# flight time (s), first-contact pitch (deg); None = no first contact of the preset run
PAIRS = {(1, 1): (2.0, 4.0, 1.0, 4.0),    # predicted 2 + 4 * 1.0 = 6, residual -2
         (1, 2): (3.0, 2.0, 1.5, 5.0),    # predicted 6, residual -1
         (1, 3): (1.0, 6.0, 0.5, 3.0),    # predicted 4, residual -1
         (1, 4): (9.0, 9.0, 1.0, 9.0),    # time-base failure: excluded
         (2, 1): (4.0, 0.0, 2.0, 1.0),    # predicted 4, residual -3
         (2, 2): (1.0, 1.0, 1.0, None)}   # missing first contact: excluded
TIMEBASE_FAIL = {(1, 4)}


def _runs(condition="a35_v13"):
    """Natural and preset runs of ``PAIRS`` (natural: 10 deg, -5 deg/s, -8 deg)."""
    rows = []
    for (session, pair), (d_pitch, d_rate, flight, d_contact) in PAIRS.items():
        base = {"condition": condition, "session": session, "pair": pair,
                "timebase_ok": (session, pair) not in TIMEBASE_FAIL}
        rows.append({**base, "arm": "natural", "takeoff_pitch_rad": math.radians(10.0),
                     "takeoff_pitch_rate_radps": math.radians(-5.0), "flight_time_s": flight,
                     "first_contact_pitch_rad": math.radians(-8.0)})
        rows.append({**base, "arm": "preset",
                     "takeoff_pitch_rad": math.radians(10.0 + d_pitch),
                     "takeoff_pitch_rate_radps": math.radians(-5.0 + d_rate),
                     "flight_time_s": flight * 1.01,
                     "first_contact_pitch_rad": (math.nan if d_contact is None
                                                 else math.radians(-8.0 + d_contact))})
    return pd.DataFrame(rows)


POINTS = {"a35_v13": ("tabletop_35", 35.0, 13.0)}


def test_summary_session_equal_means_and_exclusions():
    out = ballistic.ballistic_summary(_runs(), "natural", ["preset"], POINTS)
    assert len(out) == 1
    row = out.iloc[0]
    assert (row["condition"], row["preset_arm"], row["terrain"]) == ("a35_v13", "preset",
                                                                     "tabletop_35")
    assert (row["angle_deg"], row["entry_speed_mps"]) == (35.0, 13.0)
    assert (row["pairs"], row["sessions"]) == (4, 2)
    assert (row["excluded_missing"], row["excluded_timebase"]) == (1, 1)
    # session means: s1 (3 pairs), s2 (1 pair); session-equal = mean of the two
    assert row["d_theta0_deg"] == pytest.approx((2.0 + 4.0) / 2)     # pooled would be 2.5
    assert row["d_omega_degps"] == pytest.approx((4.0 + 0.0) / 2)    # pooled 3
    assert row["T_s"] == pytest.approx((1.0 + 2.0) / 2)              # natural T, pooled 1.25
    assert row["predicted_d_land_deg"] == pytest.approx((16 / 3 + 4.0) / 2)
    assert row["observed_d_land_deg"] == pytest.approx((4.0 + 1.0) / 2)
    assert row["residual_deg"] == pytest.approx((-4 / 3 - 3.0) / 2)


def test_pair_estimates_use_the_natural_flight_time():
    runs = _runs().set_index(["session", "pair"])
    est = ballistic.pair_estimates(runs[runs["arm"] == "natural"],
                                   runs[runs["arm"] == "preset"])
    # pair (1, 2): 3 deg + 2 deg/s * 1.5 s (not the preset's 1.515 s)
    assert math.degrees(est.loc[(1, 2), "predicted"]) == pytest.approx(6.0)
    assert math.isnan(est.loc[(2, 2), "observed"])


def test_single_session_left_gives_nan_not_an_error():
    runs = _runs()
    runs = runs[runs["session"] == 1]
    row = ballistic.ballistic_summary(runs, "natural", ["preset"], POINTS).iloc[0]
    assert row["sessions"] == 1 and math.isnan(row["residual_deg"])


def _protocol():
    controllers = {name: Controller(name, "", action, "none", False, freeze({}))
                   for name, action in (("neutral", "neutral"), ("static_nose_up", "static"),
                                        ("torque_bias", "torque_bias"))}
    terrain = {"profiles": {"flat": {"profile": "flat", "angle_deg": None},
                            "tabletop_35": {"profile": "tabletop", "angle_deg": 35.0}}}
    return SimpleNamespace(controllers=controllers, terrain=terrain)


def _study(study_id, arms, terrain="tabletop_35", speed=13.0):
    spec = Study(study_id, "", 1, "none", 2, 1, 10.0, 0.001,
                 (Condition("a35_v13", terrain, speed),),
                 tuple(Arm(a, c, freeze({})) for a, c in arms.items()))
    return StudyData(study_id, spec, _runs(), pd.DataFrame())


def _table(frame, name, caption):
    return Table(frame, f"{name}: {caption}")


def test_section_skipped_without_a_study_with_both_arms():
    studies = {"torque": _study("torque", {"natural": "neutral", "tb": "torque_bias"}),
               "only_preset": _study("only_preset", {"preset": "static_nose_up"}),
               # flat ground at zero speed: a settle study, no flight
               "settle": _study("settle", {"natural": "neutral", "preset": "static_nose_up"},
                                terrain="flat", speed=0.0)}
    assert ballistic.section(_protocol(), studies, _table) == []


def test_section_has_one_table_over_the_qualifying_studies():
    studies = {"jump": _study("jump", {"natural": "neutral", "preset": "static_nose_up",
                                       "tb": "torque_bias"}),
               "torque": _study("torque", {"natural": "neutral", "tb": "torque_bias"})}
    blocks = ballistic.section(_protocol(), studies, _table)
    assert blocks[0] == Heading(2, "Ballistic estimate (paper Sec. V)")
    assert any("12/16" in getattr(b, "text", "") for b in blocks)
    frame = blocks[-1].frame
    assert blocks[-1].caption.startswith("ballistic: ")
    assert list(frame["study"]) == ["jump"] and list(frame["preset_arm"]) == ["preset"]
    assert frame.columns[0] == "study" and "match" not in " ".join(frame.columns)
