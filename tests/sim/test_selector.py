"""DART-S selector (sim/control/selector.py; paper Sec. III C; docs/selector.md)."""

from __future__ import annotations

import math

import pandas as pd
import pytest

from sim.control.calmap import CalMap
from sim.control.outcome import OutcomeParams, OutcomeRule, OutcomeTable
from sim.control.reach import wheel_budgets
from sim.control.selector import (
    CORNERS,
    VARIANTS,
    SelectorParams,
    SelectorRequest,
    TakeoffState,
    audit_columns,
    audit_state,
    decision_columns,
    evaluation_points,
    normal_margin,
    realized_audit,
    select,
)

# Natural jump (35°/13 m/s) as measured on a prototype: pitch 33.3°, rate −0.665 rad/s,
# flight 1.55 s; wheels near v/r. With B↑ ≈ 0.20 rad/s it cannot reach |ω(T)| ≤ 25°/s:
# outside F_int.
NATURAL = TakeoffState(theta0=math.radians(33.3), omega0=-0.665, wheel_speeds=(40.0,) * 4,
                       flight_time=1.55)
# Shifts (Δθ₀, Δω_θ0, ΔΩ̄); with NATURAL each row states which screens admit it.
HELPS = (0.06, 0.157, 5.0)            # attitude and joint inside
BURNS_BUDGET = (0.06, 0.157, 60.0)    # attitude helps, spun-up wheels eat B↑: joint outside
BUDGET_ONLY = (0.0, 0.0, -15.0)       # slower wheels free B↑: budget and joint inside

STATIC_POINTS = [("tabletop", 30.0, 13.0), ("tabletop", 35.0, 13.0), ("tabletop", 40.0, 13.0),
                 ("tabletop", 35.0, 10.0), ("tabletop", 35.0, 11.0), ("tabletop", 35.0, 12.0),
                 ("tabletop", 35.0, 14.0),
                 ("kicker_r35", 20.0, 15.0), ("kicker_r35", 20.0, 16.5)]
TIMED_POINTS = [("tabletop", 35.0, 11.5)]
# (class, action, angle, speed) → (k_preset, k_dart) of 10 pairs; rule: Δk ≥ 3, rate ≥ 0.8
OUTCOMES = {
    ("tabletop", "static", 30.0, 13.0): (10, 0),
    ("tabletop", "static", 35.0, 13.0): (10, 0),
    ("tabletop", "static", 40.0, 13.0): (10, 0),
    ("tabletop", "static", 35.0, 10.0): (10, 0),
    ("tabletop", "static", 35.0, 11.0): (0, 0),     # static fails with DART too
    ("tabletop", "static", 35.0, 12.0): (10, 10),   # negative branch: no gain over DART
    ("tabletop", "static", 35.0, 14.0): (10, 0),
    ("tabletop", "timed", 35.0, 11.5): (9, 0),
    ("kicker_r35", "static", 20.0, 15.0): (10, 0),
    ("kicker_r35", "static", 20.0, 16.5): (10, 0),
}


def make_calmap(static=HELPS, timed=(0.0, 0.16, 10.0)) -> CalMap:
    rows = [dict(profile_class=c, action="static", angle_deg=a, speed_mps=v, n_pairs=10,
                 d_theta0_rad=static[0], d_omega0_radps=static[1],
                 d_wheel_mean_radps=static[2]) for c, a, v in STATIC_POINTS]
    rows += [dict(profile_class=c, action="timed", angle_deg=a, speed_mps=v, n_pairs=10,
                  d_theta0_rad=timed[0], d_omega0_radps=timed[1], d_wheel_mean_radps=timed[2])
             for c, a, v in TIMED_POINTS]
    return CalMap.from_frame(pd.DataFrame(rows))


def make_outcome(outcomes=OUTCOMES) -> OutcomeTable:
    rows = [dict(profile_class=c, action=act, angle_deg=a, speed_mps=v, k_preset=kp,
                 n_preset=10, k_dart=kd, n_dart=10)
            for (c, act, a, v), (kp, kd) in outcomes.items()]
    return OutcomeTable(pd.DataFrame(rows), OutcomeParams(rule=OutcomeRule(3, 0.8)))


def request(angle=35.0, speed=13.0, d_angle=0.5, d_speed=0.2, **kw) -> SelectorRequest:
    kw.setdefault("natural", NATURAL)
    return SelectorRequest(profile_class=kw.pop("profile_class", "tabletop"),
                           angle_deg=angle, speed_mps=speed, angle_err_deg=d_angle,
                           speed_err_mps=d_speed, **kw)


@pytest.fixture(scope="module")
def tables():
    return make_calmap(), make_outcome()


def test_positive_branch_selects_static_with_complete_evidence(tables):
    d = select(request(), *tables)
    assert (d.action, d.branch, d.reason) == ("static", "preset", "ok")
    assert [p.action for p in d.points] == ["static"] * 5
    rec = d.record
    assert rec["evidence_source"] == "outcome:tabletop/static@35deg/13mps"
    assert rec["uncertainty_decision"] == "consistent"
    assert rec["natural_interval_feasible"] is False and rec["chosen_interval_feasible"]
    assert rec["natural_exact_reason"] == "rate_infeasible"
    assert rec["chosen_theta0_rad"] == pytest.approx(NATURAL.theta0 + HELPS[0])
    assert rec["chosen_wheel_mean_radps"] == pytest.approx(40.0 + HELPS[2])
    assert rec["calmap_support_distance"] == 0.0


