"""DART-S selector in the run loop (controller.action: selector; docs/selector.md, selector
in the run loop).

Constructed tables: the baseline predicts the measured natural state (outside F_int) on the
35° tabletop (12–14 m/s) and the 20° R = 35 m kicker (15–18 m/s); the static CalMap shift
moves it inside; the outcome table is positive except where a test makes it negative.
"""

from __future__ import annotations

import copy
import json
import math
from dataclasses import replace

import numpy as np
import pandas as pd
import pytest

import sim
from provenance import write_table
from sim.control import presets
from sim.control.latch import (
    GROUND_ACTIONS,
    LatchState,
    MeasuredTakeoff,
    choose_ground_action,
    decide,
    latch_events,
    realized_record,
    selector_columns,
)
from sim.control.outcome import OutcomeRule
from sim.control.presets import GroundAction
from sim.control.selector import audit_columns
from sim.records import decision_row, decision_table, run_record
from sim.spec import parse_run_spec
from sim.vehicle import load_vehicle
from tests.sim.conftest import jump_spec

NATURAL = dict(theta0_rad=math.radians(33.3), omega0_radps=-0.665,
               **{f"wheel_speed_radps_{c}": 40.0 for c in ("fl", "fr", "rl", "rr")},
               flight_time_s=1.55, theta_surf_rad=0.0)
HELPS = dict(d_theta0_rad=0.06, d_omega0_radps=0.157, d_wheel_mean_radps=5.0)
TABLETOP = [(35.0, 12.0), (35.0, 13.0), (35.0, 14.0), (30.0, 13.0), (40.0, 13.0)]
KICKER = [(20.0, 15.0), (20.0, 16.5), (20.0, 18.0)]
RULE = OutcomeRule(3, 0.8)
KICKER_TERRAIN = {"profile": "kicker", "angle_deg": 20.0, "rise_m": 3.0,
                  "fillet_radius_m": 10.0, "lip_radius_m": 35.0, "lip_arc_m": 3.05,
                  "gap_m": 15.0, "washboard": None}


def calmap_rows(points, action="static"):
    return [dict(profile_class=c, action=action, angle_deg=a, speed_mps=v, n_pairs=10,
                 **HELPS) for c, a, v in points]


def outcome_rows(points, negative=(), action="static"):
    rows = []
    for c, a, v in points:
        k_dart = 10 if (a, v) in negative else 0
        rows.append(dict(profile_class=c, action=action, angle_deg=a, speed_mps=v,
                         k_preset=10, n_preset=10, k_dart=k_dart, n_dart=10,
                         eligible=bool(RULE.passes(10, 10, k_dart)),
                         rule_min_success_difference=RULE.min_success_difference,
                         rule_min_preset_rate=RULE.min_preset_rate))
    return rows


def baseline_rows(points):
    return [dict(profile_class=c, angle_deg=a, speed_mps=v, n_runs=10, **NATURAL)
            for c, a, v in points]


POINTS = [("tabletop", a, v) for a, v in TABLETOP] + [("kicker_r35", a, v) for a, v in KICKER]


def selector(**over) -> dict:
    cfg = {"variant": "joint", "profile_class": "tabletop", "delta_angle_deg": 0.5,
           "delta_speed_mps": 0.2, "n_min_mps2": 2.0, "calmap": calmap_rows(POINTS),
           "outcome": outcome_rows(POINTS), "baseline": baseline_rows(POINTS)}
    cfg.update(over)
    return cfg


def selector_spec(name: str, cfg: dict, **extra) -> dict:
    spec = jump_spec(controller={"action": "selector", "airborne": "dart",
                                 "params": {"selector": cfg}}, **extra)
    spec["run_id"] = f"selector/{name}"
    return spec


SCENARIOS = {
    "positive": selector(),
    "negative": selector(outcome=outcome_rows(POINTS, negative={(35.0, 13.0)})),
    "outside": selector(calmap=calmap_rows([("tabletop", 35.0, 10.0), ("tabletop", 35.0, 11.0)])),
    "disagree": selector(outcome=outcome_rows(POINTS, negative={(35.0, 12.0)}),
                         delta_speed_mps=0.9),
    "forced": selector(variant="forced_preset",
                       outcome=outcome_rows(POINTS, negative={(35.0, 13.0)})),
    "fallback": selector(variant="fallback"),
}


