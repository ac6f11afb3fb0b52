"""Pure pieces of the report stage against hand-computed values (pipeline/report/)."""

import math
from dataclasses import replace

import pandas as pd
import pytest

from analysis.contrasts import contrast_table, cross_study_table
from analysis.endpoints import settled_state
from pipeline import protocol
from pipeline.protocol.errors import ProtocolError
from pipeline.protocol.model import freeze
from pipeline.report.render import figure_data, latex, markdown
from pipeline.report.sections import claims, contrasts, static

from .conftest import REPO, REPOSITORY_PROFILES, edit_yaml, repository_protocol

DESCRIPTIVE_GATES = {"speed_match_tol_mps": None, "timebase": True, "loso": False,
                     "hard_limit_221_2": False, "complete_window": False}


def _runs(success_a, success_b):
    """A run table of two arms, pairs (session, pair) in order, one binary endpoint."""
    rows = []
    for i, (ya, yb) in enumerate(zip(success_a, success_b, strict=True)):
        for arm, y in (("a", ya), ("b", yb)):
            rows.append({"condition": "c", "session": i // 2 + 1, "pair": i % 2 + 1,
                         "arm": arm, "order": 0 if arm == "a" else 1, "timebase_ok": True,
                         "complete": True, "window_complete": True, "ok": bool(y)})
    return pd.DataFrame(rows)


def test_outcome_rates_carry_k_n_and_wilson_bounds_of_the_effects_row():
    spec = {"id": "x", "family": "f", "status": "descriptive", "condition": "c", "arm_a": "a",
            "arm_b": "b", "endpoint": "ok", "alternative": "two-sided",
            "gates": DESCRIPTIVE_GATES}
    effects = contrast_table(_runs([1, 1, 1, 0], [0, 0, 0, 0]), [spec], n_resamples=50)
    rates = figure_data.outcome_rates(effects.assign(study="s"))
    assert list(rates["arm"]) == ["a", "b"]
    assert list(rates["k"]) == [3, 0] and list(rates["n"]) == [4, 4]
    # Wilson 95 %, z = 1.959964: 3/4 -> [0.3006, 0.9544]; 0/4 -> [0, 0.4899]
    assert rates["wilson_low"].tolist() == pytest.approx([0.30064, 0.0], abs=5e-5)
    assert rates["wilson_high"].tolist() == pytest.approx([0.95442, 0.48990], abs=5e-5)
    assert rates["rate"].tolist() == [0.75, 0.0]


def test_outcome_rates_ignore_continuous_endpoints():
    effects = pd.DataFrame([{"study": "s", "id": "x", "binary": False, "arm_a": "a"}])
    assert figure_data.outcome_rates(effects).empty


def test_contrast_rows_show_the_weighted_sum_and_k_n_per_arm():
    """A two-arm and a weights row side by side (pairs in sessions 1, 1, 2, 2): a weights
    row names its arms and weights and has k/n per arm but no arm A/B columns."""
    runs = _runs([1, 1, 1, 0], [0, 0, 0, 0])
    third = runs[runs["arm"] == "a"].assign(arm="c", ok=[True, False, True, True])
    runs = pd.concat([runs, third], ignore_index=True)
    base = {"family": "f", "status": "descriptive", "condition": "c", "endpoint": "ok",
            "alternative": "two-sided", "gates": DESCRIPTIVE_GATES}
    specs = [{**base, "id": "two", "arm_a": "a", "arm_b": "b"},
             {**base, "id": "mix", "weights": {"b": -0.5, "a": 1, "c": -0.5}}]
    effects = contrast_table(runs, specs, n_resamples=50).assign(study="s")
    view = contrasts.contrast_rows(effects).set_index("id")
    assert view.loc["two", "contrast"] == "a - b"
    assert view.loc["two", "k/n"] == "a 3/4, b 0/4"
    assert view.loc["two", "Wilson A"] == "[0.3006, 0.9544]"
    # d = a - b/2 - c/2 per pair: 0.5, 1, 0.5, -0.5 -> sessions 0.75, 0 -> effect 0.375
    assert view.loc["mix", "contrast"] == "-0.5*b + a - 0.5*c"
    assert view.loc["mix", "k/n"] == "b 0/4, a 3/4, c 3/4"
    assert view.loc["mix", "effect"] == pytest.approx(0.375)
    assert view.loc["mix", "Wilson A"] == "" and math.isnan(view.loc["mix", "mean A"])
    rows = effects.set_index("id")
    assert claims.describe_row({**rows.loc["two"], "id": "two"}).startswith(
        "two (descriptive, a - b): a 3/4, b 0/4; effect +0.75 [")
    assert claims.describe_row({**rows.loc["mix"], "id": "mix"}).startswith(
        "mix (descriptive, -0.5*b + a - 0.5*c): b 0/4, a 3/4, c 3/4; effect +0.375 [")
    assert "-0.5*b + a - 0.5*c" in latex.tabular(view.reset_index(), "contrasts", "contrasts")
    assert "| mix |" in markdown.table(view.reset_index())


