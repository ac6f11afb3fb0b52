"""The identification stage's pure parts (pipeline/identify) against hand-computed values:
parameter conversions, quantities, loss terms, the search design, the check's judgement,
the selection and the conflicts."""

import math

import numpy as np
import pandas as pd
import pytest

from pipeline import protocol
from pipeline.identify import check, parameters, quantities, search, select
from pipeline.identify.evaluate import score
from pipeline.protocol.identification import Target

from .conftest import repository_protocol


@pytest.fixture(scope="module")
def method():
    return protocol.load("identify", repository_protocol("identify")).identification


@pytest.fixture(scope="module")
def ci_method():
    return protocol.load("identify_ci", repository_protocol("identify_ci")).identification


@pytest.fixture(scope="module")
def vehicle():
    return protocol.load("identify", repository_protocol("identify")).vehicle


def _target(**kw):
    base = dict(id="t", hard=True, weight=1.0, quantity="post_window_max_abs_pitch_deg",
                condition="c", lower=None, upper=None, scale=5.0, source="s")
    return Target(**{**base, **kw})


def test_the_term_is_the_distance_outside_the_bounds_in_scales():
    t = _target(lower=38.0)
    assert t.term(40.0, 10.0) == 0.0
    assert t.term(28.0, 10.0) == pytest.approx(2.0)
    band = _target(lower=9.0, upper=13.0, scale=2.0)
    assert band.term(14.0, 10.0) == pytest.approx(0.5)
    assert band.term(12.0, 10.0) == 0.0
    assert band.term(math.nan, 10.0) == 10.0
    assert band.within(9.0) and band.within(13.0) and not band.within(math.nan)


def test_parameter_values_span_the_range_linear_and_log(method):
    by_id = {p.id: p for p in method.parameters}
    stop = by_id["stop_coeff_npm2"]
    assert stop.value(0.0) == pytest.approx(2e6) and stop.value(1.0) == pytest.approx(2e7)
    assert stop.value(0.5) == pytest.approx(math.sqrt(2e6 * 2e7))
    assert by_id["wheelbase_m"].value(0.5) == pytest.approx(2.45)


def test_the_nominal_values_give_the_nominal_rates(vehicle):
    """1.50 Hz and ζ 0.3585 at the nominal sprung corner (1243/4 kg) are vehicle.yaml's
    27 600 N/m and 2100 N·s/m."""
    m_s = 1243.0 / 4
    f = math.sqrt(27600.0 / m_s) / (2 * math.pi)
    zeta = 2100.0 / (2 * math.sqrt(27600.0 * m_s))
    o = parameters.platform_overrides({"ride_frequency_hz": f, "damping_ratio": zeta}, vehicle)
    assert o.vehicle["suspension"]["spring_rate_npm"] == pytest.approx(27600.0)
    assert o.vehicle["suspension"]["damper_rate_nspm"] == pytest.approx(2100.0)
    assert o.fillet_radius_m is None


def test_unsprung_mass_comes_out_of_the_chassis_and_share_moves_the_cog(vehicle):
    o = parameters.platform_overrides({"unsprung_kg": 55.0, "front_weight_share": 0.55,
                                       "wheelbase_m": 2.6, "entry_fillet_radius_m": 6.0},
                                      vehicle)
    mass = o.vehicle["mass"]
    assert mass["chassis_kg"] + 4 * (mass["hub_kg"] + vehicle["mass"]["wheel_kg"]) == \
        pytest.approx(1383.0)
    assert mass["hub_kg"] == pytest.approx(35.0)
    assert o.vehicle["geometry"]["cog_forward_m"] == pytest.approx(0.05 * 2.6)
    assert o.terrain({"profile": "tabletop", "fillet_radius_m": 10.0})["fillet_radius_m"] == 6.0
    assert o.terrain({"profile": "flat", "fillet_radius_m": None})["fillet_radius_m"] is None
    with pytest.raises(ValueError, match="unknown identification parameter"):
        parameters.platform_overrides({"spring_gain": 1.0}, vehicle)