@pytest.fixture(scope="module")
def runs():
    out = {name: sim.simulate(selector_spec(name, cfg)) for name, cfg in SCENARIOS.items()}
    kicker = selector(profile_class="kicker_r35", delta_angle_deg=0.0)
    out["kicker"] = sim.simulate(selector_spec("kicker", kicker, entry_speed_mps=16.5,
                                               terrain=KICKER_TERRAIN))
    out["dart"] = sim.simulate(jump_spec(airborne="dart"))
    out["static_dart"] = sim.simulate(jump_spec(action="static", airborne="dart"))
    return out


def selector_items(events: dict) -> dict:
    return {k[len("selector_"):]: v for k, v in events.items() if k.startswith("selector_")}


def same_trace(a: pd.DataFrame, b: pd.DataFrame) -> bool:
    return a.shape == b.shape and a.equals(b)


def test_positive_branch_executes_the_static_preset(runs):
    run = runs["positive"]
    ev, rec = run.events, selector_items(run.events)
    assert ev["action_executed"] == "static" and ev["complete"]
    assert (rec["action"], rec["branch"], rec["reason"]) == ("static", "preset", "ok")
    assert rec["evidence_source"] == "outcome:tabletop/static@35deg/13mps"
    p0 = run.trace[run.trace["phase"] == "P0"]
    latched = p0[p0["t_s"] >= ev["latch_t_s"]]
    assert (latched[["stroke_cmd_fl", "stroke_cmd_fr", "stroke_cmd_rl",
                     "stroke_cmd_rr"]].to_numpy() == [1.0, 1.0, -1.0, -1.0]).all()
    # executed exactly as the fixed static + DART arm
    assert same_trace(run.trace, runs["static_dart"].trace)


def test_decision_record_is_complete_and_json_safe(runs):
    rec = selector_items(runs["positive"].events)
    expected = (*selector_columns(("static", "timed")), *audit_columns("realized"))
    assert tuple(rec) == expected
    assert [k for k in runs["positive"].events if k.startswith("action_")] == ["action_executed"]
    json.dumps(rec)
    assert all(v is None or isinstance(v, str | bool | int | float) for v in rec.values())
    evaluated = [k for k in selector_columns(("static",)) if not k.startswith("static_d_")]
    assert all(not (isinstance(rec[k], float) and math.isnan(rec[k])) for k in evaluated)
    assert rec["speed_mps"] == pytest.approx(runs["positive"].events["entry_speed_mps"])
    assert rec["baseline_reason"] == "ok" and rec["baseline_angle_deg"] == 35.0
    assert rec["timed_calmap_reason"] == "no_entry"


@pytest.mark.parametrize("name, reason, calmap_reason", [
    ("negative", "no_qualified_candidate", "ok"),
    ("outside", "no_qualified_candidate", "outside_box"),
    ("disagree", "corners_disagree", "ok"),
])
def test_neutral_branches_execute_neutral_plus_dart(runs, name, reason, calmap_reason):
    run = runs[name]
    rec = selector_items(run.events)
    assert run.events["action_executed"] == "neutral"
    assert (rec["action"], rec["branch"], rec["reason"]) == ("neutral", "fallback", reason)
    assert rec["static_calmap_reason"] == calmap_reason
    assert same_trace(run.trace, runs["dart"].trace)


def test_negative_evidence_and_disagreeing_corners_are_recorded(runs):
    neg = selector_items(runs["negative"].events)
    assert neg["static_check_reason"] == "outcome_rule_not_met"
    dis = selector_items(runs["disagree"].events)
    assert dis["uncertainty_decision"] == "abstain"
    assert [dis[f"{p}_action"] for p in ("nominal", "mm", "mp", "pm", "pp")] == [
        "static", "neutral", "static", "neutral", "static"]


def test_n_safeguard_refuses_the_preset_on_the_kicker(runs):
    run = runs["kicker"]
    rec = selector_items(run.events)
    assert run.events["action_executed"] == "neutral"
    assert rec["n_refused"] and rec["static_check_reason"] == "n_safeguard"
    v = rec["speed_mps"]
    assert rec["n_margin_mps2"] == pytest.approx(
        9.81 * math.cos(math.radians(20.0)) - v**2 / 35.0) and rec["n_margin_mps2"] < 2.0
    assert rec["lip_radius_m"] == 35.0