def test_contrast_rows_show_a_condition_weighted_row_as_its_formula():
    """Two conditions c (sessions 1, 1, 2, 2: a - b = 1, 1, 1, 0) and e (all 0): the
    condition-weighted row [c] - [e] of (a - b) has effect 0.75 - 0, the tuple test, no
    k/n per arm and both conditions in the condition column."""
    runs = _runs([1, 1, 1, 0], [0, 0, 0, 0])
    runs = pd.concat([runs, _runs([0, 0, 0, 0], [0, 0, 0, 0]).assign(condition="e")],
                     ignore_index=True)
    spec = {"id": "across", "family": "f", "status": "descriptive",
            "conditions": {"c": 1, "e": -1}, "arm_a": "a", "arm_b": "b", "endpoint": "ok",
            "alternative": "two-sided", "gates": DESCRIPTIVE_GATES}
    effects = contrast_table(runs, [spec], n_resamples=50).assign(study="s")
    view = contrasts.contrast_rows(effects).set_index("id")
    assert view.loc["across", "contrast"] == "[c] - [e] of (a - b)"
    assert view.loc["across", "condition"] == "c, e"
    assert view.loc["across", "test"] == "wilcoxon-session-tuples"
    assert view.loc["across", "k/n"] == "" and view.loc["across", "Wilson A"] == ""
    assert view.loc["across", "effect"] == pytest.approx(0.75)
    row = effects.iloc[0].to_dict()
    assert claims.describe_row(row).startswith(
        "across (descriptive, [c] - [e] of (a - b)): effect +0.75 [")
    assert contrasts.contrast_text({"arms": ["p", "n"], "weights": [1.0, -1.0],
                                    "conditions": ["v11_5", "v12", "v10", "v13"],
                                    "condition_weights": [0.5, 0.5, -0.5, -0.5],
                                    "term_studies": []}) == (
        "0.5*[v11_5] + 0.5*[v12] - 0.5*[v10] - 0.5*[v13] of (p - n)")


def test_contrast_rows_show_a_cross_study_row_as_its_terms():
    """Study s1 (a - b = 1, 1, 1, 0 in sessions 1, 1, 2, 2) and study s2 (arms p, q, all
    0): the cross-study row [s1/c: a - b] - [s2/c: p - q] has effect 0.75, the tuple test,
    no arms of its own and both terms in the condition column."""
    s2 = _runs([0, 0, 0, 0], [0, 0, 0, 0]).replace({"arm": {"a": "p", "b": "q"}})
    spec = {"id": "x", "family": "f", "status": "descriptive", "endpoint": "ok",
            "alternative": "two-sided", "gates": DESCRIPTIVE_GATES, "terms": [
                {"study": "s1", "condition": "c", "arm_a": "a", "arm_b": "b", "weight": 1},
                {"study": "s2", "condition": "c", "arm_a": "p", "arm_b": "q", "weight": -1}]}
    effects = cross_study_table({"s1": _runs([1, 1, 1, 0], [0, 0, 0, 0]), "s2": s2}, [spec],
                                n_resamples=50).assign(study="s1, s2")
    view = contrasts.contrast_rows(effects).iloc[0]
    assert view["contrast"] == "[s1/c: a - b] - [s2/c: p - q]"
    assert view["condition"] == "s1/c, s2/c" and view["study"] == "s1, s2"
    assert view["test"] == "wilcoxon-session-tuples" and view["k/n"] == ""
    assert view["effect"] == pytest.approx(0.75) and view["Wilson A"] == ""
    assert claims.describe_row(effects.iloc[0].to_dict()).startswith(
        "x (descriptive, [s1/c: a - b] - [s2/c: p - q]): effect +0.75 [")
    assert contrasts.contrast_text({"term_studies": ["u", "v", "w"],
                                    "conditions": ["c1", "c1", "c2"],
                                    "term_arms_a": ["a", "a", "p"],
                                    "term_arms_b": ["b", "b", "q"],
                                    "condition_weights": [0.5, 0.5, -1.0]}) == (
        "0.5*[u/c1: a - b] + 0.5*[v/c1: a - b] - [w/c2: p - q]")


