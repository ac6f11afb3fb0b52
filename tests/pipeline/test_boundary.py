"""Stage-1 → stage-2 selection rules on synthetic scans (docs/protocol.md, boundary location)."""

import math

import pandas as pd
import pytest

from pipeline.boundary.selection import (
    SelectionRule,
    largest_success_gap,
    most_negative_effect,
    scan_summary,
    success_counts,
)
from pipeline.protocol.errors import ProtocolError

GAP = SelectionRule("largest_success_gap", {"max_baseline_rate": 0.25,
                                            "min_treatment_rate": 0.75})
VALLEY = SelectionRule("most_negative_effect", {})


def summary(rows):
    """rows: (condition, angle, speed, k_a, n_a, k_b, n_b)."""
    return pd.DataFrame(rows, columns=["condition", "angle_deg", "speed_mps", "k_a", "n_a",
                                       "k_b", "n_b"])


def test_largest_gap_wins_among_several_eligible():
    sel = largest_success_gap(summary([("p1", 30, 10, 2, 8, 6, 8),     # 0.50
                                       ("p2", 35, 12, 0, 8, 8, 8),     # 1.00
                                       ("p3", 40, 14, 1, 8, 7, 8)]),   # 0.75
                              GAP)
    assert sel.found and sel.chosen["condition"] == "p2"
    assert sel.chosen["gap"] == 1.0
    assert list(sel.table.eligible) == [True, True, True]
    assert "3 eligible" in sel.reason


def test_exact_ties_go_to_lowest_speed_then_angle():
    # 2/8 = 3/12 and 6/8 = 9/12: the same gap exactly, only as fractions
    sel = largest_success_gap(summary([("fast", 30, 14, 2, 8, 6, 8),
                                       ("slow_steep", 40, 11, 3, 12, 9, 12),
                                       ("slow_flat", 35, 11, 2, 8, 6, 8)]), GAP)
    assert sel.chosen["condition"] == "slow_flat"
    assert "3 tied" in sel.reason


def test_thresholds_are_inclusive_and_exact():
    # baseline 1/4 = 0.25 and treatment 3/4 = 0.75 sit exactly on the bounds
    on = largest_success_gap(summary([("edge", 35, 12, 1, 4, 3, 4)]), GAP)
    assert on.found
    off = largest_success_gap(summary([("over", 35, 12, 2, 7, 6, 7)]), GAP)   # 0.2857
    assert not off.found


def test_no_eligible_point_is_a_result_not_an_error():
    sel = largest_success_gap(summary([("easy", 30, 10, 8, 8, 8, 8),
                                       ("hard", 45, 16, 0, 8, 1, 8)]), GAP)
    assert not sel.found and sel.chosen is None
    assert sel.reason.startswith("no boundary found in the scanned envelope")
    assert list(sel.table.eligible) == [False, False]
    assert sel.as_record()["chosen"] is None


def test_a_point_without_runs_is_never_eligible():
    sel = largest_success_gap(summary([("empty", 35, 12, 0, 0, 8, 8)]), GAP)
    assert not sel.found
    assert math.isnan(sel.table.gap.iloc[0])


def test_incomplete_runs_count_as_failures():
    runs = pd.DataFrame({"condition": ["c"] * 4, "arm": ["dart", "dart", "preset", "preset"],
                         "post_touchdown_ok": [True, None, True, float("nan")]})
    counts = success_counts(runs, "post_touchdown_ok").set_index("arm")
    assert counts.loc["dart", "k"] == 1 and counts.loc["dart", "n"] == 2
    assert counts.loc["preset", "k"] == 1 and counts.loc["preset", "n"] == 2


def test_scan_summary_orders_points_and_fills_missing_arms():
    runs = pd.DataFrame({"condition": ["b", "b", "a"], "arm": ["dart", "preset", "dart"],
                         "post_touchdown_ok": [False, True, True]})
    out = scan_summary(runs, {"b": (40.0, 13.0), "a": (35.0, 12.0)}, "dart", "preset",
                       "post_touchdown_ok")
    assert list(out.condition) == ["a", "b"]
    assert out.set_index("condition").loc["a", ["k_a", "n_a", "k_b", "n_b"]].tolist() == \
        [1, 1, 0, 0]


def test_valley_picks_most_negative_then_lowest_speed():
    effects = pd.DataFrame({"condition": ["v10", "v11", "v12", "v13"],
                            "speed_mps": [10.0, 11.0, 12.0, 13.0],
                            "effect": [0.1, -0.3, -0.3, -0.1]})
    sel = most_negative_effect(effects, VALLEY)
    assert sel.chosen == {"condition": "v11", "speed_mps": 11.0, "effect": -0.3}
    assert "2 tied" in sel.reason


def test_valley_without_negative_effect_selects_nothing():
    effects = pd.DataFrame({"condition": ["v10", "v11"], "speed_mps": [10.0, 11.0],
                            "effect": [0.2, float("nan")]})
    sel = most_negative_effect(effects, VALLEY)
    assert not sel.found and "no ladder speed" in sel.reason


@pytest.mark.parametrize(("block", "field", "rule"), [
    ({"kind": "best_guess"}, "sel.kind", "must be one of"),
    ({"kind": "largest_success_gap", "min_treatment_rate": 0.75}, "sel.max_baseline_rate",
     "must be a rate in [0, 1]"),
    ({"kind": "largest_success_gap", "max_baseline_rate": 1.5, "min_treatment_rate": 0.75},
     "sel.max_baseline_rate", "must be a rate in [0, 1]"),
    ({"kind": "largest_success_gap", "max_baseline_rate": 0.25, "min_treatment_rate": True},
     "sel.min_treatment_rate", "must be a rate in [0, 1]"),
    ({"kind": "most_negative_effect", "radius": 2}, "sel.radius", "not a field of rule"),
])
def test_malformed_rule_names_field_and_rule(block, field, rule):
    with pytest.raises(ProtocolError) as err:
        SelectionRule.from_protocol(block, "protocol/boundary.yaml", "sel")
    assert err.value.field == field and rule in err.value.rule


def test_rule_round_trips_from_protocol():
    block = {"kind": "largest_success_gap", "max_baseline_rate": 0.25,
             "min_treatment_rate": 0.75}
    assert SelectionRule.from_protocol(block, "f", "sel") == GAP
    assert GAP.as_record() == block
