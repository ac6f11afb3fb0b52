"""Condition-weighted contrasts: a weighted sum over conditions of one arm difference
(SPEC §11 speed-ladder valley contrasts; paper Sec. V-C, Fig. 4; docs/interfaces.md §5,
docs/statistics.md §9).

A spec gives ``conditions: {condition: w_c}`` (nonzero, summing to zero) and
``arm_a``/``arm_b``: within every condition the pairs are paired as in
:mod:`analysis.contrasts` (``analysis._pairing``, time-base exclusion counted), d =
y_A − y_B per pair, and the row's effect is L̂ = Σ_c w_c θ̂_c with the interval, test and
LOSO of :func:`analysis.across.condition_contrast`. This is not a ``weights`` contrast
(:class:`analysis.contrasts.ContrastSpec`), which weights arms of the pairs of one
condition; here the weights are across conditions whose sessions are independent.

Gates (docs/statistics.md §6) over the analysis sets of all weighted conditions:
speed match in every condition (``speed_diff_mps`` is the per-condition θ̂_v of largest
magnitude, so the gate passes when every condition passes), time-base exclusions counted
over all conditions, LOSO of :func:`analysis.across.contrast_loso`, complete windows and
hard limits over every run.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

import pandas as pd

from ._checks import check_weights
from ._gates import (
    OPTIONAL_TEXT,
    check_speed_column,
    check_status_alternative,
    gate_results,
    integrity_counts,
    nan_speed,
    parse_gates,
)
from ._pairing import finite_endpoint_matrix, pair_runs, speed_match
from .across import condition_contrast

TEST = "wilcoxon-session-tuples"
"""``test`` column of a condition-weighted row: exact Wilcoxon over session tuples."""


@dataclass(frozen=True)
class ConditionContrastSpec:
    """One prespecified condition-weighted contrast (docs/interfaces.md §5).

    ``conditions`` is a tuple of (condition, w_c) in spec order; the within-pair
    difference is ``arm_a`` − ``arm_b``. ``condition`` is None (there is no single one);
    ``weights`` and ``arms`` describe the arm difference as in
    :class:`analysis.contrasts.ContrastSpec`, so both kinds share the row columns.
    """

    id: str
    family: str
    status: str
    arm_a: str
    arm_b: str
    endpoint: str
    alternative: str
    conditions: tuple
    gates: Mapping = field(default_factory=dict)

    condition = None

    @property
    def weights(self) -> tuple:
        """The arm difference as arm weights: ((arm_a, 1), (arm_b, −1))."""
        return ((self.arm_a, 1.0), (self.arm_b, -1.0))

    @property
    def arms(self) -> tuple[str, str]:
        """(arm_a, arm_b)."""
        return (self.arm_a, self.arm_b)

    @classmethod
    def from_mapping(cls, m: Mapping) -> ConditionContrastSpec:
        """Validate one spec mapping; every problem is a ValueError naming the field."""
        if isinstance(m, cls):
            return m
        cid = m.get("id", "<no id>")
        required = ("id", "family", "status", "conditions", "arm_a", "arm_b", "endpoint",
                    "alternative")
        missing = [k for k in required if k not in m]
        if missing:
            raise ValueError(f"contrast {cid}: missing field(s) {missing}")
        unknown = sorted(set(m) - {*required, "gates", *OPTIONAL_TEXT})
        if unknown:
            raise ValueError(f"contrast {cid}: unknown field(s) {unknown} (a "
                             "condition-weighted contrast takes conditions with arm_a/arm_b)")
        check_status_alternative(m, cid)
        if m["arm_a"] == m["arm_b"]:
            raise ValueError(f"contrast {cid}: arm_a and arm_b are both {m['arm_a']!r}")
        try:
            conditions = tuple(check_weights(m["conditions"], "condition").items())
        except ValueError as exc:
            raise ValueError(f"contrast {cid}: conditions: {exc}") from None
        return cls(str(m["id"]), str(m["family"]), m["status"], str(m["arm_a"]),
                   str(m["arm_b"]), str(m["endpoint"]), m["alternative"], conditions,
                   parse_gates(cid, m.get("gates")))


def _speed(paired: dict) -> tuple[float, float]:
    """(per-condition θ̂_v of largest magnitude, largest within-pair spread) over the
    conditions; NaN when any condition has no entry speeds or fewer than two sessions."""
    values = []
    for p in paired.values():
        session = p.index.get_level_values("session").to_numpy()
        values.append(speed_match(p, session, int(pd.unique(session).size)))
    if any(math.isnan(v) for pair in values for v in pair):
        return math.nan, math.nan
    return max((v for v, _ in values), key=abs), max(s for _, s in values)


def evaluate(runs: pd.DataFrame, spec: ConditionContrastSpec, n_resamples: int,
             seed) -> dict:
    """The effects row of one condition-weighted contrast (columns as
    :func:`analysis.contrasts.contrast_table`; module docstring)."""
    paired = {c: pair_runs(runs, spec.id, c, spec.arms) for c, _ in spec.conditions}
    samples, binary = {}, True
    for c, p in paired.items():
        y, is_binary = finite_endpoint_matrix(p, spec.endpoint, spec.id)
        binary = binary and is_binary
        samples[c] = (y[:, 0] - y[:, 1], p.index.get_level_values("session").to_numpy())
    sessions = {c: int(pd.unique(s).size) for c, (_, s) in samples.items()}
    row: dict = {
        "id": spec.id, "family": spec.family, "status": spec.status, "condition": None,
        "arm_a": spec.arm_a, "arm_b": spec.arm_b, "endpoint": spec.endpoint,
        "alternative": spec.alternative, "binary": binary,
        "n_pairs": int(sum(d.size for d, _ in samples.values())),
        "arms": list(spec.arms), "weights": [w for _, w in spec.weights], "k_by_arm": [],
        "conditions": [c for c, _ in spec.conditions],
        "condition_weights": [w for _, w in spec.conditions], "test": TEST,
        "n_timebase_excluded_runs": sum(p.n_timebase_excluded_runs for p in paired.values()),
        "n_timebase_excluded_pairs": sum(p.n_timebase_excluded_pairs
                                         for p in paired.values()),
        "k_a": pd.NA, "n_a": pd.NA, "k_b": pd.NA, "n_b": pd.NA, "mean_a": math.nan,
        "mean_b": math.nan, "note": "",
    }
    row |= dict.fromkeys(("wilson_a_low", "wilson_a_high", "wilson_b_low",
                          "wilson_b_high"), math.nan)
    few = {c: s for c, s in sessions.items() if s < 2}
    n_tuples = len(set.intersection(*(set(s) for _, s in samples.values())))
    result = None
    if few:
        row["note"] = f"fewer than 2 sessions in the analysis set ({few}); no inference"
    elif n_tuples < 2:
        row["note"] = (f"{n_tuples} session label(s) present in every condition, fewer "
                       "than 2 session tuples; no inference")
    else:
        result = condition_contrast(samples, dict(spec.conditions), spec.alternative,
                                    n_resamples, 0.95, seed)
    if result is not None:
        row |= {"n_sessions": int(result.tuples.size), "effect": result.effect,
                "ci_low": result.bootstrap.low, "ci_high": result.bootstrap.high,
                "p_raw": result.test.pvalue, "loso": result.loso,
                "sessions": [str(j) for j in result.tuples.index],
                "session_effects": result.tuples.to_list(),
                "condition_effects": list(result.condition_effects.values())}
        if result.n_unmatched_sessions:
            row["note"] = (f"{result.n_unmatched_sessions} session(s) without a partner in "
                           "every condition left out of the test")
    else:
        row |= {"n_sessions": 0, "effect": math.nan, "ci_low": math.nan,
                "ci_high": math.nan, "p_raw": math.nan, "loso": False, "sessions": [],
                "session_effects": [], "condition_effects": []}

    allruns = pd.concat([df for p in paired.values() for df in p.arms.values()])
    row |= integrity_counts(allruns, spec.gates, spec.id)
    if check_speed_column(allruns, spec.gates, spec.id):
        row["speed_diff_mps"], row["speed_diff_max_abs_mps"] = _speed(paired)
    else:
        row |= nan_speed()
    row |= gate_results(spec.gates, row)
    return row


def is_condition_contrast(m) -> bool:
    """Whether a spec (mapping or parsed) is condition-weighted (has ``conditions``)."""
    return isinstance(m, ConditionContrastSpec) or (isinstance(m, Mapping)
                                                    and "conditions" in m)