def test_arm_counts_are_empty_for_a_continuous_endpoint_or_no_pairs():
    row = {"binary": False, "n_pairs": 4, "arms": ["a", "b"], "k_by_arm": []}
    assert contrasts.arm_counts(row) == ""
    assert contrasts.arm_counts({**row, "binary": True, "n_pairs": 0,
                                 "k_by_arm": [0, 0]}) == ""


def _trace(z_end, pitch_end):
    """1 s settle trace at 0.1 s steps: transient, then z_end/pitch_end from t = 0.5 s."""
    t = [round(0.1 * i, 1) for i in range(11)]
    return pd.DataFrame({"t_s": t, "z_m": [0.0] * 5 + [z_end] * 6,
                         "pitch_rad": [0.0] * 5 + [pitch_end] * 6})


def test_settled_state_averages_the_last_window():
    trace = _trace(0.7, 0.05)
    trace.loc[10, "z_m"] = 0.76                      # last sample differs: mean of 6 samples
    state = settled_state(trace, window_s=0.5)
    assert state["z_m"] == pytest.approx((0.7 * 5 + 0.76) / 6)
    assert state["pitch_rad"] == pytest.approx(0.05)


def test_static_summary_is_the_paired_change_versus_neutral():
    runs = pd.DataFrame([{"run_id": f"{arm}{p}", "condition": "flat", "session": 1, "pair": p,
                          "arm": arm} for p in (1, 2) for arm in ("neutral", "lift")])
    settled = pd.DataFrame([
        {"run_id": "neutral1", "z_m": 0.60, "pitch_rad": 0.0},
        {"run_id": "lift1", "z_m": 0.68, "pitch_rad": math.radians(1.0)},
        {"run_id": "neutral2", "z_m": 0.62, "pitch_rad": 0.0},
        {"run_id": "lift2", "z_m": 0.71, "pitch_rad": math.radians(3.0)},
    ])
    out = static.static_summary(runs, settled, "neutral",
                                {"neutral": "neutral", "lift": "static_full_lift"})
    lift = out.set_index("arm").loc["lift"]
    assert lift["pairs"] == 2
    assert lift["ride_height_change_cm"] == pytest.approx(8.5)       # (8 + 9) / 2
    assert lift["ride_height_change_min_cm"] == pytest.approx(8.0)
    assert lift["ride_height_change_max_cm"] == pytest.approx(9.0)
    assert lift["pitch_change_deg"] == pytest.approx(2.0)
    assert out.set_index("arm").loc["neutral", "ride_height_change_cm"] == 0.0
    assert list(out["arm"]) == ["neutral", "lift"]


def _effect(status, passes, effect=1.0):
    return {"id": "x", "status": status, "claim_passes": passes, "effect": effect}


@pytest.mark.parametrize(("rows", "sign", "expected"), [
    ([], None, claims.NOT_RUN),
    ([_effect("descriptive", pd.NA)], None, claims.DESCRIPTIVE),
    ([_effect("confirmatory", True)], None, claims.REPRODUCED),
    ([_effect("confirmatory", True)], 1, claims.REPRODUCED),
    ([_effect("confirmatory", True, effect=-0.5)], 1, claims.NOT_REPRODUCED),
    ([_effect("confirmatory", False)], None, claims.NOT_REPRODUCED),
    ([_effect("confirmatory", True), _effect("confirmatory", False)], None,
     claims.NOT_REPRODUCED),
    ([_effect("confirmatory", True), _effect("descriptive", pd.NA)], None, claims.REPRODUCED),
])
def test_verdict_rule(rows, sign, expected):
    frame = pd.DataFrame(rows, columns=["id", "status", "claim_passes", "effect"])
    assert claims.verdict(frame, sign) == expected