def test_forced_and_fallback_variants(runs):
    forced = selector_items(runs["forced"].events)
    assert runs["forced"].events["action_executed"] == "static"
    assert (forced["branch"], forced["reason"], forced["nominal_action"]) == (
        "forced", "forced_variant", "neutral")
    assert same_trace(runs["forced"].trace, runs["static_dart"].trace)
    fallback = selector_items(runs["fallback"].events)
    assert runs["fallback"].events["action_executed"] == "neutral"
    assert (fallback["reason"], fallback["nominal_action"]) == ("fallback_variant", "static")
    assert same_trace(runs["fallback"].trace, runs["dart"].trace)


def test_realized_audit_after_liftoff(runs):
    ev = runs["positive"].events
    rec = selector_items(ev)
    assert math.isfinite(ev["liftoff_t_s"])
    wheels = [ev[f"takeoff_wheel_speed_radps_{c}"] for c in ("fl", "fr", "rl", "rr")]
    assert rec["realized_theta0_rad"] == ev["takeoff_pitch_rad"]
    assert rec["realized_omega0_radps"] == ev["takeoff_pitch_rate_radps"]
    assert rec["realized_wheel_mean_radps"] == pytest.approx(np.mean(wheels))
    assert isinstance(rec["realized_interval_feasible"], bool)
    assert isinstance(rec["realized_exact_reason"], str)
    inertia = load_vehicle({}).pitch_inertia
    assert rec["realized_b_up_radps"] == pytest.approx(
        sum(1.2 * max(0.0, 125.7 - w) for w in wheels) / inertia)


def test_selector_runs_are_deterministic(runs):
    again = sim.simulate(selector_spec("positive", SCENARIOS["positive"]))
    assert json.dumps(again.events, sort_keys=True) == json.dumps(runs["positive"].events,
                                                                  sort_keys=True)


def test_decision_rows_from_run_records(runs, tmp_path):
    records = [run_record(r, parse_run_spec(r.spec)) for r in runs.values()]
    write_table(pd.DataFrame(records), tmp_path / "runs.parquet", {})
    table = decision_table(pd.read_parquet(tmp_path / "runs.parquet"))
    assert len(table) == len(runs) - 2          # one row per selector request
    assert table.columns[0] == "run_id" and "action" in table and "realized_theta0_rad" in table
    assert table.set_index("run_id").loc["selector/positive", "action"] == "static"
    assert table["realized_interval_feasible"].notna().all()
    assert decision_row(records[-1]) is None     # fixed action: no selector columns
    fixed = pd.DataFrame(records).iloc[-1]
    assert pd.isna(fixed["selector_action"])     # NaN in a mixed run table
    assert not any(k.startswith("selector_") for k in runs["dart"].events)


# -- without the simulator --------------------------------------------------------------

def latch_state(angle=35.0, speed=13.0, **kw) -> LatchState:
    base = dict(t_s=1.0, x_m=-20.0, speed_mps=speed, planned_speed_mps=speed, pitch_rad=0.0,
                pitch_rate_radps=0.0, wheel_speed_radps=(36.0,) * 4, d_lip_m=26.0,
                d_latch_m=26.0, profile="tabletop", angle_deg=angle, rise_m=3.0,
                lip_radius_m=None, lip_arc_m=None, exit_angle_deg=angle, rough=False)
    base.update(kw)
    return LatchState(**base)


def config(**over):
    return parse_run_spec(selector_spec("unit", selector(**over))).params["selector"]


def test_baseline_outside_support_routes_to_dart_but_forced_still_forces():
    no_speed = baseline_rows([("tabletop", 35.0, 10.0), ("tabletop", 35.0, 11.0)])
    action, rec = decide(config(baseline=no_speed), latch_state())
    assert (action, rec["reason"], rec["baseline_reason"]) == (
        "neutral", "baseline_unsupported", "nominal:speed_outside")
    assert math.isnan(rec["natural_theta0_rad"]) and tuple(rec) == selector_columns(
        ("static", "timed"))
    action, rec = decide(config(baseline=no_speed, variant="forced_preset"), latch_state())
    assert (action, rec["branch"]) == ("static", "forced")


