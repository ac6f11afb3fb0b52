"""The selector-decisions summaries of the report (pipeline/report/sections/decisions.py) against
hand-computed values on small synthetic decisions tables."""

import math

import pandas as pd
import pytest

from pipeline.report.inputs import SelectorDecisions
from pipeline.report.render.document import Heading, Table, Text
from pipeline.report.sections import decisions

NAN = math.nan


def _runs():
    """Two conditions; arm ``dart`` (fixed neutral) and ``dart_s`` (selector), 3 pairs."""
    return pd.DataFrame([
        {"run_id": f"{c}/p{p}/{arm}", "condition": c, "arm": arm,
         "controller_action": "selector" if arm == "dart_s" else "neutral"}
        for c in ("c1", "c2") for p in (1, 2, 3) for arm in ("dart", "dart_s")])


def _decision(run_id, branch, action, reason, interval=True, exact=False):
    return {"run_id": run_id, "variant": "joint", "branch": branch, "action": action,
            "reason": reason, "realized_interval_feasible": interval,
            "realized_exact_certified": exact, "realized_exact_lp_feasible": exact}


def _decisions():
    """c1: a static preset, a timed preset, a fallback without liftoff (realized NaN);
    c2: two fallbacks for different reasons; c2/p3 has no request (speed-gate refusal)."""
    return pd.DataFrame([
        _decision("c1/p1/dart_s", "preset", "static", "ok", exact=True),
        _decision("c1/p2/dart_s", "preset", "timed", "ok"),
        _decision("c1/p3/dart_s", "fallback", "neutral", "no_qualified_candidate",
                  interval=NAN, exact=NAN),
        _decision("c2/p1/dart_s", "fallback", "neutral", "corners_disagree", interval=False),
        _decision("c2/p2/dart_s", "fallback", "neutral", "no_qualified_candidate"),
    ])


def test_branch_counts_per_condition_and_selector_arm():
    frame = decisions.branch_counts(_runs(), _decisions()).set_index("condition")
    assert list(frame["arm"]) == ["dart_s", "dart_s"]           # the fixed arm has no row
    c1, c2 = frame.loc["c1"], frame.loc["c2"]
    assert (c1["runs"], c1["requests"], c1["preset"], c1["fallback"], c1["forced"]) == (
        3, 3, 2, 1, 0)
    assert c1["preset_actions"] == "static: 1, timed: 1"
    assert c1["fallback_reasons"] == "no_qualified_candidate: 1"
    assert (c1["realized_audited"], c1["realized_interval_feasible"],
            c1["realized_exact_certified"], c1["realized_exact_lp_feasible"]) == (2, 2, 1, 1)
    assert (c2["runs"], c2["requests"], c2["preset"], c2["fallback"]) == (3, 2, 0, 2)
    assert c2["preset_actions"] == "-"
    assert c2["fallback_reasons"] == "corners_disagree: 1, no_qualified_candidate: 1"
    assert (c2["realized_audited"], c2["realized_interval_feasible"]) == (2, 1)
    assert c2["variant"] == "joint: 2"


def test_branch_counts_without_any_request_have_no_realized_columns():
    frame = decisions.branch_counts(_runs(), pd.DataFrame())
    assert list(frame["requests"]) == [0, 0] and list(frame["runs"]) == [3, 3]
    assert list(frame["fallback_reasons"]) == ["-", "-"]
    assert not [c for c in frame.columns if c.startswith("realized_")]


def test_tally_orders_by_count_then_value():
    assert decisions.tally(pd.Series(["b", "a", "b", "c", "a", "b"])) == "b: 3, a: 2, c: 1"
    assert decisions.tally(pd.Series([], dtype=object)) == "-"


