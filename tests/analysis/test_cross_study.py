"""Cross-study rows of analysis.contrasts.cross_study_table (docs/statistics.md, contrasts across
conditions and studies; docs/interfaces.md, contrast spec): values against an independent
computation from the run tables and scipy's exact Wilcoxon, the bootstrap reproducible from its
seed, the same row as a condition-weighted contrast of the same data, unequal S, gates per term,
validation messages naming the field."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from analysis.across import contrast_bootstrap
from analysis.contrasts import EFFECTS_COLUMNS, contrast_table, cross_study_table
from analysis.stats import holm

GATES = {"speed_match_tol_mps": 0.1, "timebase": True, "loso": True,
         "hard_limit_221_2": True, "complete_window": True}
# study -> (arm A, arm B, true gain, session sd, pairs per session): the nominal study
# names its preset arm differently, as ends_20_13 does
STUDIES = {"r10": ("preset", "natural", 2.5, 0.6, 3),
           "r15": ("preset_both", "natural", 3.3, 0.3, 2),
           "r20": ("preset", "natural", 4.0, 0.9, 3)}


def study_runs(study, sessions=10, seed=0):
    """A run table of one study: condition a20_v13, per pair arm A's takeoff pitch the
    gain plus session and pair noise, arm B's 0."""
    arm_a, arm_b, gain, tau, pairs = STUDIES[study]
    rng = np.random.default_rng([seed, sorted(STUDIES).index(study)])
    rows = []
    for s in range(1, sessions + 1):
        shift = rng.normal(0, tau)
        for p in range(1, pairs + 1):
            y, v = gain + shift + rng.normal(0, 0.5), 13.0 + rng.normal(0, 0.02)
            for arm, value in ((arm_a, y), (arm_b, 0.0)):
                rows.append({"condition": "a20_v13", "session": s, "pair": p, "arm": arm,
                             "takeoff_pitch_rad": value, "entry_speed_mps": v,
                             "timebase_ok": True, "complete": True, "window_complete": True,
                             "wheel_over_221_2": False})
    return pd.DataFrame(rows)


def term(study, weight):
    arm_a, arm_b = STUDIES[study][:2]
    return {"study": study, "condition": "a20_v13", "arm_a": arm_a, "arm_b": arm_b,
            "weight": weight}


def spec(cid, terms, **extra):
    return {"id": cid, "family": "monotonic", "status": "confirmatory", "terms": terms,
            "endpoint": "takeoff_pitch_rad", "alternative": "greater", "gates": GATES,
            **extra}


UP = [term("r15", 1), term("r10", -1)]
TOP = [term("r20", 1), term("r15", -1)]


def runs_by_study(**sessions):
    return {s: study_runs(s, sessions.get(s, 10)) for s in STUDIES}


def session_means(runs, study):
    """d̄_s of a study's arm A − arm B, by an independent groupby (sorted sessions)."""
    arm_a, arm_b = STUDIES[study][:2]
    wide = runs.pivot_table(index=["session", "pair"], columns="arm",
                            values="takeoff_pitch_rad")
    return (wide[arm_a] - wide[arm_b]).groupby(level="session").mean()


def test_row_against_an_independent_computation_and_scipy():
    runs = runs_by_study()
    table = cross_study_table(runs, [spec("up", UP), spec("top", TOP)], n_resamples=500,
                              seed=3).set_index("id")
    for cid, terms in (("up", UP), ("top", TOP)):
        row = table.loc[cid]
        means = {t["study"]: session_means(runs[t["study"]], t["study"]) for t in terms}
        tuples = sum(t["weight"] * means[t["study"]].to_numpy() for t in terms)
        assert row["effect"] == pytest.approx(sum(t["weight"] * means[t["study"]].mean()
                                                  for t in terms), abs=1e-12)
        assert row["condition_effects"] == pytest.approx([means[t["study"]].mean()
                                                          for t in terms])
        assert row["session_effects"] == pytest.approx(tuples.tolist())
        ref = stats.wilcoxon(tuples, alternative="greater", method="exact").pvalue
        assert row["p_raw"] == pytest.approx(ref, rel=1e-12)
        assert row["n_sessions"] == 10 and row["test"] == "wilcoxon-session-tuples"
        assert row["ci_low"] < row["effect"] < row["ci_high"]
    raw = table.loc[["up", "top"], "p_raw"].to_numpy(dtype=float)
    assert table.loc[["up", "top"], "p_holm"].tolist() == pytest.approx(holm(raw).tolist())
    up = table.loc["up"]
    assert up["condition"] is None and up["arm_a"] is None and list(up["arms"]) == []
    assert list(up["term_studies"]) == ["r15", "r10"]
    assert list(up["term_arms_a"]) == ["preset_both", "preset"]
    assert list(up["term_arms_b"]) == ["natural", "natural"]
    assert list(up["conditions"]) == ["a20_v13"] * 2
    assert list(up["condition_weights"]) == [1.0, -1.0]
    assert up["n_pairs"] == 50 and bool(up["gates_pass"])


