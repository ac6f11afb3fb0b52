"""Boundary location, stage 1 → stage 2: the preregistered selection rules (docs/protocol.md,
boundary location).

Stage 1 scans ramp angle × entry speed with DART and forced preset + DART (and the 35°
speed ladder for the timing valley). A rule written in the protocol *before* stage 1 runs
picks the confirmatory condition of stage 2 from the stage-1 data; these functions are
that rule, pure and exact:

- ``largest_success_gap``: among grid points with baseline (DART) success rate
  ≤ ``max_baseline_rate`` and treatment (preset + DART) rate ≥ ``min_treatment_rate``, the
  one with the largest rate difference k_b/n_b − k_a/n_a; ties by lowest speed, then lowest
  angle.  Rates are compared as exact fractions, so 2/8 and 3/12 tie.
- ``most_negative_effect``: among ladder speeds whose preset effect (treatment minus
  baseline, session-equal, on the landing endpoint) is negative, the most negative; ties
  by lowest speed (the paper's timing valley, Sec. V-B, Fig. 4).

No eligible point is a legitimate outcome: the selection says so and names why, and the
report prints "no boundary found in the scanned envelope".  A run counts as a success only
if its endpoint is true; an incomplete run (endpoint missing) is a failure, never dropped.
"""

from collections.abc import Mapping
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import pandas as pd

from pipeline.protocol.points import scan_points
from pipeline.protocol.selection_rule import (
    GRID_RULE,
    SelectionRule,
)

NO_BOUNDARY = "no boundary found in the scanned envelope"
NO_VALLEY = "no ladder speed has a negative preset effect"
SUMMARY_COLUMNS = ("condition", "angle_deg", "speed_mps", "k_a", "n_a", "k_b", "n_b",
                   "rate_a", "rate_b", "gap", "eligible")
LADDER_COLUMNS = ("condition", "angle_deg", "speed_mps", "n_pairs", "n_sessions", "effect",
                  "ci_low", "ci_high", "eligible")


@dataclass(frozen=True)
class Selection:
    """The outcome of a rule on stage-1 data: the chosen point, or none and why."""

    rule: SelectionRule
    chosen: dict[str, Any] | None      # {condition, angle_deg, speed_mps, ...} or None
    reason: str
    table: pd.DataFrame                # every candidate with its numbers and eligibility

    @property
    def found(self) -> bool:
        return self.chosen is not None

    def as_record(self) -> dict[str, Any]:
        return {"rule": self.rule.as_record(), "chosen": self.chosen, "reason": self.reason}


def success_counts(runs: pd.DataFrame, endpoint: str) -> pd.DataFrame:
    """k (successes) and n (runs) per (condition, arm); a missing endpoint is a failure."""
    ok = runs[endpoint].map(lambda v: v is not None and not pd.isna(v) and bool(v))
    frame = runs.assign(_ok=ok.astype(int))
    grouped = frame.groupby(["condition", "arm"], sort=True)["_ok"]
    return pd.DataFrame({"k": grouped.sum(), "n": grouped.count()}).reset_index()


def scan_summary(runs: pd.DataFrame, points: Mapping[str, tuple[float, float]],
                 arm_a: str, arm_b: str, endpoint: str) -> pd.DataFrame:
    """Per scan condition: k/n of the baseline arm ``arm_a`` and treatment arm ``arm_b``.

    ``points`` maps a condition id to its designed (angle_deg, speed_mps).  A condition
    with no runs of an arm has n = 0 there (rate undefined: never eligible).
    """
    counts = success_counts(runs, endpoint).set_index(["condition", "arm"])
    rows = []
    for condition, (angle, speed) in sorted(points.items(), key=lambda kv: (*kv[1], kv[0])):
        row: dict[str, Any] = {"condition": condition, "angle_deg": float(angle),
                               "speed_mps": float(speed)}
        for suffix, arm in (("a", arm_a), ("b", arm_b)):
            k, n = (counts.loc[(condition, arm)] if (condition, arm) in counts.index
                    else (0, 0))
            row[f"k_{suffix}"], row[f"n_{suffix}"] = int(k), int(n)
        rows.append(row)
    return pd.DataFrame(rows, columns=list(SUMMARY_COLUMNS[:7]))


