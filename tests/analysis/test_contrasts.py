"""Contrast and ladder tables on synthetic run tables (docs/statistics.md, contrasts;
docs/interfaces.md, contrast spec and effects row)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from scipy import stats
from statsmodels.stats.proportion import proportion_confint

from analysis.contrasts import contrast_table, ladder_table

GATES = {"speed_match_tol_mps": 0.1, "timebase": True, "loso": True,
         "hard_limit_221_2": True, "complete_window": True}


def is_true(x):
    return x is not pd.NA and bool(x) is True


def is_false(x):
    return x is not pd.NA and bool(x) is False


def spec(cid, condition, family="boundary", status="confirmatory", endpoint="post_touchdown_ok",
         alternative="two-sided", gates=GATES, arm_a="darts", arm_b="dart"):
    return {"id": cid, "family": family, "status": status, "condition": condition,
            "arm_a": arm_a, "arm_b": arm_b, "endpoint": endpoint,
            "alternative": alternative, "gates": dict(gates)}


@pytest.fixture
def boundary(make_runs):
    runs = pd.concat([make_runs([1] * 8, condition=c, seed=i)
                      for i, c in enumerate(["c40_13", "c35_15", "c35_16"])],
                     ignore_index=True)
    specs = [spec("b40_13", "c40_13"),
             spec("b35_15", "c35_15", status="descriptive"),
             spec("b35_16", "c35_16", status="descriptive")]
    return runs, specs


def test_paper_boundary_family(boundary):
    """Paper Sec. V: 24/24 vs 0/24, effect +1.00, CI [1, 1], Holm p = 0.0234 (3 rows)."""
    runs, specs = boundary
    t = contrast_table(runs, specs, n_resamples=2000).set_index("id")
    r = t.loc["b40_13"]
    assert (r.k_a, r.n_a, r.k_b, r.n_b) == (24, 24, 0, 24)
    assert (r.effect, r.ci_low, r.ci_high) == (1.0, 1.0, 1.0)
    assert r.p_raw == 2 / 256
    assert r.p_holm == pytest.approx(0.0234375)
    assert r.loso and r.gates_pass and is_true(r.claim_passes)
    lo, hi = proportion_confint(24, 24, method="wilson")
    assert (r.wilson_a_low, r.wilson_a_high) == (pytest.approx(lo), pytest.approx(hi))
    assert t.loc["b35_15", "claim_passes"] is pd.NA
    assert list(t.loc["b40_13", "session_effects"]) == [1.0] * 8


def test_paper_timing_contrast(make_runs):
    """23/24 vs 0/24 in 8 sessions, family of two: Holm p = 2 * 2/256 = 0.0156."""
    effects = [1, 1, 1, 1, 1, 1, 1, 2 / 3]
    runs = pd.concat([make_runs(effects, condition="t115", arms=("timed35", "static")),
                      make_runs([0] * 8, condition="t115", arms=("timed15", "static"))
                      .query("arm == 'timed15'")], ignore_index=True)
    specs = [spec("best", "t115", family="timing", arm_a="timed35", arm_b="static"),
             spec("worst", "t115", family="timing", arm_a="timed15", arm_b="static",
                  status="descriptive")]
    t = contrast_table(runs, specs, n_resamples=2000).set_index("id")
    r = t.loc["best"]
    assert (r.k_a, r.k_b) == (23, 0)
    assert r.effect == pytest.approx((7 + 2 / 3) / 8)
    assert r.p_raw == 2 / 256 and r.p_holm == pytest.approx(0.015625)
    assert r.ci_high == 1.0 and r.ci_low >= 2 / 3
    assert t.loc["worst", "p_raw"] == 1.0 and t.loc["worst", "p_holm"] == 1.0


def test_holm_is_within_family_from_the_specs(boundary):
    runs, specs = boundary
    specs[2]["family"] = "other"
    t = contrast_table(runs, specs, n_resamples=500).set_index("id")
    assert t.loc["b40_13", "p_holm"] == pytest.approx(2 * 2 / 256)
    assert t.loc["b35_16", "p_holm"] == pytest.approx(2 / 256)


def test_one_sided_alternative(boundary):
    runs, specs = boundary
    specs = [dict(s, alternative="greater") for s in specs]
    t = contrast_table(runs, specs, n_resamples=500).set_index("id")
    assert t.loc["b40_13", "p_raw"] == 1 / 256
    specs = [dict(s, alternative="less") for s in specs]
    assert contrast_table(runs, specs, n_resamples=500)["p_raw"].eq(1.0).all()


def test_speed_match_gate_fails(make_runs):
    runs = make_runs([1] * 8, speed_offset=0.2)
    t = contrast_table(runs, [spec("c", "c40_13")], n_resamples=500).iloc[0]
    assert t.speed_diff_mps == pytest.approx(0.2, abs=0.02)
    assert is_false(t.gate_speed_match)
    assert t.p_holm < 0.05 and not t.gates_pass and is_false(t.claim_passes)
    ok = contrast_table(make_runs([1] * 8, speed_offset=0.05), [spec("c", "c40_13")],
                        n_resamples=500).iloc[0]
    assert ok.gate_speed_match and ok.claim_passes


def test_speed_match_is_session_equal_mean_difference(make_runs):
    runs = make_runs([1] * 8)
    a = runs["arm"] == "darts"
    runs.loc[a & (runs["session"] == 1), "entry_speed_mps"] += 0.8   # one session off
    t = contrast_table(runs, [spec("c", "c40_13")], n_resamples=500).iloc[0]
    va = runs.loc[a, "entry_speed_mps"].to_numpy()
    vb = runs.loc[~a, "entry_speed_mps"].to_numpy()
    assert t.speed_diff_mps == pytest.approx(np.mean(va - vb))     # equal R_s here
    assert t.speed_diff_max_abs_mps == pytest.approx(np.max(np.abs(va - vb)))
    assert t.gate_speed_match == (abs(t.speed_diff_mps) <= 0.1)


def test_timebase_exclusion_is_counted_and_gates(make_runs):
    runs = make_runs([1] * 8)
    runs.loc[(runs["session"] == 2) & (runs["pair"] == 1) & (runs["arm"] == "dart"),
             "timebase_ok"] = False
    t = contrast_table(runs, [spec("c", "c40_13")], n_resamples=500).iloc[0]
    assert (t.n_timebase_excluded_runs, t.n_timebase_excluded_pairs) == (1, 1)
    assert (t.n_pairs, t.n_a, t.k_a) == (23, 23, 23)
    assert not t.gate_timebase and is_false(t.claim_passes)
    no_gate = contrast_table(runs, [spec("c", "c40_13", gates={**GATES, "timebase": False})],
                             n_resamples=500).iloc[0]
    assert no_gate.gate_timebase is pd.NA and no_gate.n_timebase_excluded_runs == 1
    assert no_gate.claim_passes


def test_hard_limit_and_complete_window_gates(make_runs):
    runs = make_runs([1] * 8)
    runs.loc[3, "wheel_over_221_2"] = True
    t = contrast_table(runs, [spec("c", "c40_13")], n_resamples=500).iloc[0]
    assert t.n_over_221_2 == 1 and not t.gate_hard_limit_221_2 and not t.claim_passes
    runs = make_runs([1] * 8)
    runs.loc[5, "window_complete"] = False
    t = contrast_table(runs, [spec("c", "c40_13")], n_resamples=500).iloc[0]
    assert t.n_incomplete_window == 1 and not t.gate_complete_window and not t.claim_passes


def test_loso_gate_fails(make_runs):
    runs = make_runs([1, 0, 0, 0, 0, 0, 0, 0])
    t = contrast_table(runs, [spec("c", "c40_13")], n_resamples=500).iloc[0]
    assert not t.loso and not t.gate_loso and is_false(t.claim_passes)
    assert t.effect == pytest.approx(1 / 8)


def test_continuous_endpoint(make_runs):
    runs = make_runs([1] * 8)
    t = contrast_table(runs, [spec("c", "c40_13", endpoint="first_contact_pitch_rad",
                                   status="descriptive")], n_resamples=500).iloc[0]
    assert not t.binary and t.k_a is pd.NA
    assert t.effect == pytest.approx(0.4)
    assert t.p_raw == 2 / 256


def test_unequal_pairs_per_session_session_equal(make_runs):
    runs = make_runs([1] * 4)
    # drop pairs 2 and 3 of session 1 (both arms): session 1 has R = 1
    runs = runs[~((runs["session"] == 1) & (runs["pair"] > 1))]
    runs.loc[(runs["session"] == 2) & (runs["arm"] == "darts"), "post_touchdown_ok"] = False
    t = contrast_table(runs, [spec("c", "c40_13", gates={})], n_resamples=500).iloc[0]
    assert t.effect == pytest.approx((1 + 0 + 1 + 1) / 4)          # session-equal
    assert t.mean_a - t.mean_b == pytest.approx(7 / 10)            # pooled differs
    assert t.gates_pass and t.claim_passes == (t.p_holm < 0.05)


def test_missing_arm_is_an_error(make_runs):
    runs = make_runs([1] * 8)
    runs = runs.drop(index=runs.index[(runs["session"] == 4) & (runs["pair"] == 2)
                                      & (runs["arm"] == "dart")])
    with pytest.raises(ValueError, match=r"incomplete pairs: arm 'dart' missing in "
                                         r"\(session, pair\) \[\(4, 2\)\]"):
        contrast_table(runs, [spec("c", "c40_13")])


def test_duplicate_run_is_an_error(make_runs):
    runs = make_runs([1] * 8)
    runs = pd.concat([runs, runs.iloc[[0]]])
    with pytest.raises(ValueError, match="duplicated runs"):
        contrast_table(runs, [spec("c", "c40_13")])


@pytest.mark.parametrize("change, msg", [
    ({"gates": {"speed_tol": 0.1}}, "unknown gate"),
    ({"status": "exploratory"}, "status must be one of"),
    ({"alternative": "up"}, "alternative must be one of"),
    ({"arm_b": "darts"}, "both"),
    ({"endpoint": "nope"}, "not a run-table column"),
    ({"condition": "c99"}, "no runs of arm"),
    ({"familly": "x"}, "unknown field"),
    ({"gates": {"timebase": "yes"}}, "true or false"),
])
def test_bad_specs(make_runs, change, msg):
    runs = make_runs([1] * 3)
    with pytest.raises(ValueError, match=msg):
        contrast_table(runs, [{**spec("c", "c40_13"), **change}])


def test_spec_list_errors(make_runs):
    runs = make_runs([1] * 3)
    with pytest.raises(ValueError, match="duplicate contrast id"):
        contrast_table(runs, [spec("c", "c40_13"), spec("c", "c40_13")])
    with pytest.raises(ValueError, match="no contrast specs"):
        contrast_table(runs, [])
    bad = spec("c", "c40_13")
    del bad["family"]
    with pytest.raises(ValueError, match=r"missing field\(s\) \['family'\]"):
        contrast_table(runs, [bad])


def test_single_session_left_has_no_inference(make_runs):
    runs = make_runs([1] * 2)
    runs.loc[(runs["session"] == 2) & (runs["arm"] == "dart"), "timebase_ok"] = False
    t = contrast_table(runs, [spec("c", "c40_13"), spec("d", "c40_13")],
                       n_resamples=200).set_index("id")
    assert np.isnan(t.loc["c", "p_raw"]) and np.isnan(t.loc["c", "p_holm"])
    assert "fewer than 2 sessions" in t.loc["c", "note"]
    assert is_false(t.loc["c", "claim_passes"])


# ------------------------------------------------------------------ ladders
def ladder_runs(diffs_by_condition, seed=0):
    rng = np.random.default_rng(seed)
    rows = []
    for cond, diffs in diffs_by_condition.items():
        for i, d in enumerate(diffs):
            base = rng.normal(-10, 3)
            for arm, y in (("preset", base + d), ("neutral", base)):
                rows.append({"condition": cond, "session": i % 3 + 1, "pair": i // 3 + 1,
                             "arm": arm, "first_contact_pitch_deg": y, "timebase_ok": True})
    return pd.DataFrame(rows)


def test_ladder_table():
    rng = np.random.default_rng(1)
    diffs = {"v10": rng.normal(13, 2, 30), "v115": rng.normal(-1.3, 2, 30),
             "v13": rng.normal(13, 2, 30)}
    runs = ladder_runs(diffs)
    specs = [{"id": f"ladder_{c}", "family": "ladder", "condition": c, "arm_a": "preset",
              "arm_b": "neutral", "endpoint": "first_contact_pitch_deg",
              "alternative": "greater"} for c in diffs]
    t = ladder_table(runs, specs, n_resamples=2000).set_index("id")
    col = "first_contact_pitch_deg"
    for c in diffs:
        r = t.loc[f"ladder_{c}"]
        sub = runs[runs["condition"] == c]
        dd = (sub.loc[sub["arm"] == "preset", col].to_numpy()
              - sub.loc[sub["arm"] == "neutral", col].to_numpy())
        assert r.median_diff == pytest.approx(np.median(dd))
        assert r.ci_low <= r.median_diff <= r.ci_high
        assert r.p_wilcoxon == pytest.approx(
            stats.wilcoxon(dd, alternative="greater", method="exact").pvalue)
        k = int(np.sum(dd > 0))
        assert r.p_sign == pytest.approx(stats.binomtest(k, 30, 0.5, alternative="greater").pvalue)
    from statsmodels.stats.multitest import multipletests
    np.testing.assert_allclose(t["p_wilcoxon_holm"],
                               multipletests(t["p_wilcoxon"], method="holm")[1])
    np.testing.assert_allclose(t["p_sign_holm"], multipletests(t["p_sign"], method="holm")[1])


def test_ladder_missing_values():
    runs = ladder_runs({"v10": np.arange(1.0, 13.0)})
    runs.loc[0, "first_contact_pitch_deg"] = np.nan
    s = {"id": "l", "family": "f", "condition": "v10", "arm_a": "preset", "arm_b": "neutral",
         "endpoint": "first_contact_pitch_deg", "alternative": "greater"}
    with pytest.raises(ValueError, match="missing \\(NaN\\)"):
        ladder_table(runs, [s])
    t = ladder_table(runs, [{**s, "on_missing": "drop_pair"}], n_resamples=200).iloc[0]
    assert (t.n_pairs, t.n_missing_pairs_dropped) == (11, 1)


def test_missing_flag_is_an_error_not_false(make_runs):
    runs = make_runs([1] * 3)
    runs["timebase_ok"] = runs["timebase_ok"].astype(object)
    runs.loc[2, "timebase_ok"] = None
    with pytest.raises(ValueError, match="'timebase_ok' is missing"):
        contrast_table(runs, [spec("c", "c40_13")])
    runs = make_runs([1] * 3).drop(columns="window_complete")
    with pytest.raises(ValueError, match="missing column 'window_complete'"):
        contrast_table(runs, [spec("c", "c40_13")])


# ------------------------------------------------------------------ weighted contrasts
def factorial_runs(preset_only_k, speed_joint=0.0):
    """35°/16 factorial: joint 24/24, dart 0/24, neutral 0/24, preset_only k per session."""
    rows = []
    for s, k in enumerate(preset_only_k, start=1):
        for p in range(1, 4):
            for arm, ok in (("joint", True), ("preset_only", p <= k), ("dart", False),
                            ("neutral", False)):
                rows.append({"condition": "c35_16", "session": s, "pair": p, "arm": arm,
                             "post_touchdown_ok": ok, "timebase_ok": True, "complete": True,
                             "window_complete": True, "wheel_over_221_2": False,
                             "entry_speed_mps": 16.0 + (speed_joint if arm == "joint" else 0)})
    return pd.DataFrame(rows)


def test_interaction_contrast_with_weights():
    k = [2, 2, 2, 2, 2, 2, 1, 1]                     # 14/24 preset-only successes
    runs = factorial_runs(k)
    s = {"id": "interaction", "family": "factorial", "status": "confirmatory",
         "condition": "c35_16", "endpoint": "post_touchdown_ok", "alternative": "two-sided",
         "weights": {"joint": 1, "preset_only": -1, "dart": -1, "neutral": 1},
         "gates": {"speed_match_tol_mps": 0.1, "loso": True}}
    r = contrast_table(runs, [s], n_resamples=1000).iloc[0]
    assert r.effect == pytest.approx(10 / 24)        # paper: +0.417
    per_session = [(3 - x) / 3 for x in k]
    assert list(r.session_effects) == pytest.approx(per_session)
    from analysis.stats import sign_flip_test
    assert r.p_raw == sign_flip_test(per_session)
    assert r.k_by_arm == [24, 14, 0, 0] and r.arm_a is None and r.k_a is pd.NA
    assert r.gate_speed_match and r.claim_passes
    bad = contrast_table(factorial_runs(k, speed_joint=0.3), [s], n_resamples=200).iloc[0]
    assert bad.speed_diff_mps == pytest.approx(0.3) and not bad.gate_speed_match


def test_weighted_spec_errors():
    runs = factorial_runs([1] * 3)
    base = {"id": "i", "family": "f", "status": "descriptive", "condition": "c35_16",
            "endpoint": "post_touchdown_ok", "alternative": "two-sided"}
    with pytest.raises(ValueError, match="sum to zero"):
        contrast_table(runs, [{**base, "weights": {"joint": 1, "dart": -0.5}}])
    with pytest.raises(ValueError, match="not both"):
        contrast_table(runs, [{**base, "weights": {"joint": 1, "dart": -1},
                               "arm_a": "joint", "arm_b": "dart"}])
    with pytest.raises(ValueError, match="nonzero number"):
        contrast_table(runs, [{**base, "weights": {"joint": 1, "dart": -1, "neutral": 0}}])
    with pytest.raises(ValueError, match="arm 'neutral' missing"):
        contrast_table(runs[~((runs["arm"] == "neutral") & (runs["session"] == 2))],
                       [{**base, "weights": {"joint": 1, "dart": -1, "neutral": 0.5,
                                             "preset_only": -0.5}}])


def test_effects_table_roundtrips_through_parquet(boundary, tmp_path):
    runs, specs = boundary
    specs[1]["endpoint"] = "first_contact_pitch_rad"
    t = contrast_table(runs, specs, n_resamples=200)
    assert str(t["k_a"].dtype) == "Int64" and str(t["claim_passes"].dtype) == "boolean"
    t.to_parquet(tmp_path / "effects.parquet")
    back = pd.read_parquet(tmp_path / "effects.parquet")
    assert back["k_a"].tolist()[0] == 24 and back["k_a"].isna().tolist()[1]
    assert list(back["session_effects"].iat[0]) == [1.0] * 8
    assert back["claim_passes"].iat[0] and back["claim_passes"].isna().iat[1]