def test_a_platform_sim_refuses_is_kept_as_a_failed_point(method, vehicle):
    """The low corner of the cube is a car sim loads; the high corner (75 kg corners on a
    2.8 m wheelbase) leaves the chassis too little pitch inertia for the fixed whole-car
    I_yy beside its yaw inertia, which sim refuses: the evaluator keeps that run as
    incomplete with sim's reason, its quantities missing, instead of failing the job."""
    from pipeline.identify.evaluate import Evaluator, run_spec
    from pipeline.protocol import platform
    from sim.vehicle import load_vehicle

    low = parameters.platform_overrides({p.id: p.value(0.0) for p in method.parameters},
                                        vehicle)
    assert load_vehicle(platform.resolve_vehicle(vehicle, low.vehicle)).total_mass == \
        pytest.approx(1383.0)
    high = parameters.platform_overrides({p.id: p.value(1.0) for p in method.parameters},
                                         vehicle)
    proto = protocol.load("identify", repository_protocol("identify"))
    spec = run_spec(proto, high, method.condition("dart_40_13"), "x/dart_40_13",
                    {"candidate_id": "x", "condition": "dart_40_13"})
    with Evaluator(proto) as ev:
        record, q = ev.run(spec)
    assert record["complete"] is False
    assert record["reason"].startswith("refused: vehicle.inertia")
    assert q["success"] is False and math.isnan(q["post_window_max_abs_pitch_deg"])


def test_the_budgets_of_the_issue_example():
    """Takeoff spins 90.5 / 32 rad/s (front / rear) at the 125.7 rad/s envelope with
    I_w 1.2 and I_yy 2043: B↑ = 1.2 (2·35.2 + 2·93.7) / 2043 rad/s = 8.68°/s."""
    up, down = quantities.budgets_degps([90.5, 90.5, 32.0, 32.0], 125.7, 1.2, 2043.0)
    assert up == pytest.approx(math.degrees(1.2 * 257.8 / 2043.0))
    assert up == pytest.approx(8.68, abs=0.01)
    assert down == pytest.approx(math.degrees(1.2 * (2 * 216.2 + 2 * 157.7) / 2043.0))


def test_all_jumps_takes_the_worst_run_and_a_static_change_its_reference(ci_method):
    wheel = next(t for t in ci_method.targets if t.id == "wheel_hard_limit")
    runs = {"dart_35_13": {"max_abs_wheel_speed_radps": 150.0}}
    assert quantities.target_value(wheel, runs, ci_method.target_conditions(wheel)) == 150.0
    runs["dart_35_13"]["max_abs_wheel_speed_radps"] = math.nan
    assert math.isnan(quantities.target_value(wheel, runs, ci_method.target_conditions(wheel)))
    pitch = next(t for t in ci_method.targets if t.id == "static_pitch_nose_up")
    runs = {"static_nose_up": {"settled_pitch_rad": 0.07},
            "static_neutral": {"settled_pitch_rad": 0.01}}
    assert quantities.target_value(pitch, runs, []) == pytest.approx(math.degrees(0.06))


def test_the_loss_is_the_weighted_sum_of_terms(ci_method):
    runs = {"static_neutral": {"settled_pitch_rad": 0.0},
            "static_nose_up": {"settled_pitch_rad": math.radians(3.5)},
            "dart_35_13": {"post_window_max_abs_pitch_deg": 42.0,
                           "max_abs_wheel_speed_radps": 231.2, "nose_up_budget_degps": 8.0}}
    s = score(ci_method, runs)
    assert s.terms == pytest.approx({"static_pitch_nose_up": 0.0, "dart_lands_35_13": 2.0,
                                     "wheel_hard_limit": 1.0, "nose_up_budget": 0.5})
    assert s.hard_loss == pytest.approx(3.0) and s.soft_loss == pytest.approx(0.15)
    assert s.loss == pytest.approx(3.15)


def test_the_sobol_parts_cover_the_batch_once_and_are_seeded(method):
    parts = [search.sobol_part(method, k) for k in range(1, method.design.sobol_batches + 1)]
    ids = [c.id for part in parts for c in part]
    assert len(ids) == len(set(ids)) == method.design.sobol_points
    units = np.array([c.unit for part in parts for c in part])
    assert units.shape == (512, 13) and units.min() >= 0.0 and units.max() < 1.0
    assert search.sobol_part(method, 3) == parts[2]
    with pytest.raises(ValueError):
        search.sobol_part(method, 17)