def largest_success_gap(summary: pd.DataFrame, rule: SelectionRule) -> Selection:
    """Apply ``largest_success_gap`` to a ``scan_summary`` (see the module docstring)."""
    max_a = Fraction(rule.params["max_baseline_rate"]).limit_denominator(10**6)
    min_b = Fraction(rule.params["min_treatment_rate"]).limit_denominator(10**6)
    table = summary.copy()
    rate_a = [Fraction(k, n) if n else None for k, n in zip(table.k_a, table.n_a, strict=True)]
    rate_b = [Fraction(k, n) if n else None for k, n in zip(table.k_b, table.n_b, strict=True)]
    eligible = [a is not None and b is not None and a <= max_a and b >= min_b
                for a, b in zip(rate_a, rate_b, strict=True)]
    table["rate_a"] = [float(a) if a is not None else float("nan") for a in rate_a]
    table["rate_b"] = [float(b) if b is not None else float("nan") for b in rate_b]
    table["gap"] = [float(b - a) if a is not None and b is not None else float("nan")
                    for a, b in zip(rate_a, rate_b, strict=True)]
    table["eligible"] = eligible
    candidates = [(-(rate_b[i] - rate_a[i]), table.speed_mps.iloc[i], table.angle_deg.iloc[i], i)
                  for i in range(len(table)) if eligible[i]]
    if not candidates:
        reason = (f"{NO_BOUNDARY}: no point has baseline rate "
                  f"<= {float(max_a):g} and treatment rate >= {float(min_b):g}")
        return Selection(rule, None, reason, table)
    best = min(candidates)
    chosen = _point(table.iloc[best[3]], ("condition", "angle_deg", "speed_mps", "k_a",
                                          "n_a", "k_b", "n_b", "gap"))
    ties = sum(1 for c in candidates if c[0] == best[0])
    reason = (f"largest success gap {chosen['gap']:.4g} among {len(candidates)} eligible "
              f"point(s)" + (f"; {ties} tied, lowest speed then angle" if ties > 1 else ""))
    return Selection(rule, chosen, reason, table)


def ladder_effects(runs: pd.DataFrame, points: Mapping[str, tuple[float, float]],
                   arm_a: str, arm_b: str, endpoint: str, bootstrap: Mapping) -> pd.DataFrame:
    """Per ladder speed: the session-equal paired effect of treatment ``arm_b`` minus
    baseline ``arm_a`` on ``endpoint`` with its cluster-bootstrap 95 % interval
    (``analysis.contrasts.contrast_table``, pairs with a time-base failure excluded), in
    speed order; columns ``LADDER_COLUMNS`` without ``eligible``."""
    # deferred: analysis.contrasts loads scipy (~1.3 s); only ladder selections need it
    from analysis.contrasts import contrast_table

    ordered = sorted(points.items(), key=lambda kv: (kv[1][1], kv[0]))
    specs = [{"id": f"ladder_{condition}", "family": "ladder", "status": "descriptive",
              "condition": condition, "arm_a": arm_b, "arm_b": arm_a, "endpoint": endpoint,
              "alternative": "two-sided"} for condition, _ in ordered]
    rows = contrast_table(runs, specs, n_resamples=bootstrap["n_resamples"],
                          seed=bootstrap["seed"])
    return pd.DataFrame({
        "condition": [c for c, _ in ordered],
        "angle_deg": [float(p[0]) for _, p in ordered],
        "speed_mps": [float(p[1]) for _, p in ordered],
        "n_pairs": rows["n_pairs"].astype(int).to_numpy(),
        "n_sessions": rows["n_sessions"].astype(int).to_numpy(),
        **{k: rows[k].astype(float).to_numpy() for k in ("effect", "ci_low", "ci_high")}})


def most_negative_effect(effects: pd.DataFrame, rule: SelectionRule) -> Selection:
    """Apply ``most_negative_effect`` to per-speed effects (columns condition, speed_mps,
    effect, others kept): the speed where the preset's landing benefit is most negative."""
    table = effects.copy()
    table["eligible"] = table.effect.map(lambda e: not pd.isna(e) and e < 0.0)
    candidates = table[table.eligible].sort_values(["effect", "speed_mps"], kind="stable")
    if candidates.empty:
        return Selection(rule, None, NO_VALLEY, table)
    keys = tuple(k for k in ("condition", "angle_deg", "speed_mps", "effect")
                 if k in table.columns)
    chosen = _point(candidates.iloc[0], keys)
    ties = int((candidates.effect == chosen["effect"]).sum())
    reason = (f"most negative effect {chosen['effect']:.4g} among {len(candidates)} "
              f"negative speed(s)" + (f"; {ties} tied, lowest speed" if ties > 1 else ""))
    return Selection(rule, chosen, reason, table)


def _point(row: pd.Series, keys: tuple[str, ...]) -> dict[str, Any]:
    """A plain-JSON record of the chosen row (ints stay ints, floats floats)."""
    out: dict[str, Any] = {}
    for key in keys:
        value = row[key]
        out[key] = value.item() if hasattr(value, "item") else value
    return out


def select(protocol, study_id: str, runs: pd.DataFrame) -> Selection:
    """The stage-1 selection of a boundary study: its declared rule applied to the scan
    summary (grid rule) or the per-speed effects (ladder rule) of its run table."""
    block = protocol.studies[study_id].boundary
    rule = SelectionRule.from_protocol(block.selection,
                                       protocol.path(f"studies/{study_id}.yaml"),
                                       "boundary.selection")
    points = scan_points(protocol, study_id)
    arm_a, arm_b, endpoint = block.baseline_arm, block.treatment_arm, block.endpoint
    if rule.kind == GRID_RULE:
        return largest_success_gap(scan_summary(runs, points, arm_a, arm_b, endpoint), rule)
    effects = ladder_effects(runs, points, arm_a, arm_b, endpoint,
                             protocol.analysis["bootstrap"])
    return most_negative_effect(effects, rule)