def test_disagreeing_corners_abstain(tables):
    # ±0.6 m/s around 12.5: the slow corners meet the negative (35, 12) evidence, the fast
    # ones the positive (35, 13) evidence.
    d = select(request(speed=12.5, d_speed=0.6), *tables)
    corner_actions = {p.label: p.action for p in d.points}
    assert corner_actions["mp"] == corner_actions["pp"] == "static"
    assert corner_actions["mm"] == corner_actions["pm"] == "neutral"
    assert (d.action, d.branch, d.reason) == ("neutral", "fallback", "corners_disagree")
    assert d.record["uncertainty_decision"] == "abstain"


def test_corner_natural_states_are_used(tables):
    # One corner's predicted natural state already lies inside F_int: that corner keeps
    # neutral, so the corners disagree although CalMap and outcome agree everywhere.
    inside = TakeoffState(0.3, 0.0, (40.0,) * 4, 1.55)
    d = select(request(natural_at_corners=(NATURAL, NATURAL, NATURAL, inside)), *tables)
    pp = d.points[1 + CORNERS.index("pp")]
    assert pp.action == "neutral" and pp.checks[0].reason == "natural_inside"
    assert d.reason == "corners_disagree"


def test_n_safeguard_refuses_the_preset(tables):
    # 20° kicker, R = 35 m: n(16.5) = g cos 20° − 16.5²/35 ≈ 1.44 ≤ 2 refuses; n(15) ≈ 2.79.
    kicker = dict(profile_class="kicker_r35", lip_radius_m=35.0, d_angle=0.0, d_speed=0.0)
    refused = select(request(angle=20.0, speed=16.5, **kicker), *tables)
    assert refused.record["n_margin_mps2"] == pytest.approx(
        9.81 * math.cos(math.radians(20.0)) - 16.5**2 / 35.0)
    assert refused.record["n_refused"] and refused.action == "neutral"
    assert refused.record["static_check_reason"] == "n_safeguard"
    allowed = select(request(angle=20.0, speed=15.0, **kicker), *tables)
    assert allowed.action == "static" and not allowed.record["n_refused"]
    assert normal_margin(35.0, 30.0, math.inf) == pytest.approx(9.81 * math.cos(
        math.radians(35.0)))


def test_query_outside_support_routes_to_dart(tables):
    for angle, speed in [(35.0, 15.0), (45.0, 13.0)]:  # outside the tabletop support box
        d = select(request(angle=angle, speed=speed), *tables)
        assert (d.action, d.branch, d.reason) == ("neutral", "fallback",
                                                  "no_qualified_candidate")
        assert d.record["static_calmap_reason"] == "outside_box"
        assert d.record["evidence_source"] == "none"
    # inside the box but beyond the static radius of every point
    d = select(request(angle=32.5, speed=12.25, d_angle=0.0, d_speed=0.0), *tables)
    assert d.action == "neutral" and d.record["static_calmap_reason"] == "beyond_radius"


def test_timed_entry_needs_tight_speed_bounds(tables):
    # at 11.5 m/s static has no positive evidence (nearest points 11 and 12); timed does
    tight = select(request(speed=11.5, d_angle=0.5, d_speed=0.2), *tables)
    assert tight.action == "timed"
    assert tight.record["static_check_reason"] == "outcome_rule_not_met"
    wide = select(request(speed=11.5, d_angle=0.5, d_speed=0.3), *tables)
    # the nominal point keeps timed, every corner is beyond r_τ = 0.25: abstain
    assert (wide.action, wide.reason) == ("neutral", "corners_disagree")
    assert wide.record["nominal_action"] == "timed"
    assert all(p.checks[1].reason == "calmap_beyond_radius" for p in wide.points[1:])


def test_rough_runup_falls_back(tables):
    d = select(request(rough=True), *tables)
    assert (d.action, d.branch, d.reason) == ("neutral", "fallback", "rough_runup")
    assert d.record["nominal_action"] == "static"  # what the smooth-run-up rule would pick