def test_the_bootstrap_is_reproducible_from_the_seed():
    """The interval is the per-term two-level bootstrap of analysis.across with term t
    drawing from child t of SeedSequence(seed): the same seed gives the same replicates
    (hence the same interval) on samples built independently here; another seed another."""
    runs = runs_by_study()
    first = cross_study_table(runs, [spec("up", UP)], n_resamples=400, seed=7).iloc[0]
    again = cross_study_table(runs, [spec("up", UP)], n_resamples=400, seed=7).iloc[0]
    other = cross_study_table(runs, [spec("up", UP)], n_resamples=400, seed=8).iloc[0]
    assert (first["ci_low"], first["ci_high"]) == (again["ci_low"], again["ci_high"])
    assert (first["ci_low"], first["ci_high"]) != (other["ci_low"], other["ci_high"])
    samples = {}
    for t in UP:
        frame = runs[t["study"]].sort_values(["session", "pair"])
        a = frame[frame["arm"] == t["arm_a"]]["takeoff_pitch_rad"].to_numpy()
        b = frame[frame["arm"] == t["arm_b"]]["takeoff_pitch_rad"].to_numpy()
        sessions = frame[frame["arm"] == t["arm_a"]]["session"].to_numpy()
        samples[f"{t['study']}/a20_v13"] = (a - b, sessions)
    boot = contrast_bootstrap(samples, {f"{t['study']}/a20_v13": t["weight"] for t in UP},
                              n_resamples=400, seed=7)
    assert (boot.low, boot.high) == (first["ci_low"], first["ci_high"])


def test_it_is_the_condition_weighted_row_of_the_same_data():
    """Two studies' tables stacked as two conditions of one study give the same effect,
    tuples, p and interval: the statistics do not depend on where the sessions come from."""
    runs = runs_by_study()
    cross = cross_study_table(runs, [spec("x", [term("r20", 1), term("r10", -1)])],
                              n_resamples=300, seed=5).iloc[0]
    stacked = pd.concat([runs["r20"].assign(condition="c20"),
                         runs["r10"].assign(condition="c10")], ignore_index=True)
    across = contrast_table(stacked, [{
        "id": "x", "family": "monotonic", "status": "confirmatory",
        "conditions": {"c20": 1, "c10": -1}, "arm_a": "preset", "arm_b": "natural",
        "endpoint": "takeoff_pitch_rad", "alternative": "greater", "gates": GATES}],
        n_resamples=300, seed=5).iloc[0]
    for column in ("effect", "p_raw", "ci_low", "ci_high", "n_sessions", "n_pairs",
                   "speed_diff_mps", "loso"):
        assert cross[column] == across[column], column
    assert list(cross["session_effects"]) == list(across["session_effects"])
    assert list(cross.index) == list(EFFECTS_COLUMNS) == list(across.index)


def test_unequal_sessions_leave_the_extra_ones_out_of_the_test_only():
    """r20 with 12 sessions, r15 with 10: 10 tuples, 2 sessions counted as without a
    partner; the estimate still uses all 12 sessions of r20."""
    runs = runs_by_study(r20=12)
    row = cross_study_table(runs, [spec("top", TOP)], n_resamples=100).iloc[0]
    assert row["n_sessions"] == 10 and list(row["sessions"]) == [str(j) for j in range(1, 11)]
    assert "2 session(s) without a partner in every term" in row["note"]
    assert row["condition_effects"][0] == pytest.approx(session_means(runs["r20"], "r20").mean())


def test_a_speed_mismatch_in_one_term_fails_the_gate():
    runs = runs_by_study()
    hit = runs["r10"]["arm"] == "preset"
    runs["r10"].loc[hit, "entry_speed_mps"] += 0.3
    table = cross_study_table(runs, [spec("up", UP), spec("top", TOP)],
                              n_resamples=100).set_index("id")
    assert table.loc["up", "speed_diff_mps"] == pytest.approx(0.3, abs=0.01)
    assert not table.loc["up", "gate_speed_match"] and not table.loc["up", "claim_passes"]
    assert table.loc["top", "gate_speed_match"]            # r10 is not a term of top


@pytest.mark.parametrize(("change", "match"), [
    ({"terms": [term("r15", 1), term("r15", -1)]}, r"\(study, condition\) \['r15/a20_v13'\]"),
    ({"terms": [{**term("r15", 1), "study": "r10"}, term("r10", -1)]},
     "more than once"),
    ({"terms": [term("r15", 1), {**term("r15", -1), "condition": "a20_v14"}]},
     "span at least two studies"),
    ({"terms": [term("r15", 1), term("r10", -0.5)]}, "terms: weights must sum to zero"),
    ({"terms": [term("r15", 1)]}, "terms: weights must map at least two terms"),
    ({"terms": [{**term("r15", 1), "arm_b": "preset_both"}, term("r10", -1)]},
     r"terms\[0\]: arm_a and arm_b are both"),
    ({"terms": [{**term("r15", 1), "endpoint": "x"}, term("r10", -1)]},
     r"terms\[0\] must have exactly the fields"),
    ({"terms": {"r15": 1, "r10": -1}}, "terms must be a list of mappings"),
    ({"condition": "a20_v13"}, r"unknown field\(s\) \['condition'\]"),
    ({"alternative": "bigger"}, "alternative must be one of"),
])
def test_bad_specs_name_the_field(change, match):
    with pytest.raises(ValueError, match=match):
        cross_study_table(runs_by_study(), [spec("up", UP) | change], n_resamples=10)


def test_missing_run_tables_and_arms_name_the_study():
    runs = runs_by_study()
    with pytest.raises(ValueError, match=r"no run table for study/studies \['r10'\]"):
        cross_study_table({"r15": runs["r15"]}, [spec("up", UP)], n_resamples=10)
    bad = [term("r15", 1), {**term("r10", -1), "arm_a": "preset_both"}]
    with pytest.raises(ValueError, match=r"no runs of arm 'preset_both'.*\(study 'r10'\)"):
        cross_study_table(runs, [spec("up", bad)], n_resamples=10)


def test_a_study_table_refuses_a_cross_study_spec():
    with pytest.raises(ValueError, match="needs the run tables of its studies"):
        contrast_table(study_runs("r10"), [spec("up", UP)], n_resamples=10)
