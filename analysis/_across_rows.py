"""The statistics, counts and gates of an effects row over independent terms: the
conditions of a condition-weighted contrast (:mod:`analysis.condition_contrasts`) or the
(study, condition) terms of a cross-study contrast (:mod:`analysis.cross_study`);
docs/statistics.md, contrasts across conditions.

Input: per term, the paired runs of its two arms (:func:`analysis._pairing.pair_runs`,
arm A first; time-base exclusion counted) and its weight. Within every term d = y_A − y_B
per pair; the row's effect, interval, test and LOSO are those of
:func:`analysis.across.across_contrast`. Gates (docs/statistics.md, contrasts) over the analysis
sets of all terms: speed match in every term (``speed_diff_mps`` is the per-term θ̂_v of
largest magnitude, so the gate passes when every term passes), time-base exclusions
counted over all terms, LOSO of :func:`analysis.across.contrast_loso`, complete windows
and hard limits over every run.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import pandas as pd

from ._gates import check_speed_column, gate_results, integrity_counts, nan_speed
from ._pairing import PairedRuns, finite_endpoint_matrix, speed_match
from .across import across_contrast

TEST = "wilcoxon-session-tuples"
"""``test`` column of a row over terms: exact Wilcoxon over session tuples."""


def _speed(paired: Mapping[str, PairedRuns]) -> tuple[float, float]:
    """(per-term θ̂_v of largest magnitude, largest within-pair spread) over the terms;
    NaN when any term has no entry speeds or fewer than two sessions."""
    values = []
    for p in paired.values():
        session = p.index.get_level_values("session").to_numpy()
        values.append(speed_match(p, session, int(pd.unique(session).size)))
    if any(math.isnan(v) for pair in values for v in pair):
        return math.nan, math.nan
    return max((v for v, _ in values), key=abs), max(s for _, s in values)


def across_row(paired: Mapping[str, PairedRuns], weights: Mapping[str, float], endpoint: str,
               alternative: str, gates: Mapping, cid: str, what: str, n_resamples: int,
               seed) -> dict:
    """The statistics, counts and gates of one row over the terms of ``paired`` (term →
    paired runs of arm A and arm B; ``weights`` term → w_t, in spec order); ``what``
    ("condition", "term") names a term in the notes. The caller adds the spec columns."""
    samples, binary = {}, True
    for t, p in paired.items():
        y, is_binary = finite_endpoint_matrix(p, endpoint, cid)
        binary = binary and is_binary
        samples[t] = (y[:, 0] - y[:, 1], p.index.get_level_values("session").to_numpy())
    sessions = {t: int(pd.unique(s).size) for t, (_, s) in samples.items()}
    row: dict = {
        "binary": binary, "n_pairs": int(sum(d.size for d, _ in samples.values())),
        "k_by_arm": [], "test": TEST,
        "n_timebase_excluded_runs": sum(p.n_timebase_excluded_runs for p in paired.values()),
        "n_timebase_excluded_pairs": sum(p.n_timebase_excluded_pairs
                                         for p in paired.values()),
        "k_a": pd.NA, "n_a": pd.NA, "k_b": pd.NA, "n_b": pd.NA, "mean_a": math.nan,
        "mean_b": math.nan, "note": "",
    }
    row |= dict.fromkeys(("wilson_a_low", "wilson_a_high", "wilson_b_low",
                          "wilson_b_high"), math.nan)
    few = {t: s for t, s in sessions.items() if s < 2}
    n_tuples = len(set.intersection(*(set(s) for _, s in samples.values())))
    result = None
    if few:
        row["note"] = f"fewer than 2 sessions in the analysis set ({few}); no inference"
    elif n_tuples < 2:
        row["note"] = (f"{n_tuples} session label(s) present in every {what}, fewer "
                       "than 2 session tuples; no inference")
    else:
        result = across_contrast(samples, dict(weights), alternative, n_resamples, 0.95,
                                 seed)
    if result is not None:
        row |= {"n_sessions": int(result.tuples.size), "effect": result.effect,
                "ci_low": result.bootstrap.low, "ci_high": result.bootstrap.high,
                "p_raw": result.test.pvalue, "loso": result.loso,
                "sessions": [str(j) for j in result.tuples.index],
                "session_effects": result.tuples.to_list(),
                "condition_effects": list(result.term_effects.values())}
        if result.n_unmatched_sessions:
            row["note"] = (f"{result.n_unmatched_sessions} session(s) without a partner in "
                           f"every {what} left out of the test")
    else:
        row |= {"n_sessions": 0, "effect": math.nan, "ci_low": math.nan,
                "ci_high": math.nan, "p_raw": math.nan, "loso": False, "sessions": [],
                "session_effects": [], "condition_effects": []}

    allruns = pd.concat([df for p in paired.values() for df in p.arms.values()])
    row |= integrity_counts(allruns, gates, cid)
    if check_speed_column(allruns, gates, cid):
        row["speed_diff_mps"], row["speed_diff_max_abs_mps"] = _speed(paired)
    else:
        row |= nan_speed()
    row |= gate_results(gates, row)
    return row