def test_v_star_matches_the_paper():
    # paper Sec. V-D: v* = 17.96 m/s for R = 35 m, 20 deg; 14.2 m/s for R = 22 m
    assert figure_data.v_star(35.0, 20.0, 9.81) == pytest.approx(17.96, abs=0.005)
    assert figure_data.v_star(22.0, 20.0, 9.81) == pytest.approx(14.2, abs=0.05)


def test_axle_leave_times_are_the_sample_after_the_last_contact():
    t = [0.0, 0.01, 0.02, 0.03, 0.04, 0.05]
    front = [True, True, False, False, False, False]
    rear = [True, True, True, True, False, False]
    trace = pd.DataFrame({"t_s": t, "contact_fl": front, "contact_fr": front,
                          "contact_rl": rear, "contact_rr": [False] * 6})
    assert figure_data.axle_leave_times(trace, 4) == {"front": 0.02, "rear": 0.04}


def test_ladder_points_need_two_values_of_the_ladder_variable():
    effects = pd.DataFrame([{"study": "s", "id": f"c{v}", "condition": f"v{v}", "arm_a": "a",
                             "arm_b": "b", "endpoint": "y", "effect": 0.1 * v}
                            for v in (13, 11)])
    conditions = pd.DataFrame([{"study": "s", "condition": f"v{v}", "terrain": "tabletop_35",
                                "profile": "tabletop", "angle_deg": 35.0,
                                "lip_radius_m": None, "entry_speed_mps": float(v)}
                               for v in (13, 11)])
    points = figure_data.ladder_points(effects, conditions, "speed")
    assert list(points["x"]) == [11.0, 13.0]
    assert figure_data.ladder_points(effects, conditions, "geometry").empty
    assert figure_data.ladder_points(effects, conditions, "mechanism").empty


def test_every_paper_claim_names_known_contrasts():
    for name in REPOSITORY_PROFILES:
        claims.check_references(protocol.load(name, repository_protocol(name)))


def test_paper_claim_with_summary_and_contrasts_is_refused(protocol_dir):
    def change(doc):
        doc["claims"][3]["contrasts"] = ["fc_ok_preset_vs_natural"]

    edit_yaml(protocol_dir / "paper.yaml", change)
    with pytest.raises(ProtocolError, match=r"paper\.yaml: field 'claims\[3\]\.contrasts'"):
        protocol.load("ci", protocol_dir)


def test_unknown_contrast_in_a_paper_claim_is_refused(protocol_dir):
    def change(doc):
        doc["claims"][0]["contrasts"] = ["no_such_contrast"]

    edit_yaml(protocol_dir / "paper.yaml", change)
    message = r"field 'claims\[0\]\.contrasts\[0\]': unknown contrast"
    with pytest.raises(ProtocolError, match=message):
        claims.check_references(protocol.load("ci", protocol_dir))


def test_claim_row_gives_the_effect_relative_to_the_arm_b_mean():
    """Peak deceleration a = 31, 33, 30, 34 g, b = 30 g (sessions 1, 1, 2, 2): d = 1, 3, 0,
    4, session effects 2 and 2, effect 2 g = +6.67 % of the b mean 30 g; shown only when
    asked, and never for a weights row (no arm-B mean)."""
    runs = _runs([1, 1, 1, 1], [1, 1, 1, 1])
    runs["peak_decel_cfc10_g"] = [31.0, 30.0, 33.0, 30.0, 30.0, 30.0, 34.0, 30.0]
    base = {"family": "f", "status": "descriptive", "condition": "c",
            "endpoint": "peak_decel_cfc10_g", "alternative": "two-sided",
            "gates": DESCRIPTIVE_GATES}
    effects = contrast_table(runs, [{**base, "id": "two", "arm_a": "a", "arm_b": "b"},
                                    {**base, "id": "mix", "weights": {"a": 1, "b": -1}}],
                             n_resamples=50).set_index("id")
    two = {**effects.loc["two"], "id": "two"}
    assert two["effect"] == pytest.approx(2.0) and two["mean_b"] == pytest.approx(30.0)
    assert claims.relative_text(two).startswith("+6.67 % of the b mean 30 [")
    assert "effect +2 g [" in claims.describe_row(two)
    assert ", +6.67 % of the b mean 30 [" in claims.describe_row(two, relative=True)
    assert "%" not in claims.describe_row(two)
    assert claims.relative_text({**effects.loc["mix"], "id": "mix"}) == ""