def _wheels(nominal, realized):
    """One decisions row per request with the per-wheel nominal and realized spins."""
    return pd.DataFrame([
        {**{decisions.NOMINAL_WHEEL.format(w): n for w, n in zip(decisions.WHEELS, nom,
                                                                 strict=True)},
         **{decisions.REALIZED_WHEEL.format(w): r for w, r in zip(decisions.WHEELS, real,
                                                                  strict=True)}}
        for nom, real in zip(nominal, realized, strict=True)])


def test_wheel_spin_audit_is_the_median_and_max_absolute_per_wheel_error():
    frame = _wheels([(40, 40, 40, 40), (50, 50, 50, 50), (40, 40, 40, 40)],
                    [(41, 38, 50, 40), (50, 70, 47, 51), (NAN, 40, 40, 40)])
    audit = decisions.wheel_spin_audit(frame)
    # errors 1 2 10 0 | 0 20 3 1; the third request has no liftoff (NaN) and is dropped
    assert (audit.missing, audit.requests, audit.values) == ((), 2, 8)
    assert audit.median_radps == pytest.approx(1.5) and audit.max_radps == 20.0
    text = decisions.wheel_spin_text(audit)
    assert "over 2 request(s) x 4 wheels, median 1.5 rad/s, maximum 20 rad/s" in text
    assert "15.85" in text and "152.28" in text


def test_wheel_spin_audit_without_a_complete_request_computes_nothing():
    audit = decisions.wheel_spin_audit(_wheels([(40, 40, 40, NAN)], [(40, 40, 40, 40)]))
    assert (audit.missing, audit.values) == ((), 0) and math.isnan(audit.median_radps)
    assert "no request has every nominal and realized wheel" in decisions.wheel_spin_text(audit)


def test_wheel_spin_audit_names_the_missing_per_wheel_columns():
    frame = pd.DataFrame({"chosen_wheel_mean_radps": [40.0], "realized_wheel_mean_radps": [41.0]})
    audit = decisions.wheel_spin_audit(frame)
    assert audit.missing == decisions.WHEEL_COLUMNS and math.isnan(audit.max_radps)
    text = decisions.wheel_spin_text(audit)
    assert text.count("not computed") == 1
    assert "`realized_wheel_speed_radps_rr`" in text and "`chosen_wheel_speed_radps_fl`" in text
    assert "15.85" in text and "152.28" in text and "rad/s" in text


def _calibration(calmap="aa", outcome="bb", baseline="cc", study="cal"):
    return {"calibration": {"study": study, "sha256": {"calmap": calmap, "outcome": outcome,
                                                         "baseline": baseline}}}


def test_calibration_hashes_list_each_table_once_with_the_files_recording_it():
    frame = decisions.calibration_hashes({"runs.parquet": _calibration(),
                                          "decisions.parquet": _calibration(),
                                          "other.parquet": {"study": "x"}})
    assert frame.to_dict(orient="records") == [
        {"calibration_study": "cal", "table": t, "sha256": h,
         "files": "runs.parquet, decisions.parquet"}
        for t, h in (("calmap", "aa"), ("outcome", "bb"), ("baseline", "cc"))]


def test_calibration_hashes_show_files_made_from_different_tables():
    frame = decisions.calibration_hashes({"runs.parquet": _calibration(),
                                          "decisions.parquet": _calibration(calmap="dd")})
    calmap = frame[frame["table"] == "calmap"]
    assert list(calmap["sha256"]) == ["aa", "dd"]
    assert list(calmap["files"]) == ["runs.parquet", "decisions.parquet"]


def test_section_has_the_branch_table_audit_and_hashes_per_study():
    data = SelectorDecisions(_decisions(), {"decisions.parquet": _calibration()})
    written = []

    def table(frame, name, caption):
        written.append(name)
        return Table(frame, caption)

    blocks = decisions.section({"sel": data}, {"sel": _runs()}, table)
    assert blocks[0] == Heading(2, "Selector decisions")
    assert written == ["selector_sel", "selector_calibration_sel"]
    assert any(isinstance(b, Text) and "Wheel-spin audit" in b.text for b in blocks)
    assert decisions.section({}, {}, table) == []