def test_the_request_uses_the_planned_speed_and_the_estimate_offsets():
    _, rec = decide(config(angle_estimate_offset_deg=0.5, speed_estimate_offset_mps=-0.1),
                    latch_state(speed=15.0, planned_speed_mps=13.1))
    assert rec["angle_deg"] == 35.5 and rec["speed_mps"] == pytest.approx(13.0)
    assert rec["action"] == "static"
    # a lower n_min admits the kicker preset the 2 m/s² threshold refuses
    kicker = dict(profile_class="kicker_r35", delta_angle_deg=0.0)
    state = latch_state(angle=20.0, speed=16.5, profile="kicker", lip_radius_m=35.0)
    assert decide(config(**kicker), state)[0] == "neutral"
    assert decide(config(**kicker, n_min_mps2=1.0), state)[0] == "static"


def test_a_timed_decision_executes_the_timed_preset_schedule():
    spec = selector_spec("timed", selector(candidates=["timed"],
                                           calmap=calmap_rows(POINTS, "timed"),
                                           outcome=outcome_rows(POINTS, action="timed"),
                                           delta_angle_deg=0.0, delta_speed_mps=0.0))
    params = parse_run_spec(spec).params
    chosen = choose_ground_action("selector", latch_state(), params)
    assert chosen == replace(presets.timed(params), record=chosen.record)
    assert chosen.pulse == (params["t_lead_s"], params["t_pulse_s"], params["gamma_release"])
    assert chosen.record["action"] == "timed"


def test_fixed_actions_write_no_selector_events():
    ga = GroundAction("static", record={"source": "x"})
    assert latch_events("static", {}, ga) == {"action_source": "x"}
    assert GROUND_ACTIONS["static"].liftoff is None
    cfg = config()
    rec = decide(cfg, latch_state())[1]
    assert all(math.isnan(v) for v in realized_record(cfg, rec, None).values())
    measured = realized_record(cfg, rec, MeasuredTakeoff(0.6, -0.4, (40.0, 41.0, 39.0, 40.0)))
    assert measured["realized_wheel_mean_radps"] == pytest.approx(40.0)


@pytest.mark.parametrize("mutate, message", [
    (lambda s: s["controller"]["params"].pop("selector"), "controller.params.selector: required"),
    (lambda s: s["controller"]["params"]["selector"].pop("baseline"),
     "controller.params.selector.baseline: required"),
    (lambda s: s["controller"]["params"]["selector"].update(variant="best"),
     "controller.params.selector.variant"),
    (lambda s: s["controller"]["params"]["selector"].update(candidates=["nose_down"]),
     "controller.params.selector.candidates"),
    (lambda s: s["controller"]["params"]["selector"].update(delta_speed_mps=-0.1),
     "controller.params.selector.delta_speed_mps"),
    (lambda s: s["controller"]["params"]["selector"].update(colour="red"),
     "controller.params.selector.colour: unknown key"),
    (lambda s: s["controller"]["params"]["selector"]["calmap"][2].pop("d_theta0_rad"),
     "controller.params.selector.calmap[2].d_theta0_rad: required"),
    (lambda s: s["controller"]["params"]["selector"]["outcome"][1].update(k_dart=1.5),
     "controller.params.selector.outcome[1].k_dart"),
    (lambda s: s["controller"]["params"]["selector"]["outcome"][0].update(eligible=False),
     "controller.params.selector.outcome: 'eligible' disagrees"),
    (lambda s: s["controller"]["params"]["selector"]["baseline"][0].update(
        flight_time_s=math.nan), "controller.params.selector.baseline[0].flight_time_s"),
    (lambda s: s["controller"]["params"]["selector"].update(calmap=[]),
     "controller.params.selector.calmap: must be a non-empty list"),
    (lambda s: s["controller"]["params"]["selector"]["calmap"][0].update(action="timed2"),
     "controller.params.selector.calmap: no support radius"),
    (lambda s: s["controller"]["params"]["selector"].update(
        support={"calmap_radius": {"static": -1}}),
     "controller.params.selector.support.calmap_radius.static"),
    (lambda s: s["controller"].update(airborne="none"), "controller.airborne"),
])
def test_bad_selector_params_name_the_field(mutate, message):
    spec = copy.deepcopy(selector_spec("bad", selector()))
    mutate(spec)
    with pytest.raises(ValueError, match=message.replace("[", r"\[").replace("]", r"\]")
                       .replace(".", r"\.")):
        parse_run_spec(spec)


def test_selector_key_is_rejected_for_fixed_actions():
    spec = jump_spec(controller={"action": "static", "airborne": "dart",
                                 "params": {"selector": selector()}})
    with pytest.raises(ValueError, match=r"controller\.params\.selector: unknown key"):
        parse_run_spec(spec)