def test_relative_endpoint_of_no_listed_two_arm_contrast_is_refused(protocol_dir):
    def change(doc):
        index = next(i for i, c in enumerate(doc["claims"]) if c["id"] == "landing_end_variants")
        doc["claims"][index]["relative_endpoints"] = ["takeoff_pitch_rad"]
        change.index = index

    edit_yaml(protocol_dir / "paper.yaml", change)
    message = (rf"field 'claims\[{change.index}\]\.relative_endpoints\[0\]': not the "
               "endpoint of a listed two-arm contrast")
    with pytest.raises(ProtocolError, match=message):
        claims.check_references(protocol.load("ci", protocol_dir))


def test_ablation_summary_medians_and_differences_to_all_on():
    """Medians of the natural arm per (option set, condition), the paired preset shift, and
    each minus the all-on row of the same condition (hand-computed)."""
    from pipeline.report.sections import ablation

    def table(pitch_deg, contact_deg, preset_contact_deg):
        rows = []
        for i, (p, c, pc) in enumerate(zip(pitch_deg, contact_deg, preset_contact_deg,
                                           strict=True)):
            base = {"condition": "a35_v13", "session": 1 + i // 2, "pair": 1 + i % 2,
                    "takeoff_v_mps": 11.0 + i, "takeoff_pitch_rate_radps": -0.5,
                    "takeoff_wheel_speed_mean_radps": 60.0}
            rows.append({**base, "arm": "natural", "takeoff_pitch_rad": math.radians(p),
                         "first_contact_pitch_rad": math.radians(c)})
            rows.append({**base, "arm": "preset", "takeoff_pitch_rad": math.radians(p + 3),
                         "first_contact_pitch_rad": math.radians(pc)})
        return pd.DataFrame(rows)

    runs = {"ablation_all_on": table([36, 37, 38], [-8, -9, -7], [20, 21, 25]),
            "ablation_no_tyre": table([35, 35, 36], [-12, -11, -13], [19, 22, 20])}
    out = ablation.ablation_summary(runs, "natural", "preset",
                                    {"ablation_all_on": "none", "ablation_no_tyre": "tyre"})
    on, off = out.iloc[0], out.iloc[1]
    assert (on["option_set"], off["option_set"], off["options_off"]) == ("all_on", "no_tyre",
                                                                         "tyre")
    assert on["natural_runs"] == 3 and on["takeoff_v_mps"] == 12.0
    assert on["takeoff_pitch_deg"] == pytest.approx(37.0)
    assert on["first_contact_pitch_deg"] == pytest.approx(-8.0)
    assert on["takeoff_pitch_rate_degps"] == pytest.approx(math.degrees(-0.5))
    assert on["preset_d_land_deg"] == pytest.approx(30.0)    # median of 28, 30, 32
    assert off["d_takeoff_pitch_deg"] == pytest.approx(35.0 - 37.0)
    assert off["d_first_contact_pitch_deg"] == pytest.approx(-12.0 - -8.0)
    assert off["d_preset_d_land_deg"] == pytest.approx(33.0 - 30.0)  # 31, 33, 33
    assert on["d_wheel_spin_mean_radps"] == 0.0


def test_ablation_options_off_reads_the_vehicle_overrides():
    from pipeline.report.sections import ablation

    proto = protocol.load("default", REPO / "protocol")
    study = proto.studies["ablation_all_on"]
    assert ablation.options_off(replace(study, vehicle_overrides=None)) == "none"
    spec = replace(study, vehicle_overrides=freeze(
        {"physics": {"tyre": {"enabled": False}, "aero": {"enabled": True}}}))
    assert ablation.options_off(spec) == "tyre"
    assert ablation.options_off(proto.studies["ablation_no_tyre"]) == "tyre"
    assert ablation.ablation_studies(proto)[0] == "ablation_all_on"
    assert len(ablation.ablation_studies(proto)) == 5
