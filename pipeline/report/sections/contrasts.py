"""The contrast table: one row per prespecified contrast (paper Sec. IV-V;
docs/statistics.md).

Per row: the contrast (arm A - arm B, the weighted sum of a ``weights`` contrast, the
condition-weighted sum of arm-difference effects of a ``conditions`` contrast, or the
term-weighted sum of per-study arm-difference effects of a cross-study contrast), k/n per
arm (binary endpoints at one condition), for two-arm contrasts at one condition Wilson
95 % intervals and arm means, the effect with its two-level cluster-bootstrap interval,
the test (exact sign-flip at one condition, exact Wilcoxon over session tuples across
conditions or studies), raw and Holm p (Holm within the claim family), LOSO, every gate
and ``claim_passes``. Every value is a column of an effects Parquet row
(``analysis.contrasts.contrast_table``, ``cross_study_table``).
"""

import pandas as pd

from pipeline.report.render.document import cell

GATES = ("gate_speed_match", "gate_timebase", "gate_loso", "gate_complete_window",
         "gate_hard_limit_125_7", "gate_hard_limit_200", "gate_hard_limit_221_2")


def flag(value) -> str:
    """A gate or verdict cell: pass / fail, "n/a" where the spec does not apply it."""
    if value is None or value is pd.NA or (isinstance(value, float) and pd.isna(value)):
        return "n/a"
    return "pass" if bool(value) else "fail"


def interval(low, high) -> str:
    """``[low, high]`` to 4 significant digits, empty when missing."""
    return "" if pd.isna(low) or pd.isna(high) else f"[{cell(float(low))}, {cell(float(high))}]"


def formula(arms, weights) -> str:
    """A contrast as text, arms in spec order: ``joint - preset - dart + neutral`` for the
    weights {joint: 1, preset: -1, dart: -1, neutral: 1}, ``dart_s - dart`` for two arms;
    a weight other than +-1 is written ``0.5*arm``."""
    text = ""
    for arm, weight in zip(arms, weights, strict=True):
        term = arm if abs(weight) == 1 else f"{abs(weight):g}*{arm}"
        if not text:
            text = f"-{term}" if weight < 0 else term
        else:
            text += f" {'-' if weight < 0 else '+'} {term}"
    return text


def _terms(r: dict) -> list[str]:
    """``study/condition`` of every term of a cross-study row (empty for other rows)."""
    return [f"{s}/{c}" for s, c in zip(r["term_studies"], r["conditions"], strict=True)]


def contrast_text(r: dict) -> str:
    """The contrast of an effects row as text. One condition: :func:`formula` of its arms.
    Condition-weighted (``conditions``): the condition weights applied to the arm
    difference, e.g. ``0.5*[a35_v11_5] + 0.5*[a35_v12] - 0.5*[a35_v10] - 0.5*[a35_v13]
    of (preset - natural)``, where [c] is the effect of the arm difference at c.
    Cross-study (``term_studies``): the term weights applied to each term's arm
    difference, e.g. ``[stroke_r20_20_13/a20_v13: preset - natural] -
    [ends_20_13/a20_v13: preset_both - natural]``."""
    if len(r["term_studies"]):
        bracketed = [f"[{t}: {a} - {b}]" for t, a, b in zip(
            _terms(r), r["term_arms_a"], r["term_arms_b"], strict=True)]
        return formula(bracketed, list(r["condition_weights"]))
    arms = formula(r["arms"], r["weights"])
    if not len(r["conditions"]):
        return arms
    bracketed = [f"[{c}]" for c in r["conditions"]]
    return f"{formula(bracketed, list(r['condition_weights']))} of ({arms})"


def condition_text(r: dict) -> str:
    """The condition of a row; the conditions, joined by ", ", of a condition-weighted row;
    the terms' ``study/condition`` of a cross-study row."""
    if len(r["term_studies"]):
        return ", ".join(_terms(r))
    return ", ".join(r["conditions"]) if len(r["conditions"]) else r["condition"]


def arm_counts(r: dict) -> str:
    """k/n per arm of a binary effects row (``k_by_arm`` over the ``n_pairs`` pairs of the
    analysis set), e.g. ``joint 24/24, preset 14/24``; empty for a continuous endpoint, a
    row without pairs and a condition-weighted row (no ``k_by_arm``: its per-condition
    rows give k/n)."""
    if not r["binary"] or not r["n_pairs"] or not len(r["k_by_arm"]):
        return ""
    return ", ".join(f"{arm} {int(k)}/{int(r['n_pairs'])}"
                     for arm, k in zip(r["arms"], r["k_by_arm"], strict=True))


def contrast_rows(effects: pd.DataFrame) -> pd.DataFrame:
    """The report view of every effects row (profile order), one row per contrast.

    Wilson and mean columns are those of arm A and arm B of a two-arm contrast at one
    condition (empty for a ``weights`` contrast, whose k/n per arm is in the ``k/n``
    column, and for a condition-weighted one, whose per-condition rows give them)."""
    rows = []
    for r in effects.to_dict("records"):
        rows.append({
            "study": r["study"], "id": r["id"], "family": r["family"], "status": r["status"],
            "condition": condition_text(r), "contrast": contrast_text(r),
            "endpoint": r["endpoint"], "alternative": r["alternative"],
            "k/n": arm_counts(r),
            "Wilson A": interval(r["wilson_a_low"], r["wilson_a_high"]),
            "Wilson B": interval(r["wilson_b_low"], r["wilson_b_high"]),
            "mean A": r["mean_a"], "mean B": r["mean_b"],
            "S": r["n_sessions"], "pairs": r["n_pairs"],
            "effect": r["effect"], "cluster CI": interval(r["ci_low"], r["ci_high"]),
            "test": r["test"], "p raw": r["p_raw"], "p Holm": r["p_holm"],
            "LOSO": flag(r["loso"]),
            **{g.removeprefix("gate_"): flag(r.get(g)) for g in GATES},
            "gates": flag(r["gates_pass"]), "claim": flag(r["claim_passes"]),
            "note": r.get("note") or "",
        })
    return pd.DataFrame(rows)
