"""The contrast table: one row per prespecified contrast (SPEC §9; paper Sec. IV-V).

Per row: k/n per arm with Wilson 95 % intervals (binary endpoints), arm means, the
session-equal effect with its two-level cluster-bootstrap interval, raw and Holm p (exact
sign-flip; Holm within the claim family), LOSO, every gate and ``claim_passes``. Every
value is a column of an effects Parquet row (``analysis.contrasts.contrast_table``).
"""

import pandas as pd

from pipeline.report.document import cell

GATES = ("gate_speed_match", "gate_timebase", "gate_loso", "gate_complete_window",
         "gate_hard_limit_125_7", "gate_hard_limit_200", "gate_hard_limit_221_2")


def flag(value) -> str:
    """A gate or verdict cell: pass / fail, "n/a" where the spec does not apply it."""
    if value is None or value is pd.NA or (isinstance(value, float) and pd.isna(value)):
        return "n/a"
    return "pass" if bool(value) else "fail"


def fraction(k, n) -> str:
    """``k/n`` for a binary endpoint, empty otherwise."""
    return "" if k is pd.NA or n is pd.NA or pd.isna(k) or pd.isna(n) else f"{int(k)}/{int(n)}"


def interval(low, high) -> str:
    """``[low, high]`` to 4 significant digits, empty when missing."""
    return "" if pd.isna(low) or pd.isna(high) else f"[{cell(float(low))}, {cell(float(high))}]"


def contrast_rows(effects: pd.DataFrame) -> pd.DataFrame:
    """The report view of every effects row (profile order), one row per contrast."""
    rows = []
    for r in effects.to_dict("records"):
        rows.append({
            "study": r["study"], "id": r["id"], "family": r["family"], "status": r["status"],
            "condition": r["condition"], "arm A": r["arm_a"], "arm B": r["arm_b"],
            "endpoint": r["endpoint"], "alternative": r["alternative"],
            "k/n A": fraction(r["k_a"], r["n_a"]),
            "Wilson A": interval(r["wilson_a_low"], r["wilson_a_high"]),
            "k/n B": fraction(r["k_b"], r["n_b"]),
            "Wilson B": interval(r["wilson_b_low"], r["wilson_b_high"]),
            "mean A": r["mean_a"], "mean B": r["mean_b"],
            "S": r["n_sessions"], "pairs": r["n_pairs"],
            "effect (A-B)": r["effect"], "cluster CI": interval(r["ci_low"], r["ci_high"]),
            "p raw": r["p_raw"], "p Holm": r["p_holm"], "LOSO": flag(r["loso"]),
            **{g.removeprefix("gate_"): flag(r.get(g)) for g in GATES},
            "gates": flag(r["gates_pass"]), "claim": flag(r["claim_passes"]),
            "note": r.get("note") or "",
        })
    return pd.DataFrame(rows)
