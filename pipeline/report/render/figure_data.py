"""What each report figure plots, as pure functions of the Parquet tables.

- outcome rates (paper Fig. 5): success k/n per arm with the Wilson 95 % interval of the
  effects row (``analysis.stats.wilson_interval`` via ``contrast_table``);
- ladders (paper Figs. 3, 4, 6a): the session-equal effect and its cluster interval per
  condition of one (study, arm A, arm B, endpoint), against entry speed or ramp angle;
- v* (paper Sec. V-D): the speed at which the quasi-static normal-load margin of a convex
  lip, n(v) = g cos(alpha) - v^2 / R, crosses zero: v* = sqrt(g R cos(alpha));
- stroke traces (paper Fig. 6b): the first pair of a jump study whose runs all lifted off,
  and each axle's lift-off time (the sample after its last wheel contact before liftoff,
  as ``analysis.endpoints`` defines ``liftoff_window_s``).
"""

import math

import numpy as np
import pandas as pd

from pipeline.report import paper_values
from pipeline.report.sections.contrasts import display_scale, scaled

FRONT, REAR = ("fl", "fr"), ("rl", "rr")


FOREST_STATUSES = ("confirmatory", "descriptive")
FOREST_COLUMNS = ["family", "id", "status", "unit", "effect", "ci_low", "ci_high",
                  "significant", "paper_value", "paper_low", "paper_high"]


def paper_in_unit(contrast: str, endpoint: str) -> tuple[float, float, float]:
    """The paper's value, range low and range high of ``contrast`` in the display unit of
    ``endpoint`` (``paper_values``); NaN where the paper states none, or states it in
    another unit (a percent of the reference arm)."""
    paper = paper_values.paper_effect(contrast)
    if paper is None or paper.unit != paper_values.display_unit(endpoint):
        return math.nan, math.nan, math.nan
    return tuple(math.nan if v is None else float(v)
                 for v in (paper.value, paper.low, paper.high))


def forest_rows(effects: pd.DataFrame, alpha: float) -> pd.DataFrame:
    """One row per confirmatory or descriptive contrast with an effect, in profile order:
    family, id, status, display unit, effect and cluster interval in that unit,
    ``significant`` (Holm p < ``alpha``), and the paper's value or range in the same unit
    (NaN where the paper states none or states it in another unit)."""
    rows = []
    for r in effects.to_dict("records"):
        effect = scaled(r, "effect") if r["status"] in FOREST_STATUSES else math.nan
        if math.isnan(effect):
            continue
        unit = display_scale(r["endpoint"], bool(r["binary"]))[1]
        value, low, high = paper_in_unit(r["id"], r["endpoint"])
        p_holm = r.get("p_holm")
        rows.append({"family": r["family"], "id": r["id"], "status": r["status"],
                     "unit": unit, "effect": effect, "ci_low": scaled(r, "ci_low"),
                     "ci_high": scaled(r, "ci_high"),
                     "significant": bool(p_holm is not None and not pd.isna(p_holm)
                                         and p_holm < alpha),
                     "paper_value": value, "paper_low": low, "paper_high": high})
    return pd.DataFrame(rows, columns=FOREST_COLUMNS)


def outcome_rates(effects: pd.DataFrame) -> pd.DataFrame:
    """One row per arm of every two-arm binary contrast: k, n, k/n and Wilson bounds, and
    the paper's k/n of that arm where it states one (``paper_k``, ``paper_n``; NaN else)."""
    rows = []
    binary = effects[effects["binary"].astype(bool) & effects["arm_a"].notna()]
    for r in binary.to_dict("records"):
        for side in ("a", "b"):
            k, n = r[f"k_{side}"], r[f"n_{side}"]
            if pd.isna(n) or int(n) == 0:
                continue
            paper = paper_values.paper_rates(r["id"]).get(r[f"arm_{side}"])
            rows.append({"study": r["study"], "contrast": r["id"], "condition": r["condition"],
                         "endpoint": r["endpoint"], "arm": r[f"arm_{side}"], "k": int(k),
                         "n": int(n), "rate": int(k) / int(n),
                         "wilson_low": float(r[f"wilson_{side}_low"]),
                         "wilson_high": float(r[f"wilson_{side}_high"]),
                         "paper_k": paper.k if paper else math.nan,
                         "paper_n": paper.n if paper else math.nan})
    return pd.DataFrame(rows, columns=["study", "contrast", "condition", "endpoint", "arm",
                                       "k", "n", "rate", "wilson_low", "wilson_high",
                                       "paper_k", "paper_n"])


#: ladder kinds: x column, columns held fixed within a series, terrain profile kinds
LADDERS = {
    "speed": ("entry_speed_mps", ("terrain",), ("tabletop",)),
    "mechanism": ("entry_speed_mps", ("terrain",), ("kicker",)),
    "geometry": ("angle_deg", ("entry_speed_mps", "profile"), ("tabletop",)),
}


def ladder_points(effects: pd.DataFrame, conditions: pd.DataFrame, kind: str) -> pd.DataFrame:
    """Effect rows of every series with >= 2 distinct x values, sorted by series and x.

    A series is one (study, arm_a, arm_b, endpoint) plus the ladder's fixed columns;
    ``series`` names it. Empty if the profile has no such series.
    """
    x, fixed, profiles = LADDERS[kind]
    keys = ["study", "arm_a", "arm_b", "endpoint", *fixed]
    merged = effects[effects["arm_a"].notna()].merge(conditions, on=["study", "condition"])
    merged = merged[merged["profile"].isin(profiles)]
    series = [g.sort_values(x).assign(series=" / ".join(map(str, key)), x=g[x])
              for key, g in merged.groupby(keys, sort=False, dropna=False)
              if g[x].nunique() >= 2]
    return pd.concat(series, ignore_index=True) if series else pd.DataFrame()


def v_star(lip_radius_m: float, angle_deg: float, g_mps2: float) -> float:
    """v* = sqrt(g R cos(alpha)) in m/s (paper Sec. V-D: 17.96 m/s for R = 35 m, 20 deg)."""
    return math.sqrt(g_mps2 * lip_radius_m * math.cos(math.radians(angle_deg)))


def first_lifted_pair(runs: pd.DataFrame) -> pd.DataFrame:
    """The runs of the first (condition, session, pair) in which every arm lifted off."""
    keys = ["condition", "session", "pair"]
    for _, group in runs.groupby(keys, sort=True):
        if group["liftoff"].fillna(False).astype(bool).all():
            return group.sort_values("order")
    return runs.iloc[0:0]


def axle_leave_times(trace: pd.DataFrame, liftoff: int) -> dict[str, float]:
    """Front and rear axle lift-off times (s): the sample after the axle's last wheel
    contact before trace index ``liftoff`` (``analysis.endpoints.find_events``); NaN if
    the axle never touched."""
    t = trace["t_s"].to_numpy(dtype=float)
    out = {}
    for name, axle in (("front", FRONT), ("rear", REAR)):
        contact = np.zeros(len(t), dtype=bool)
        for c in axle:
            contact |= trace[f"contact_{c}"].fillna(False).astype(bool).to_numpy()
        hits = np.flatnonzero(contact[:liftoff])
        out[name] = float(t[hits[-1] + 1]) if hits.size else math.nan
    return out
