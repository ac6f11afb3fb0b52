"""DART speed gate (paper Sec. III-C, Table I): pass / reshape / refuse at the latch."""

import pytest

from sim.control.approach import latch_distance
from sim.control.gate import speed_gate
from tests.sim.conftest import jump_spec

TABLE = [{"entry_speed_mps": v, "feasible": ok}
         for v, ok in ((11.0, True), (12.0, True), (13.0, True), (14.0, False), (15.0, False))]


def test_gate_decisions():
    assert speed_gate(TABLE, 12.9, 20.0, 4.0).decision == "pass"
    reshape = speed_gate(TABLE, 15.0, 20.0, 4.0)
    assert (reshape.decision, reshape.target_mps) == ("reshape", 13.0)
    assert speed_gate(TABLE, 15.0, 2.0, 4.0).decision == "refuse"   # no runway to slow
    never = [{**row, "feasible": False} for row in TABLE]
    assert speed_gate(never, 12.0, 20.0, 4.0).decision == "refuse"


def test_latch_distance():
    assert latch_distance(13.0, 2.0, 6.0, 2.0) == pytest.approx(26.0)
    assert latch_distance(30.0, 2.0, 6.0, 2.0) == pytest.approx(900.0 / 12.0 + 2.0)


def _gated(speed, table):
    return jump_spec(speed=speed, airborne="dart",
                     controller={"action": "neutral", "airborne": "dart", "speed_gate": True,
                                 "params": {"gate_table": table}})


def test_refusal_stops_before_the_lip(run_cached):
    never = [{**row, "feasible": False} for row in TABLE]
    run = run_cached(_gated(13.0, never))
    ev = run.events
    assert ev["gate_decision"] == "refuse" and ev["reason"] == "refused" and ev["complete"]
    assert ev["stop_margin_m"] > 5.0
    assert run.trace.phase.iloc[-1] == "STOP"
    assert run.trace.x_m.max() < ev["fillet_start_x_m"]
    assert ev["d_latch_m"] == pytest.approx(26.0, abs=0.2)


def test_reshape_slows_takeoff(run_cached):
    shaped = run_cached(_gated(15.0, TABLE)).events
    plain = run_cached(jump_spec(speed=15.0, airborne="dart")).events
    assert shaped["gate_decision"] == "reshape" and shaped["gate_target_mps"] == 13.0
    assert shaped["takeoff_v_mps"] < plain["takeoff_v_mps"] - 1.0
    assert shaped["complete"]


def test_an_arms_lead_time_sets_its_latch_distance(run_cached):
    """controller.params.t_act_s (paper Sec. III-C, the selector-timing study): a 0.8 s lead
    at 13 m/s latches at the braking bound v²/(2·6) + 2 = 16.1 m instead of v·2.0 = 26 m,
    so the preset finishes nearer the lip. Each run starts approach.settle_s before its own
    latch point, so both latch, and finish the preset, as long after their start."""
    lead = {"action": "static", "airborne": "none"}
    short = run_cached(jump_spec(action="static", controller={**lead,
                                                              "params": {"t_act_s": 0.8}}))
    default = run_cached(jump_spec(action="static")).events
    assert default["d_latch_m"] == pytest.approx(26.0, abs=0.2)
    assert short.events["d_latch_m"] == pytest.approx(13.0**2 / 12.0 + 2.0, abs=0.3)
    assert short.events["latch_x_m"] > default["latch_x_m"] + 9.0
    assert short.events["latch_t_s"] == pytest.approx(default["latch_t_s"], abs=0.015)
    assert short.events["preset_done_t_s"] == pytest.approx(default["preset_done_t_s"],
                                                            abs=0.015)
    lip = default["lip_x_m"]
    done_x = {name: run.trace.x_m[run.trace.t_s >= run.events["preset_done_t_s"]].iloc[0]
              for name, run in (("short", short), ("default", run_cached(
                  jump_spec(action="static"))))}
    assert lip - done_x["short"] < lip - done_x["default"] - 9.0
