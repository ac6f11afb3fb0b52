"""The report's selector-execution summary (pipeline/report/sections/execution.py) on synthetic run
tables, and the verdict of the summary claim ``selector_execution``."""

import math

import pandas as pd

from pipeline import protocol
from pipeline.report.sections import claims, execution

from .conftest import TEST_PROTOCOL


def _run(condition, arm, decision, reason="ok", margin=math.nan, action=None,
         done=None, gated=True):
    executed = {"refuse": "refuse", "off": "neutral"}.get(decision, action or "neutral")
    return {"condition": condition, "arm": arm, "controller_airborne": "dart",
            "controller_speed_gate": gated, "gate_decision": decision, "reason": reason,
            "stop_margin_m": margin, "action_executed": executed,
            "preset_done_before_fillet": done,
            **{f"wheel_over_{k}": False for k in ("221_2", "200")}}


def _table():
    """Gated DART refusing at "slow" (three stopped, one timed out), gated DART-S at "fast"
    (two passes deploying the static preset, one ready before the fillet; one reshape
    falling back to neutral; one run that never latched) and an ungated DART run."""
    return pd.DataFrame([
        _run("slow", "dart_gated", "refuse", "refused", 10.0),
        _run("slow", "dart_gated", "refuse", "refused", 12.0),
        _run("slow", "dart_gated", "refuse", "refused", 7.0),
        _run("slow", "dart_gated", "refuse", "timeout"),             # refused, never stopped
        _run("fast", "dart_s_gated", "pass", action="static", done=True),
        _run("fast", "dart_s_gated", "pass", action="static", done=False),
        _run("fast", "dart_s_gated", "reshape", action="neutral", done=True),
        _run("fast", "dart_s_gated", "none"),                        # never latched
        _run("fast", "dart", "off", gated=False),                    # not a gated arm
    ])


def test_summary_counts_per_condition_and_gated_arm():
    frame = execution.execution_summary(_table())
    assert list(frame[["condition", "arm"]].itertuples(index=False, name=None)) == [
        ("slow", "dart_gated"), ("fast", "dart_s_gated")]
    slow, fast = frame.to_dict("records")
    assert (slow["runs"], slow["decisions"], slow["pass"], slow["reshape"], slow["refuse"]) \
        == (4, "4/4", 0, 0, 4)
    assert slow["stopped"] == "3/4"
    assert (slow["stop_margin_median_m"], slow["stop_margin_min_m"],
            slow["stop_margin_max_m"]) == (10.0, 7.0, 12.0)
    assert (slow["preset_runs"], slow["prepared"]) == (0, "0/0")
    assert (fast["decisions"], fast["pass"], fast["reshape"], fast["refuse"]) == \
        ("3/4", 2, 1, 0)
    assert fast["stopped"] == "0/0" and math.isnan(fast["stop_margin_median_m"])
    assert (fast["preset_runs"], fast["prepared"]) == (2, "1/2")


def test_summary_of_a_table_without_gated_runs_is_empty_and_the_section_absent():
    runs = _table()
    ungated = runs[~runs["controller_speed_gate"]]
    assert execution.execution_summary(ungated).empty
    assert execution.section({"s": ungated}, {}, lambda *a: None) == []
    assert execution.ours({"s": ungated}) is None


def test_ours_text_names_study_condition_arm_and_counts():
    text = execution.ours({"sx": _table()})
    assert ("sx/slow/dart_gated: 4/4 decisions (pass 0, reshape 0, refuse 4); 3/4 stopped, "
            "median margin 10.0 m; prepare 0/0") in text
    assert "sx/fast/dart_s_gated: 3/4 decisions (pass 2, reshape 1, refuse 0); 0/0 stopped; "\
        "prepare 1/2" in text


def test_gate_table_rows_keep_the_conditions_class_and_angle():
    gate = pd.DataFrame({"profile_class": ["t", "t", "t", "u"],
                         "angle_deg": [40.0, 40.0, 35.0, 40.0],
                         "entry_speed_mps": [13.0, 8.0, 13.0, 8.0],
                         "feasible": [True, False, True, True]})
    points = pd.DataFrame({"profile_class": ["t", "t"], "angle_deg": [40.0, 40.0],
                           "speed_mps": [13.0, 8.0]})
    used = execution.gate_table_rows(gate, points)
    assert list(used["entry_speed_mps"]) == [8.0, 13.0]
    assert set(used["profile_class"]) == {"t"} and set(used["angle_deg"]) == {40.0}


def test_selector_execution_claim_is_descriptive_only_with_gated_runs():
    proto = protocol.load("ci", TEST_PROTOCOL)
    claim = next(c for c in claims.paper_claims(proto) if c["id"] == "selector_execution")
    assert claim["summary"] == {"kind": "selector_execution"} and claim["contrasts"] == []
    empty = pd.DataFrame(columns=["study", "id"])
    def row(runs):
        table = claims.claims_table(proto, empty, runs, {})
        return table[table["claim"] == "selector_execution"].iloc[0]
    with_gate = row({"sx": _table()})
    assert with_gate["verdict"] == claims.DESCRIPTIVE
    assert "sx/slow/dart_gated: 4/4 decisions" in with_gate["ours"]
    runs = _table()
    without = row({"sx": runs[~runs["controller_speed_gate"]]})
    assert (without["verdict"], without["ours"]) == (claims.NOT_RUN, "")