# variant → expected action on constructed cases (module docstring semantics)
VARIANT_CASES = {
    # shift, request kwargs: expected action per variant
    "helps": (HELPS, {}, dict(joint="static", outcome_only="static", budget_only="neutral",
                              state_only="static", forced_preset="static",
                              fallback="neutral")),
    "burns_budget": (BURNS_BUDGET, {}, dict(joint="neutral", outcome_only="static",
                                            budget_only="neutral", state_only="static",
                                            forced_preset="static", fallback="neutral")),
    "budget_only": (BUDGET_ONLY, {}, dict(joint="static", outcome_only="static",
                                          budget_only="static", state_only="neutral",
                                          forced_preset="static", fallback="neutral")),
    # outcome evidence negative at (35, 12): screen-only variants still preset
    "negative_evidence": (HELPS, dict(speed=12.0, d_angle=0.0, d_speed=0.0),
                          dict(joint="neutral", outcome_only="neutral", budget_only="neutral",
                               state_only="static", forced_preset="static",
                               fallback="neutral")),
    # natural already inside F_int: screens keep neutral, outcome-only presets
    "natural_inside": (HELPS, dict(natural=TakeoffState(0.3, 0.0, (40.0,) * 4, 1.55)),
                       dict(joint="neutral", outcome_only="static", budget_only="neutral",
                            state_only="neutral", forced_preset="static",
                            fallback="neutral")),
}


@pytest.mark.parametrize("case", sorted(VARIANT_CASES))
def test_variants_behave_as_documented(case):
    shift, kw, expected = VARIANT_CASES[case]
    calmap, outcome = make_calmap(static=shift), make_outcome()
    assert set(expected) == set(VARIANTS)
    got = {v: select(request(**kw), calmap, outcome, SelectorParams(variant=v)).action
           for v in VARIANTS}
    assert got == expected


def test_variant_branches_and_sources(tables):
    forced = select(request(angle=45.0), *tables, SelectorParams(variant="forced_preset"))
    assert (forced.action, forced.branch, forced.record["evidence_source"]) == (
        "static", "forced", "forced")
    assert forced.chosen_audit is None  # outside support: no CalMap shift to audit with
    fb = select(request(), *tables, SelectorParams(variant="fallback"))
    assert (fb.branch, fb.reason, fb.record["nominal_action"]) == (
        "fallback", "fallback_variant", "static")
    so = select(request(), make_calmap(), make_outcome(), SelectorParams(variant="state_only"))
    assert so.record["evidence_source"] == "reachability:state_only"
    with pytest.raises(ValueError):
        SelectorParams(variant="joint_plus")


NUMERIC_OPTIONAL = {"d_theta0_rad", "d_omega0_radps", "d_wheel_mean_radps"}


@pytest.mark.parametrize("variant", VARIANTS)
@pytest.mark.parametrize("kw", [{}, dict(speed=12.5, d_speed=0.6), dict(angle=45.0),
                                dict(rough=True)])
def test_decision_record_is_complete(tables, variant, kw):
    params = SelectorParams(variant=variant)
    d = select(request(**kw), *tables, params)
    assert tuple(d.record) == decision_columns(params.candidates)
    for key, value in d.record.items():
        cand, _, rest = key.partition("_")
        if cand in params.candidates and rest in NUMERIC_OPTIONAL:
            # CalMap shifts exist exactly when CalMap supports the candidate
            assert math.isnan(value) != d.record[f"{cand}_calmap_supported"], key
        elif key.startswith("chosen_") and d.chosen_audit is None:
            assert d.branch == "forced" and not d.record["static_calmap_supported"]
        else:
            assert value is not None and not (isinstance(value, float) and math.isnan(value)), key
    pd.DataFrame([d.record]).to_parquet(pd.io.common.BytesIO())  # one decisions.parquet row


def test_evaluation_points_and_request_validation():
    pts = evaluation_points(request(angle=35.0, speed=13.0, d_angle=1.0, d_speed=0.5))
    assert pts == (("nominal", 35.0, 13.0), ("mm", 34.0, 12.5), ("mp", 34.0, 13.5),
                   ("pm", 36.0, 12.5), ("pp", 36.0, 13.5))
    with pytest.raises(ValueError):
        request(d_speed=-0.1)
    with pytest.raises(ValueError):
        request(natural_at_corners=(NATURAL,))
    with pytest.raises(ValueError):
        TakeoffState(math.nan, 0.0, (40.0,) * 4, 1.55)


def test_realized_audit_uses_measured_per_wheel_spins():
    params = SelectorParams()
    measured = TakeoffState(math.radians(36.0), -0.5, (60.0, 60.0, 140.0, 10.0), 1.55)
    audit = realized_audit(measured, params)
    assert audit.budgets == wheel_budgets(measured.wheel_speeds, 1.2, 2043.0)
    mean_wheels = TakeoffState(measured.theta0, measured.omega0, (67.5,) * 4, 1.55)
    # the 140 rad/s wheel has no throttle headroom; the mean-wheel approximation credits it
    assert audit.budgets.b_up > realized_audit(mean_wheels, params).budgets.b_up
    rec = audit.record("realized")
    assert tuple(rec) == audit_columns("realized")
    assert rec["realized_interval_feasible"] == audit.interval.feasible
    assert rec["realized_exact_certified"] == audit.exact.certified
    # the per-wheel spins the audit used (paper Table I wheel-spin audit)
    assert [rec[f"realized_wheel_speed_radps_{c}"] for c in ("fl", "fr", "rl", "rr")] == \
        [60.0, 60.0, 140.0, 10.0]
    shifted = audit_state(measured.shifted(0.0, 0.0, 5.0), params).record("chosen")
    assert shifted["chosen_wheel_speed_radps_rl"] == 145.0