def _history(method, losses, stage="sobol", round_=0):
    rows = []
    rng = np.random.default_rng(0)
    for i, loss in enumerate(losses):
        row = {"candidate_id": f"s{i + 1:04d}", "stage": stage, "round": round_,
               "loss": loss}
        row.update({f"u_{p}": float(rng.uniform(0.2, 0.8)) for p in method.parameter_ids})
        rows.append(row)
    return pd.DataFrame(rows)


def test_a_refinement_round_walks_every_coordinate_of_its_centre(method):
    history = _history(method, [3.0, 1.0, 2.0])
    out, stopped = search.refine_round(method, history, 1, 1)
    assert stopped == ""
    assert len(out) == 2 * 13 and {c.centre for c in out} == {"s0002"}
    centre = np.array([history.loc[1, f"u_{p}"] for p in method.parameter_ids])
    steps = np.array([c.unit for c in out]) - centre
    assert np.allclose(np.abs(steps).sum(axis=1), 0.1)
    (second, _) = search.refine_round(method, history, 1, 2)
    assert second[0].centre == "s0003"
    improved = pd.concat([history, _history(method, [0.5], stage="refine", round_=1)
                          .assign(candidate_id="r1c1_01")])
    (halved, _) = search.refine_round(method, improved, 2, 1)
    start = improved.iloc[-1][[f"u_{p}" for p in method.parameter_ids]].to_numpy(float)
    assert halved[0].centre == "r1c1_01"
    assert np.allclose(np.abs(np.array([c.unit for c in halved]) - start).sum(axis=1), 0.05)


def test_a_refinement_clips_to_the_cube_and_skips_repeats(method):
    history = _history(method, [1.0])
    history.loc[0, f"u_{method.parameter_ids[0]}"] = 1.0
    out, _ = search.refine_round(method, history, 1, 1)
    assert len(out) == 2 * 13 - 1       # the +step neighbour of coordinate 0 is the centre


def test_the_search_stops_at_zero_loss_or_a_small_gain(method):
    assert search.stopped(_history(method, [0.0, 1.0]), method, 1) == "the best loss is 0"
    sobol = _history(method, [2.0, 1.0])
    round1 = _history(method, [0.9995], stage="refine", round_=1)
    round1["candidate_id"] = "r1c1_01"
    assert "lowered the best loss by" in search.stopped(pd.concat([sobol, round1]), method, 2)
    round1["loss"] = 0.5
    assert search.stopped(pd.concat([sobol, round1]), method, 2) == ""
    assert search.refine_round(method, _history(method, [0.0]), 1, 1)[0] == []


def test_the_check_reads_every_hard_condition_and_its_references(method):
    ids = [c.id for c in check.check_conditions(method)]
    assert "neutral_kicker_18" in ids           # read by the wheel limit over every jump
    assert {"static_neutral", "static_full_drop", "dart_40_13", "neutral_20_13"} <= set(ids)


def _check_runs(candidate, rank, rows):
    return pd.DataFrame([{"candidate_id": candidate, "rank": rank, **r} for r in rows])


def test_a_count_check_and_an_every_run_check(ci_method):
    lands = next(t for t in ci_method.targets if t.id == "dart_lands_35_13")
    pitch = next(t for t in ci_method.targets if t.id == "static_pitch_nose_up")
    rows = [{"condition": "dart_35_13", "session": s, "pair": 1, "success": s == 1,
             "post_window_max_abs_pitch_deg": 10.0, "settled_pitch_rad": math.nan}
            for s in (1, 2)]
    rows += [{"condition": c, "session": s, "pair": 1, "success": False,
              "post_window_max_abs_pitch_deg": math.nan,
              "settled_pitch_rad": math.radians(3.5 if c == "static_nose_up" else 0.0)
              + 0.005 * (s - 1) * (c == "static_nose_up")}
             for c in ("static_neutral", "static_nose_up") for s in (1, 2)]
    runs = _check_runs("x", 1, rows)
    got = select.judge(ci_method, lands, runs)
    assert (got.successes, got.n, got.passed) == (1, 2, False)
    got = select.judge(ci_method, pitch, runs)
    assert got.passed and got.low == pytest.approx(3.5)
    assert got.high == pytest.approx(3.5 + math.degrees(0.005))


