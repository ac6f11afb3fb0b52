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

import math

import pandas as pd

from pipeline.report.render.document import Badge, cell

GATES = ("gate_speed_match", "gate_timebase", "gate_loso", "gate_complete_window",
         "gate_hard_limit_125_7", "gate_hard_limit_200", "gate_hard_limit_221_2")
GATE_MEANING = {
    "gate_speed_match": "the session-equal mean entry-speed difference of the arms exceeds "
                        "the matching tolerance",
    "gate_timebase": "a run of the contrast failed the ballistic time-base check",
    "gate_loso": "the effect is zero, or leaving one session out makes it zero or flips its "
                 "sign",
    "gate_complete_window": "an analysed run is incomplete or lacks its endpoint window",
    "gate_hard_limit_125_7": "an analysed run had a wheel beyond 125.7 rad/s",
    "gate_hard_limit_200": "an analysed run had a wheel beyond the 200 rad/s guard",
    "gate_hard_limit_221_2": "an analysed run had a wheel beyond the 221.2 rad/s hard limit",
}
"""What a failed gate means (docs/statistics.md, gates; LOSO §4): its badge's tooltip."""
NOT_RUN_NOTE = "not run: "
"""Prefix of the ``note`` of a contrast without data by design (``analysis.contrasts``)."""


def not_run(r: dict) -> bool:
    """Whether row ``r`` is a contrast without data by design (a located condition whose
    stage 1 found no point)."""
    return str(r.get("note") or "").startswith(NOT_RUN_NOTE)
PROPORTION = "proportion"
"""The display unit of an effect on a binary endpoint: a difference of proportions."""


def display_scale(endpoint: str, binary: bool = False) -> tuple[float, str]:
    """Display factor and unit of an endpoint's effect: radians in degrees (rates in
    deg/s), a binary endpoint's effect as a difference of proportions, g as g, else the
    endpoint's own unit (none shown)."""
    if binary:
        return 1.0, PROPORTION
    if endpoint.endswith("_radps"):
        return 180.0 / math.pi, "deg/s"
    if endpoint.endswith("_rad"):
        return 180.0 / math.pi, "deg"
    if endpoint.endswith("_g"):
        return 1.0, "g"
    if endpoint.endswith("_s"):
        return 1.0, "s"
    return 1.0, ""


def scaled(r: dict, key: str) -> float:
    """Column ``key`` of effects row ``r`` in display units (``display_scale``)."""
    value = r.get(key)
    if value is None or pd.isna(value):
        return math.nan
    return float(value) * display_scale(r["endpoint"], bool(r["binary"]))[0]


FLAG_TONES = {"pass": "pass", "fail": "fail", "n/a": "none"}
"""The badge tone of each ``flag`` text."""


def failed_gates(r: dict) -> list[str]:
    """The gates of row ``r`` that were applied and failed."""
    return [g for g in GATES if flag(r.get(g)) == "fail"]


def gate_badge(r: dict) -> Badge:
    """The gates of a row as one badge: pass, fail (its tooltip names every failed gate
    and what it means), n/a, or not run."""
    if not_run(r):
        return Badge("not run", "none")
    text = flag(r.get("gates_pass"))
    note = "; ".join(f"{g.removeprefix('gate_')}: {GATE_MEANING[g]}" for g in failed_gates(r))
    return Badge(text, FLAG_TONES[text], (note or "a gate failed") if text == "fail" else "")


def claim_badge(r: dict) -> Badge:
    """``claim_passes`` of a row as a badge (descriptive rows: n/a; not run)."""
    if not_run(r):
        return Badge("not run", "none")
    text = flag(r.get("claim_passes"))
    return Badge(text, FLAG_TONES[text])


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


def effect_text(r: dict) -> str:
    """The effect and its cluster interval in display units, e.g. ``+3.1 deg [+2.4,
    +3.9]``, a binary endpoint's as a difference of proportions, ``+0.42 Δp [+0.13,
    +0.71]``; empty without an effect."""
    effect = scaled(r, "effect")
    if math.isnan(effect):
        return ""
    binary = bool(r["binary"])
    unit = "Δp" if binary else display_scale(r["endpoint"])[1]
    form = "+.2f" if binary else "+.3g"
    low, high = scaled(r, "ci_low"), scaled(r, "ci_high")
    ci = "" if math.isnan(low) or math.isnan(high) else f" [{low:{form}}, {high:{form}}]"
    return f"{effect:{form}}{' ' + unit if unit else ''}{ci}"


def compact_rows(effects: pd.DataFrame) -> pd.DataFrame:
    """The columns of a contrast a reader needs (a claim family's section): id, status,
    condition, contrast, endpoint, effect [cluster CI] in display units, k/n, sessions,
    raw and Holm p, gates and claim as badges (a failed gate named in its tooltip)."""
    rows = []
    for r in effects.to_dict("records"):
        rows.append({
            "id": r["id"], "status": r["status"], "condition": condition_text(r),
            "contrast": contrast_text(r), "endpoint": r["endpoint"],
            "effect [cluster CI]": effect_text(r) or r.get("note") or "",
            "k/n": arm_counts(r), "S": r["n_sessions"], "p raw": r["p_raw"],
            "p Holm": r["p_holm"], "gates": gate_badge(r), "claim": claim_badge(r),
        })
    return pd.DataFrame(rows, columns=["id", "status", "condition", "contrast", "endpoint",
                                       "effect [cluster CI]", "k/n", "S", "p raw", "p Holm",
                                       "gates", "claim"])


def contrast_rows(effects: pd.DataFrame) -> pd.DataFrame:
    """The report view of every effects row (profile order), one row per contrast.

    Wilson and mean columns are those of arm A and arm B of a two-arm contrast at one
    condition (empty for a ``weights`` contrast, whose k/n per arm is in the ``k/n``
    column, and for a condition-weighted one, whose per-condition rows give them). Means,
    effects and intervals are in display units (``unit``: degrees for angle endpoints)."""
    rows = []
    for r in effects.to_dict("records"):
        rows.append({
            "study": r["study"], "id": r["id"], "family": r["family"], "status": r["status"],
            "condition": condition_text(r), "contrast": contrast_text(r),
            "endpoint": r["endpoint"], "alternative": r["alternative"],
            "k/n": arm_counts(r),
            "Wilson A": interval(r["wilson_a_low"], r["wilson_a_high"]),
            "Wilson B": interval(r["wilson_b_low"], r["wilson_b_high"]),
            "unit": display_scale(r["endpoint"], bool(r["binary"]))[1],
            "mean A": scaled(r, "mean_a"), "mean B": scaled(r, "mean_b"),
            "S": r["n_sessions"], "pairs": r["n_pairs"],
            "effect": scaled(r, "effect"),
            "cluster CI": interval(scaled(r, "ci_low"), scaled(r, "ci_high")),
            "test": r["test"], "p raw": r["p_raw"], "p Holm": r["p_holm"],
            "LOSO": flag(r["loso"]),
            **{g.removeprefix("gate_"): flag(r.get(g)) for g in GATES},
            "gates": flag(r["gates_pass"]), "claim": flag(r["claim_passes"]),
            "note": r.get("note") or "",
        })
    return pd.DataFrame(rows)
