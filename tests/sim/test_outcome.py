"""Outcome table: paired preset+DART vs DART evidence (sim/control/outcome.py;
docs/selector.md, outcome table)."""

from __future__ import annotations

import math

import pandas as pd
import pytest

from sim.control.outcome import OutcomeParams, OutcomeRule, OutcomeTable

# (action, angle, speed) → (preset+DART successes, DART successes) over 10 pairs
COUNTS = {
    ("static", 35.0, 13.0): (10, 2),   # positive
    ("static", 35.0, 12.0): (9, 8),    # both succeed: no gain
    ("static", 40.0, 13.0): (7, 0),    # gain but rate 0.7
    ("timed", 35.0, 11.5): (9, 0),     # positive timing entry
}


def outcome_runs(n: int = 10) -> pd.DataFrame:
    rows = []
    for (action, angle, speed), (k_p, k_d) in COUNTS.items():
        for p in range(n):
            common = dict(profile_class="tabletop", angle_deg=angle, speed_mps=speed,
                          session=p // 5, pair=p)
            rows.append({**common, "action": "neutral", "post_touchdown_ok": p < k_d})
            rows.append({**common, "action": action, "post_touchdown_ok": p < k_p})
    return pd.DataFrame(rows)


RULE = OutcomeRule(min_success_difference=3, min_preset_rate=0.8)


@pytest.fixture(scope="module")
def table() -> OutcomeTable:
    return OutcomeTable.from_calibration(outcome_runs(), OutcomeParams(rule=RULE))


def test_counts_per_arm_and_rule(table):
    frame = table.to_frame().set_index(["action", "angle_deg", "speed_mps"])
    for (action, angle, speed), (k_p, k_d) in COUNTS.items():
        row = frame.loc[(action, angle, speed)]
        assert (row["k_preset"], row["n_preset"], row["k_dart"], row["n_dart"]) == (
            k_p, 10, k_d, 10)
    assert frame["eligible"].to_dict() == {
        ("static", 35.0, 13.0): True, ("static", 35.0, 12.0): False,
        ("static", 40.0, 13.0): False, ("timed", 35.0, 11.5): True}
    lenient = OutcomeTable(table.table, OutcomeParams(rule=OutcomeRule(3, 0.7)))
    assert lenient.lookup("tabletop", "static", 40.0, 13.0).eligible


def test_lookup_eligible_rule_not_met_beyond_radius_no_entry(table):
    ev = table.lookup("tabletop", "static", 35.5, 13.2)
    assert ev.eligible and ev.reason == "eligible"
    assert ev.source == "outcome:tabletop/static@35deg/13mps"
    assert ev.distance == pytest.approx(math.hypot(0.1, 0.2))
    assert (ev.k_preset, ev.n_preset, ev.k_dart, ev.n_dart) == (10, 10, 2, 10)
    neg = table.lookup("tabletop", "static", 35.0, 12.1)
    assert neg.found and not neg.eligible and neg.reason == "rule_not_met"
    far = table.lookup("tabletop", "static", 35.0, 14.0)
    assert far.found and not far.eligible and far.reason == "beyond_radius"
    assert table.lookup("tabletop", "timed", 35.0, 11.7).eligible       # 0.2 ≤ r_τ
    assert not table.lookup("tabletop", "timed", 35.0, 11.8).eligible   # 0.3 > r_τ
    none = table.lookup("tabletop", "nose_down", 35.0, 13.0)
    assert not none.found and none.reason == "no_entry" and none.source == "none"


def test_equidistant_points_must_all_pass(table):
    # (35, 12.5) is 0.5 from both (35, 12) [not eligible] and (35, 13) [eligible]
    ev = table.lookup("tabletop", "static", 35.0, 12.5)
    assert ev.found and not ev.eligible and ev.reason == "rule_not_met"


def test_only_complete_pairs_count_and_missing_endpoint_raises():
    runs = outcome_runs()
    runs = runs.drop(runs.index[(runs["action"] == "neutral") & (runs["pair"] == 0)
                                & (runs["angle_deg"] == 35.0) & (runs["speed_mps"] == 13.0)])
    t = OutcomeTable.from_calibration(runs, OutcomeParams(rule=RULE))
    ev = t.lookup("tabletop", "static", 35.0, 13.0)
    assert (ev.k_preset, ev.n_preset, ev.k_dart, ev.n_dart) == (9, 9, 1, 9)
    bad = outcome_runs().astype({"post_touchdown_ok": object})
    bad.loc[1, "post_touchdown_ok"] = None
    with pytest.raises(ValueError, match="missing"):
        OutcomeTable.from_calibration(bad)


def test_roundtrip_through_parquet_and_rule_mismatch(table, tmp_path):
    path = tmp_path / "outcome.parquet"
    table.to_frame().to_parquet(path)
    frame = pd.read_parquet(path)
    back = OutcomeTable.from_frame(frame, OutcomeParams(rule=RULE))
    for q in [(35.0, 13.0), (35.0, 12.1), (36.0, 12.9), (35.0, 14.0)]:
        assert back.lookup("tabletop", "static", *q) == table.lookup("tabletop", "static", *q)
    with pytest.raises(ValueError, match="another eligibility rule"):
        OutcomeTable.from_frame(frame, OutcomeParams(rule=OutcomeRule(2, 0.8)))