def test_edges_spare_parameters_with_physical_bounds(ci_method):
    row = pd.Series({"u_damper_rebound_ratio": 0.99, "u_stop_rebound_damping": 0.0})
    assert select.edges(ci_method, row) == ["damper_rebound_ratio"]
    row["u_damper_rebound_ratio"] = 0.5
    assert select.edges(ci_method, row) == []


def test_conflicts_are_the_best_compromise_of_each_pair(ci_method):
    cands = pd.DataFrame({"candidate_id": ["a", "b", "c"],
                          "term_static_pitch_nose_up": [0.0, 2.0, 1.0],
                          "term_dart_lands_35_13": [3.0, 0.0, 1.0],
                          "term_wheel_hard_limit": [0.0, 0.0, 0.0]})
    frame = select.conflicts(ci_method, cands).set_index(["target_a", "target_b"])
    row = frame.loc[("static_pitch_nose_up", "dart_lands_35_13")]
    assert row["best_compromise"] == 1.0 and row["candidate_id"] == "c"
    assert not row["met_together"]
    assert frame.loc[("static_pitch_nose_up", "wheel_hard_limit"), "met_together"]


def test_the_lowest_ranked_passing_candidate_at_no_edge_is_chosen(ci_method):
    def runs(cid, rank, lands):
        rows = [{"condition": "dart_35_13", "session": s, "pair": 1, "success": lands,
                 "post_window_max_abs_pitch_deg": 5.0, "max_abs_wheel_speed_radps": 100.0,
                 "settled_pitch_rad": math.nan} for s in (1, 2)]
        rows += [{"condition": c, "session": s, "pair": 1, "success": False,
                  "post_window_max_abs_pitch_deg": math.nan, "max_abs_wheel_speed_radps": 0.0,
                  "settled_pitch_rad": math.radians(3.5) * (c == "static_nose_up")}
                 for c in ("static_neutral", "static_nose_up") for s in (1, 2)]
        return _check_runs(cid, rank, rows)

    checked = pd.DataFrame({"candidate_id": ["a", "b", "c"], "loss": [0.1, 0.2, 0.3],
                            "u_damper_rebound_ratio": [0.5, 0.999, 0.5],
                            "u_stop_rebound_damping": [0.5, 0.5, 0.0]})
    cands = checked.assign(**{f"term_{t.id}": 0.0 for t in ci_method.targets})
    check_runs = pd.concat([runs("a", 1, False), runs("b", 2, True), runs("c", 3, True)])
    result = select.decide(ci_method, cands, checked, check_runs)
    assert result.chosen == "c"          # a fails the landing count, b is at an edge
    assert set(result.checks["candidate_id"]) == {"a", "b", "c"}
    none = select.decide(ci_method, cands, checked.iloc[:2], check_runs)
    assert none.chosen is None and "nominal platform stays" in none.reason



def test_the_nominal_values_are_the_inverse_of_the_conversions(method, vehicle):
    """platform_overrides(nominal_values) gives back vehicle.yaml's rates, COM offset and
    masses: the report's "nominal" column is the car the protocol runs."""
    nominal = parameters.nominal_values(vehicle, 10.0)
    assert set(nominal) == set(method.parameter_ids)
    o = parameters.platform_overrides(nominal, vehicle)
    for key in ("spring_rate_npm", "damper_rate_nspm", "stop_zone_m"):
        assert o.vehicle["suspension"][key] == pytest.approx(vehicle["suspension"][key])
    assert o.vehicle["geometry"]["cog_forward_m"] == pytest.approx(0.0, abs=1e-12)
    assert o.vehicle["mass"]["chassis_kg"] == pytest.approx(vehicle["mass"]["chassis_kg"])
    assert o.fillet_radius_m == 10.0
