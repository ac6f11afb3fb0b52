"""Session-level statistics of the DART-S reproduction (paper Sec. IV last
paragraph: "equal-weight session effects, a two-level cluster bootstrap, exact
session-level sign-flip tests, leave-one-session-out direction checks, and Holm
correction within each claim family"; Sec. V mechanism ladders).

Notation: S sessions, R_s paired repetitions in session s, arms A and B, outcome y
(binary 0/1 or continuous). Paired difference d_sr = y_A,sr − y_B,sr; session effect
d̄_s = mean_r d_sr; session-equal effect θ̂ = mean_s d̄_s (not the pooled mean of the
d_sr when the R_s differ).

Fixed interface (docs/interfaces.md; tests and the pipeline call these by name):
:func:`sign_flip_test`, :func:`holm`, :func:`wilson_interval`,
:func:`session_equal_effect`, :func:`cluster_bootstrap_ci`, :func:`loso_consistent`,
and the mechanism-ladder tests :func:`wilcoxon_exact`, :func:`sign_test`,
:func:`median_bootstrap_ci`. Bad input (unequal lengths, empty input or sessions, NaN
outcomes, S < 2) raises ValueError naming the problem.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy.special import ndtri

from ._checks import (
    as_float_vector,
    as_session_effects,
    check_confidence,
    paired_inputs,
)
from ._ranks import SignTestResult, WilcoxonResult, sign_test, wilcoxon_exact
from ._resampling import BootstrapResult, cluster_bootstrap, median_bootstrap
from ._signflip import TIE_RTOL, sign_flip_count, sign_flip_test

__all__ = [
    "TIE_RTOL",
    "BootstrapResult",
    "SessionEffect",
    "SignTestResult",
    "WilcoxonResult",
    "cluster_bootstrap",
    "cluster_bootstrap_ci",
    "holm",
    "loso_consistent",
    "loso_means",
    "median_bootstrap",
    "median_bootstrap_ci",
    "session_equal_effect",
    "sign_flip_count",
    "sign_flip_test",
    "sign_test",
    "wilcoxon_exact",
    "wilson_interval",
]


# --------------------------------------------------------------------------- effects
@dataclass(frozen=True, eq=False)
class SessionEffect:
    """Session-equal effect θ̂ = mean_s d̄_s, not the pooled mean when R_s differ.

    Attributes
    ----------
    effect
        θ̂, the unweighted mean of the per-session mean paired differences.
    by_session
        d̄_s as a pandas Series indexed by session label (sorted).
    n_pairs
        R_s per session (same index).
    """

    effect: float
    by_session: pd.Series
    n_pairs: pd.Series

    @property
    def n_sessions(self) -> int:
        """S."""
        return int(self.by_session.size)


def session_equal_effect(a, b, session) -> SessionEffect:
    """Session-equal effect of paired outcomes ``a`` (arm A) and ``b`` (arm B).

    ``a[i]`` and ``b[i]`` are the two arms of pair i, which belongs to ``session[i]``.
    Requires equal lengths, finite outcomes, no missing labels, S >= 2.
    """
    a, b, codes, labels = paired_inputs(a, b, session)
    n_s = np.bincount(codes, minlength=len(labels))
    d_bar = np.bincount(codes, weights=a - b, minlength=len(labels)) / n_s
    by_session = pd.Series(d_bar, index=labels, name="session_effect")
    return SessionEffect(float(np.mean(d_bar)), by_session,
                         pd.Series(n_s, index=labels, name="n_pairs"))


def cluster_bootstrap_ci(a, b, session, n_resamples: int = 10_000, confidence: float = 0.95,
                         seed: int | None = 0) -> tuple[float, float]:
    """Two-level cluster-bootstrap percentile interval of θ̂ (paper Sec. IV).

    See :func:`analysis._resampling.cluster_bootstrap` (sessions with replacement, then
    R_s whole pairs with replacement within each drawn copy). Returns ``(low, high)``.
    """
    return cluster_bootstrap(a, b, session, n_resamples, confidence, seed).interval


# --------------------------------------------------------------------------- LOSO
def loso_means(session_effects) -> np.ndarray:
    """Leave-one-session-out means θ̂₋ᵢ = mean_{s≠i} d̄_s, i = 1..S (S >= 2)."""
    d = as_session_effects(session_effects)
    return (d.sum() - d) / (d.size - 1)


def loso_consistent(session_effects, *, tie_rtol: float = TIE_RTOL) -> bool:
    """LOSO direction check: every θ̂₋ᵢ has the (nonzero) sign of θ̂.

    Signs are read from sums (sign θ̂₋ᵢ = sign Σ_{s≠i} d̄_s), each an exactly rounded
    ``math.fsum``; a sum counts as zero when |sum| <= tie_rtol · Σ_s |d̄_s| (the
    sign-flip tie tolerance), so float round-off of an exact zero (0.1 + 0.2 − 0.3) is a
    zero. A zero full mean or a zero leave-one-out mean fails. The result does not depend
    on session order, and zero effects do not change it (leaving a zero out gives the
    full sum; with a zero kept in, the other sums are unchanged).
    """
    d = as_session_effects(session_effects)
    tol = tie_rtol * math.fsum(np.abs(d))
    full = math.fsum(d)
    if abs(full) <= tol:
        return False
    values = d.tolist()
    for i in range(len(values)):
        loo = math.fsum(values[:i] + values[i + 1:])
        if abs(loo) <= tol or (loo > 0) != (full > 0):
            return False
    return True


# --------------------------------------------------------------------------- Holm
def holm(pvalues) -> np.ndarray:
    """Plain Holm (1979) step-down adjusted p-values, in the original order.

    With p_(1) <= ... <= p_(m): p̃_(i) = min(1, max_{j<=i} (m − j + 1) p_(j)).
    Monotone in the raw p, >= raw p, capped at 1. Not Holm–Šidák (statsmodels'
    ``multipletests`` default ``"hs"``); equals ``multipletests(method="holm")``.
    Ties in the raw p get equal adjusted values.
    """
    p = as_float_vector(pvalues, "pvalues")
    if np.any((p < 0) | (p > 1)):
        raise ValueError(f"pvalues must lie in [0, 1], got {p.tolist()}")
    m = p.size
    order = np.argsort(p, kind="stable")
    stepped = np.minimum(1.0, (m - np.arange(m)) * p[order])
    adj_sorted = np.maximum.accumulate(stepped)
    out = np.empty(m)
    out[order] = adj_sorted
    return out


# --------------------------------------------------------------------------- Wilson
def wilson_interval(k: int, n: int, confidence: float = 0.95) -> tuple[float, float]:
    """Wilson score interval for a binomial proportion k/n, clipped to [0, 1].

    center = (k + z²/2) / (n + z²), half-width = z / (n + z²) · sqrt(k (n − k) / n + z²/4),
    z = Φ⁻¹((1 + confidence)/2). The bounds are exactly 0 for k = 0 and exactly 1 for
    k = n (the formula's value up to round-off), so the interval always contains k/n.
    """
    confidence = check_confidence(confidence)
    for name, v in (("k", k), ("n", n)):
        if isinstance(v, bool) or not float(v).is_integer():
            raise ValueError(f"{name} must be an integer count, got {v!r}")
    k, n = int(k), int(n)
    if n <= 0:
        raise ValueError(f"n must be positive, got n = {n}")
    if not 0 <= k <= n:
        raise ValueError(f"k must lie in [0, n], got k = {k}, n = {n}")
    z = float(ndtri(0.5 + confidence / 2.0))
    z2 = z * z
    center = (k + z2 / 2.0) / (n + z2)
    half = z / (n + z2) * math.sqrt(k * (n - k) / n + z2 / 4.0)
    low = 0.0 if k == 0 else min(max(center - half, 0.0), k / n)
    high = 1.0 if k == n else max(min(center + half, 1.0), k / n)
    return float(low), float(high)


# --------------------------------------------------------------------------- ladders
def median_bootstrap_ci(differences, n_resamples: int = 10_000, confidence: float = 0.95,
                        seed: int | None = 0) -> tuple[float, float]:
    """Percentile bootstrap interval of the median paired difference
    (mechanism ladders, paper Sec. V)."""
    return median_bootstrap(differences, n_resamples, confidence, seed).interval
