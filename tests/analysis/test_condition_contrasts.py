"""Condition-weighted rows of analysis.contrasts.contrast_table (docs/statistics.md,
contrasts across conditions; docs/interfaces.md, contrast spec): values against the
per-condition rows and scipy, Holm within the family, gates over every condition, validation
messages naming the field."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from analysis.contrasts import contrast_table
from analysis.stats import holm

MU = {"v10": 13.2, "v11": 2.85, "v11_5": -1.35, "v12": -3.0, "v13": 13.25}
GLOBAL = {"v11_5": 0.5, "v12": 0.5, "v10": -0.5, "v13": -0.5}
LOCAL = {"v12": 1, "v11_5": -1}
GATES = {"speed_match_tol_mps": 0.1, "timebase": True, "loso": True,
         "hard_limit_221_2": True, "complete_window": True}


def ladder_runs(sessions=10, pairs=3, seed=0):
    rng = np.random.default_rng(seed)
    rows = []
    for c, m in MU.items():
        for s in range(1, sessions + 1):
            shift = rng.normal(0, 1.0)
            for p in range(1, pairs + 1):
                effect, speed = m + shift + rng.normal(0, 1.0), 11.0 + rng.normal(0, 0.02)
                for arm, y in (("preset", effect), ("natural", 0.0)):
                    rows.append({"condition": c, "session": s, "pair": p, "arm": arm,
                                 "first_contact_pitch_rad": y, "entry_speed_mps": speed,
                                 "timebase_ok": True, "complete": True,
                                 "window_complete": True, "wheel_over_221_2": False})
    return pd.DataFrame(rows)


def spec(cid, conditions, **extra):
    return {"id": cid, "family": "valley", "status": "confirmatory", "conditions": conditions,
            "arm_a": "preset", "arm_b": "natural", "endpoint": "first_contact_pitch_rad",
            "alternative": "less", "gates": GATES, **extra}


def per_speed(c):
    return {"id": f"at_{c}", "family": "per_speed", "status": "descriptive", "condition": c,
            "arm_a": "preset", "arm_b": "natural", "endpoint": "first_contact_pitch_rad",
            "alternative": "two-sided", "gates": GATES}


def test_row_against_per_condition_rows_and_scipy():
    runs = ladder_runs()
    table = contrast_table(runs, [spec("g", GLOBAL), spec("l", LOCAL),
                                  *(per_speed(c) for c in MU)], n_resamples=500, seed=3)
    rows = table.set_index("id")
    g = rows.loc["g"]
    at = {c: rows.loc[f"at_{c}"] for c in MU}
    assert g["effect"] == pytest.approx(sum(w * at[c]["effect"] for c, w in GLOBAL.items()),
                                        abs=1e-12)
    assert g["condition_effects"] == pytest.approx([at[c]["effect"] for c in GLOBAL])
    tuples = sum(w * np.array(at[c]["session_effects"]) for c, w in GLOBAL.items())
    assert g["session_effects"] == pytest.approx(tuples.tolist())
    ref = stats.wilcoxon(tuples, alternative="less", method="exact").pvalue
    assert g["p_raw"] == pytest.approx(ref, rel=1e-12)
    raw = rows.loc[["g", "l"], "p_raw"].to_numpy(dtype=float)
    assert rows.loc[["g", "l"], "p_holm"].tolist() == pytest.approx(holm(raw).tolist())
    assert g["ci_low"] < g["effect"] < g["ci_high"]
    assert g["condition"] is None or pd.isna(g["condition"])
    assert g["conditions"] == list(GLOBAL) and g["condition_weights"] == list(GLOBAL.values())
    assert g["test"] == "wilcoxon-session-tuples" and at["v10"]["test"] == "sign-flip"
    assert g["n_pairs"] == 120 and g["n_sessions"] == 10
    assert bool(g["claim_passes"]) and bool(g["gates_pass"])


def test_speed_mismatch_in_one_condition_fails_the_gate():
    runs = ladder_runs()
    hit = (runs["condition"] == "v13") & (runs["arm"] == "preset")
    runs.loc[hit, "entry_speed_mps"] += 0.3
    row = contrast_table(runs, [spec("g", GLOBAL)], n_resamples=100).iloc[0]
    assert row["speed_diff_mps"] == pytest.approx(0.3, abs=0.01)
    assert not row["gate_speed_match"] and not row["claim_passes"]
    # the local contrast does not involve v13
    row = contrast_table(runs, [spec("l", LOCAL)], n_resamples=100).iloc[0]
    assert row["gate_speed_match"]


def test_timebase_exclusions_are_counted_over_conditions():
    runs = ladder_runs()
    bad = ((runs["condition"] == "v10") & (runs["session"] == 2) & (runs["pair"] == 1)
           & (runs["arm"] == "preset")) | ((runs["condition"] == "v12")
                                           & (runs["session"] == 5) & (runs["arm"] == "natural"))
    runs.loc[bad, "timebase_ok"] = False
    row = contrast_table(runs, [spec("g", GLOBAL)], n_resamples=100).iloc[0]
    assert row["n_timebase_excluded_runs"] == 4 and row["n_timebase_excluded_pairs"] == 4
    assert row["n_pairs"] == 116 and not row["gate_timebase"]
    # session 5 of v12 lost every pair: its tuple has no partner and leaves the test
    assert row["n_sessions"] == 9 and "3 session(s) without a partner" in row["note"]


def test_too_few_sessions_give_no_inference_and_count_as_p_one():
    runs = ladder_runs(sessions=2)
    runs = runs[~((runs["condition"] == "v12") & (runs["session"] == 2))]
    table = contrast_table(runs, [spec("g", GLOBAL), spec("l", LOCAL)], n_resamples=50)
    assert table["p_raw"].isna().all() and table["p_holm"].isna().all()
    assert "fewer than 2 sessions" in table.iloc[0]["note"]
    assert not table["claim_passes"].any()


def test_not_run_row_of_a_condition_contrast():
    table = contrast_table(ladder_runs(sessions=2), [spec("g", GLOBAL), spec("l", LOCAL)],
                           n_resamples=50, not_run={"g": "no point"})
    row = table.set_index("id").loc["g"]
    assert row["note"] == "not run: no point" and row["conditions"] == list(GLOBAL)
    assert row["test"] == "wilcoxon-session-tuples" and pd.isna(row["p_holm"])


@pytest.mark.parametrize(("change", "match"), [
    ({"conditions": {"v12": 1, "v11_5": -0.5}}, "conditions: weights must sum to zero"),
    ({"conditions": {"v12": 1}}, "conditions: weights must map at least two conditions"),
    ({"weights": {"preset": 1, "natural": -1}}, r"unknown field\(s\) \['weights'\]"),
    ({"condition": "v12"}, r"unknown field\(s\) \['condition'\]"),
    ({"arm_b": "preset"}, "arm_a and arm_b are both"),
    ({"alternative": "smaller"}, "alternative must be one of"),
    ({"gates": {"loso": 1}}, "gates.loso must be true or false"),
])
def test_bad_specs_name_the_field(change, match):
    with pytest.raises(ValueError, match=match):
        contrast_table(ladder_runs(sessions=2), [spec("g", GLOBAL) | change])


def test_a_condition_without_runs_is_an_error():
    runs = ladder_runs(sessions=2)
    with pytest.raises(ValueError, match="no runs of arm 'preset' in condition 'v14'"):
        contrast_table(runs, [spec("g", {"v14": 1, "v12": -1})])
