"""Contrasts across independent terms: the conditions of one study (the speed
ladder's valley contrasts, global and local, Holm-adjusted one-sided Wilcoxon; paper Sec. V-C,
Fig. 4)
or (study, condition) cells of several studies (paper Sec. V-C, Table I: stroke-scaling
monotonicity, robustness versus nominal). Definitions and the reasons for them:
docs/statistics.md, contrasts across conditions.

Data: per term t, paired differences d_{t,sr} (arm A − arm B of that term) in sessions s;
the sessions of different terms are different sessions, drawn independently (seeds per
study, condition and session, pipeline/sessions/seeds.py; study seeds distinct within a profile),
so no session is shared by two terms.

- **Estimand.** L = Σ_t w_t μ_t with Σ_t w_t = 0, μ_t the expected session effect of
  term t. **Estimate** L̂ = Σ_t w_t θ̂_t, θ̂_t the session-equal effect of term t
  (``analysis.stats.session_equal_effect``).
- **Interval.** Two-level cluster bootstrap within every term (sessions with
  replacement, then pairs within each drawn copy; ``_resampling.cluster_replicates``),
  the terms resampled independently of each other (one child of
  ``numpy.random.SeedSequence(seed).spawn`` per term, in weight order);
  L* = Σ_t w_t θ*_t; percentile interval.
- **Test.** Session tuples: tuple j holds session j (the same session label) of every
  term; its contrast value is D_j = Σ_t w_t d̄_{t,j}. With sessions independent across
  and within terms and each d̄_{t,s} symmetric about μ_t, the D_j are independent and
  symmetric about L, so under H0: L = 0 their signs are independent fair coins whatever
  the nuisance μ_t are (the D_j need not be identically distributed: terms may differ in
  design, R and noise). The one-sample exact Wilcoxon signed-rank test of the D_j
  (``_ranks.wilcoxon_exact``) is then exact. The pairing of session j with session j is
  a device that cancels the nuisance μ_t (Scheffé 1943, Behrens–Fisher by pairing); it
  is fixed by the protocol before any data (session labels), carries no information and
  creates no dependence. Sessions without a partner in every term (all pairs of a
  session excluded, or a study with more sessions than another) are left out of the test
  and counted. Smallest attainable p: 2^−J one-sided, 2·2^−J two-sided, J = number of
  tuples.
- **LOSO.** Every leave-one-session-out estimate (one session of one term left out,
  Σ_t w_t θ̂_t with θ̂_t recomputed) has the nonzero sign of L̂ — a check that does not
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
class AcrossResult:
    """A contrast Σ_t w_t μ_t of per-term paired effects (module docstring).

    Attributes
    ----------
    effect
        L̂ = Σ_t w_t θ̂_t.
    weights
        term → w_t, in the given order.
    by_term
        term → :class:`analysis.stats.SessionEffect` (θ̂_t, d̄_{t,s}, R_{t,s}).
    tuples
        D_j = Σ_t w_t d̄_{t,j} indexed by the session labels j present in every term
        (sorted).
    n_unmatched_sessions
        sessions left out of the test because their label is missing in another term.
    test
        exact Wilcoxon signed-rank test of the D_j (:func:`analysis.stats.wilcoxon_exact`).
    bootstrap
        percentile interval and replicates L* of the per-term two-level bootstrap.
    loso
        every leave-one-session-out L̂ has the nonzero sign of L̂.
    """

    effect: float
    weights: dict
    by_term: dict
    tuples: pd.Series
    n_unmatched_sessions: int
    test: WilcoxonResult
    bootstrap: BootstrapResult
    loso: bool

    @property
    def term_effects(self) -> dict:
        """term → θ̂_t."""
        return {t: e.effect for t, e in self.by_term.items()}


def _effects(samples: Mapping, weights: dict) -> dict[str, SessionEffect]:
    if set(samples) != set(weights):
        raise ValueError(f"samples and weights must name the same terms, got "
                         f"{sorted(samples)} and {sorted(weights)}")
    out = {}
    for t in weights:
        d, session = samples[t]
        d = np.asarray(d, dtype=float)
        out[t] = session_equal_effect(d, np.zeros_like(d), session)
    return out


def contrast_effect(by_term: Mapping[str, SessionEffect], weights: Mapping) -> float:
    """L̂ = Σ_t w_t θ̂_t (``math.fsum``)."""
    return math.fsum(w * by_term[t].effect for t, w in weights.items())


def _snap_ties(values: np.ndarray) -> np.ndarray:
    """Values within TIE_RTOL · Σ|v| of zero become 0 and magnitudes within that distance
    of each other become equal (the smallest of the run), so that a zero or a tie of exact
    arithmetic is one in floats too (the sign-flip rule of docs/statistics.md, sign-flip test)."""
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


def session_tuples(by_term: Mapping[str, SessionEffect],
                   weights: Mapping) -> tuple[pd.Series, int]:
    """Session-tuple contrast values D_j = Σ_t w_t d̄_{t,j} over the session labels j of
    every term (sorted), and the number of sessions without a partner in every term."""
    common = None
    for t in weights:
        labels = by_term[t].by_session.index
        common = labels if common is None else common.intersection(labels)
    common = common.sort_values()
    values = sum(w * by_term[t].by_session.loc[common].to_numpy()
                 for t, w in weights.items())
    unmatched = sum(by_term[t].n_sessions - len(common) for t in weights)
    tuples = pd.Series(_snap_ties(np.asarray(values, dtype=float)), index=common,
                       name="tuple_contrast")
    return tuples, int(unmatched)


def contrast_loso(by_term: Mapping[str, SessionEffect], weights: Mapping) -> bool:
    """Every L̂ with one session of one term left out has the nonzero sign of L̂;
    "zero" is |·| ≤ TIE_RTOL · Σ_t |w_t| mean_s |d̄_{t,s}| (as ``loso_consistent``)."""
    full = contrast_effect(by_term, weights)
    tol = TIE_RTOL * math.fsum(abs(w) * float(np.mean(np.abs(by_term[t].by_session)))
                               for t, w in weights.items())
    if abs(full) <= tol:
        return False
    for t, w in weights.items():
        rest = full - w * by_term[t].effect
        for loo in loso_means(by_term[t].by_session.to_numpy()):
            value = rest + w * loo
            if abs(value) <= tol or (value > 0) != (full > 0):
                return False
    return True


def contrast_bootstrap(samples: Mapping, weights: Mapping, n_resamples: int = 10_000,
                       confidence: float = 0.95, seed: int | None = 0) -> BootstrapResult:
    """Percentile interval of L̂ from independent two-level cluster bootstraps of the
    terms (module docstring): L* = Σ_t w_t θ*_t, term t drawing from child t of
    ``SeedSequence(seed).spawn(len(weights))``."""
    weights = check_weights(weights, "term")
    n_resamples = check_n_resamples(n_resamples)
    confidence = check_confidence(confidence)
    by_term = _effects(samples, weights)
    children = np.random.SeedSequence(seed).spawn(len(weights))
    dist = np.zeros(n_resamples)
    for (t, w), child in zip(weights.items(), children, strict=True):
        d, session = samples[t]
        codes, _ = factorize_sessions(session, len(d))
        order = np.argsort(codes, kind="stable")
        grouped = np.asarray(d, dtype=float)[order]
        r_s = by_term[t].n_pairs.to_numpy()
        dist += w * cluster_replicates(grouped, r_s, n_resamples, np.random.default_rng(child))
    low, high = percentile_interval(dist, confidence)
    return BootstrapResult(contrast_effect(by_term, weights), low, high, confidence,
                           n_resamples, seed, dist)


def across_contrast(samples: Mapping, weights: Mapping, alternative: str = "two-sided",
                    n_resamples: int = 10_000, confidence: float = 0.95,
                    seed: int | None = 0) -> AcrossResult:
    """Estimate, interval, test and LOSO of L = Σ_t w_t μ_t (module docstring).

    ``samples`` maps each term (a condition, or a study/condition key) to ``(d,
    session)``: the paired differences of its pairs and their session labels (S_t >= 2
    per term); ``weights`` maps the same terms to nonzero coefficients summing to zero.
    Raises ValueError for bad input and for fewer than two session tuples.
    """
    weights = check_weights(weights, "term")
    alternative = check_alternative(alternative)
    by_term = _effects(samples, weights)
    tuples, unmatched = session_tuples(by_term, weights)
    if tuples.size < 2:
        raise ValueError(f"need at least 2 session tuples (session labels present in every "
                         f"term), got {tuples.size}")
    return AcrossResult(
        effect=contrast_effect(by_term, weights), weights=weights,
        by_term=by_term, tuples=tuples, n_unmatched_sessions=unmatched,
        test=wilcoxon_exact(tuples.to_numpy(), alternative),
        bootstrap=contrast_bootstrap(samples, weights, n_resamples, confidence, seed),
        loso=contrast_loso(by_term, weights))
