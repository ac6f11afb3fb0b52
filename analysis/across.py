"""Contrasts across independent conditions (SPEC §11 "valley contrasts (global and local),
Holm-adjusted one-sided Wilcoxon"; paper Sec. V-C, Fig. 4). Definitions and the reasons
for them: docs/statistics.md §9.

Data: per condition c, paired differences d_{c,sr} (arm A − arm B) in sessions s; the
sessions of different conditions are different sessions, drawn independently (seeds per
condition and session, pipeline/seeds.py), so no session is shared by two conditions.

- **Estimand.** L = Σ_c w_c μ_c with Σ_c w_c = 0, μ_c the expected session effect of
  condition c. **Estimate** L̂ = Σ_c w_c θ̂_c, θ̂_c the session-equal effect of
  condition c (``analysis.stats.session_equal_effect``).
- **Interval.** Two-level cluster bootstrap within every condition (sessions with
  replacement, then pairs within each drawn copy; ``_resampling.cluster_replicates``),
  the conditions resampled independently of each other (one child of
  ``numpy.random.SeedSequence(seed).spawn`` per condition, in weight order);
  L* = Σ_c w_c θ*_c; percentile interval.
- **Test.** Session tuples: tuple j holds session j (the same session label) of every
  condition; its contrast value is D_j = Σ_c w_c d̄_{c,j}. With sessions independent
  across and within conditions and each d̄_{c,s} symmetric about μ_c, the D_j are
  independent and symmetric about L, so under H0: L = 0 their signs are independent fair
  coins whatever the nuisance μ_c are. The one-sample exact Wilcoxon signed-rank test of
  the D_j (``_ranks.wilcoxon_exact``) is then exact. The pairing of session j with
  session j is a device that cancels the nuisance μ_c (Scheffé 1943, Behrens–Fisher by
  pairing); it is fixed by the protocol before any data (session labels), carries no
  information and creates no dependence. Sessions without a partner in every condition
  (all pairs of a session excluded) are left out of the test and counted.
  Smallest attainable p: 2^−J one-sided, 2·2^−J two-sided, J = number of tuples.
- **LOSO.** Every leave-one-session-out estimate (one session of one condition left out,
  Σ_c w_c θ̂_c with θ̂_c recomputed) has the nonzero sign of L̂ — a check that does not
  depend on the pairing.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
import pandas as pd

from ._checks import (
    check_alternative,
    check_confidence,
    check_n_resamples,
    check_weights,
    factorize_sessions,
)
from ._ranks import WilcoxonResult, wilcoxon_exact
from ._resampling import BootstrapResult, cluster_replicates, percentile_interval
from ._signflip import TIE_RTOL
from .stats import SessionEffect, loso_means, session_equal_effect


@dataclass(frozen=True, eq=False)
class AcrossConditionsResult:
    """A contrast Σ_c w_c μ_c of per-condition paired effects (module docstring).

    Attributes
    ----------
    effect
        L̂ = Σ_c w_c θ̂_c.
    weights
        condition → w_c, in the given order.
    by_condition
        condition → :class:`analysis.stats.SessionEffect` (θ̂_c, d̄_{c,s}, R_{c,s}).
    tuples
        D_j = Σ_c w_c d̄_{c,j} indexed by the session labels j present in every
        condition (sorted).
    n_unmatched_sessions
        sessions left out of the test because their label is missing in another condition.
    test
        exact Wilcoxon signed-rank test of the D_j (:func:`analysis.stats.wilcoxon_exact`).
    bootstrap
        percentile interval and replicates L* of the per-condition two-level bootstrap.
    loso
        every leave-one-session-out L̂ has the nonzero sign of L̂.
    """

    effect: float
    weights: dict
    by_condition: dict
    tuples: pd.Series
    n_unmatched_sessions: int
    test: WilcoxonResult
    bootstrap: BootstrapResult
    loso: bool

    @property
    def condition_effects(self) -> dict:
        """condition → θ̂_c."""
        return {c: e.effect for c, e in self.by_condition.items()}


def _effects(samples: Mapping, weights: dict) -> dict[str, SessionEffect]:
    if set(samples) != set(weights):
        raise ValueError(f"samples and weights must name the same conditions, got "
                         f"{sorted(samples)} and {sorted(weights)}")
    out = {}
    for c in weights:
        d, session = samples[c]
        d = np.asarray(d, dtype=float)
        out[c] = session_equal_effect(d, np.zeros_like(d), session)
    return out


def contrast_effect(by_condition: Mapping[str, SessionEffect], weights: Mapping) -> float:
    """L̂ = Σ_c w_c θ̂_c (``math.fsum``)."""
    return math.fsum(w * by_condition[c].effect for c, w in weights.items())


def _snap_ties(values: np.ndarray) -> np.ndarray:
    """Values within TIE_RTOL · Σ|v| of zero become 0 and magnitudes within that distance
    of each other become equal (the smallest of the run), so that a zero or a tie of exact
    arithmetic is one in floats too (the sign-flip rule of docs/statistics.md §2)."""
    tol = TIE_RTOL * math.fsum(np.abs(values))
    mag = np.abs(values)
    mag[mag <= tol] = 0.0
    order = np.argsort(mag, kind="stable")
    snapped = mag[order].copy()
    for i in range(1, snapped.size):
        if snapped[i] - snapped[i - 1] <= tol:
            snapped[i] = snapped[i - 1]
    mag[order] = snapped
    return np.sign(values) * mag


def session_tuples(by_condition: Mapping[str, SessionEffect],
                   weights: Mapping) -> tuple[pd.Series, int]:
    """Session-tuple contrast values D_j = Σ_c w_c d̄_{c,j} over the session labels j of
    every condition (sorted), and the number of sessions without a partner in every
    condition."""
    common = None
    for c in weights:
        labels = by_condition[c].by_session.index
        common = labels if common is None else common.intersection(labels)
    common = common.sort_values()
    values = sum(w * by_condition[c].by_session.loc[common].to_numpy()
                 for c, w in weights.items())
    unmatched = sum(by_condition[c].n_sessions - len(common) for c in weights)
    tuples = pd.Series(_snap_ties(np.asarray(values, dtype=float)), index=common,
                       name="tuple_contrast")
    return tuples, int(unmatched)


def contrast_loso(by_condition: Mapping[str, SessionEffect], weights: Mapping) -> bool:
    """Every L̂ with one session of one condition left out has the nonzero sign of L̂;
    "zero" is |·| ≤ TIE_RTOL · Σ_c |w_c| mean_s |d̄_{c,s}| (as ``loso_consistent``)."""
    full = contrast_effect(by_condition, weights)
    tol = TIE_RTOL * math.fsum(abs(w) * float(np.mean(np.abs(by_condition[c].by_session)))
                               for c, w in weights.items())
    if abs(full) <= tol:
        return False
    for c, w in weights.items():
        rest = full - w * by_condition[c].effect
        for loo in loso_means(by_condition[c].by_session.to_numpy()):
            value = rest + w * loo
            if abs(value) <= tol or (value > 0) != (full > 0):
                return False
    return True


def contrast_bootstrap(samples: Mapping, weights: Mapping, n_resamples: int = 10_000,
                       confidence: float = 0.95, seed: int | None = 0) -> BootstrapResult:
    """Percentile interval of L̂ from independent two-level cluster bootstraps of the
    conditions (module docstring): L* = Σ_c w_c θ*_c, condition c drawing from child c of
    ``SeedSequence(seed).spawn(len(weights))``."""
    weights = check_weights(weights, "condition")
    n_resamples = check_n_resamples(n_resamples)
    confidence = check_confidence(confidence)
    by_condition = _effects(samples, weights)
    children = np.random.SeedSequence(seed).spawn(len(weights))
    dist = np.zeros(n_resamples)
    for (c, w), child in zip(weights.items(), children, strict=True):
        d, session = samples[c]
        codes, _ = factorize_sessions(session, len(d))
        order = np.argsort(codes, kind="stable")
        grouped = np.asarray(d, dtype=float)[order]
        r_s = by_condition[c].n_pairs.to_numpy()
        dist += w * cluster_replicates(grouped, r_s, n_resamples, np.random.default_rng(child))
    low, high = percentile_interval(dist, confidence)
    return BootstrapResult(contrast_effect(by_condition, weights), low, high, confidence,
                           n_resamples, seed, dist)


def condition_contrast(samples: Mapping, weights: Mapping, alternative: str = "two-sided",
                       n_resamples: int = 10_000, confidence: float = 0.95,
                       seed: int | None = 0) -> AcrossConditionsResult:
    """Estimate, interval, test and LOSO of L = Σ_c w_c μ_c (module docstring).

    ``samples`` maps each condition to ``(d, session)``: the paired differences of its
    pairs and their session labels (S_c >= 2 per condition); ``weights`` maps the same
    conditions to nonzero coefficients summing to zero. Raises ValueError for bad input
    and for fewer than two session tuples.
    """
    weights = check_weights(weights, "condition")
    alternative = check_alternative(alternative)
    by_condition = _effects(samples, weights)
    tuples, unmatched = session_tuples(by_condition, weights)
    if tuples.size < 2:
        raise ValueError(f"need at least 2 session tuples (session labels present in every "
                         f"condition), got {tuples.size}")
    return AcrossConditionsResult(
        effect=contrast_effect(by_condition, weights), weights=weights,
        by_condition=by_condition, tuples=tuples, n_unmatched_sessions=unmatched,
        test=wilcoxon_exact(tuples.to_numpy(), alternative),
        bootstrap=contrast_bootstrap(samples, weights, n_resamples, confidence, seed),
        loso=contrast_loso(by_condition, weights))
