"""Bootstrap intervals (paper Sec. IV "two-level cluster bootstrap" and
Sec. V "bootstrap 95 % CI" of median paired differences).

Layout after scipy.stats ``_resampling.py``: ``_*_iv`` validates, a vectorised core
draws all resamples in chunks, a frozen result object carries the interval and the
bootstrap distribution.

Random numbers: ``numpy.random.default_rng(seed)`` (PCG64); for each chunk of
resamples the session draws are made first, then the within-session pair draws, so a
given (seed, n_resamples, chunk size) reproduces bit for bit. The chunk size is fixed
in code (:data:`CHUNK_ELEMENTS`), not derived from the machine.

Percentile interval: ``numpy.quantile`` (default 'linear' method) of the bootstrap
distribution at (1 − c)/2 and (1 + c)/2.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._checks import (
    as_float_vector,
    check_confidence,
    check_n_resamples,
    paired_inputs,
)

#: Upper bound on array elements drawn per chunk (memory bound, fixed for reproducibility).
CHUNK_ELEMENTS = 1 << 21


@dataclass(frozen=True)
class BootstrapResult:
    """Percentile bootstrap interval.

    Attributes: ``estimate`` (the statistic on the data), ``low``/``high`` (percentile
    interval), ``confidence``, ``n_resamples``, ``seed``, ``distribution`` (the
    n_resamples bootstrap replicates, in draw order).
    """

    estimate: float
    low: float
    high: float
    confidence: float
    n_resamples: int
    seed: int | None
    distribution: np.ndarray

    @property
    def interval(self) -> tuple[float, float]:
        """``(low, high)``."""
        return (self.low, self.high)


def percentile_interval(dist: np.ndarray, confidence: float) -> tuple[float, float]:
    lo, hi = np.quantile(dist, [(1.0 - confidence) / 2.0, (1.0 + confidence) / 2.0])
    return float(lo), float(hi)


def cluster_replicates(d: np.ndarray, r_s: np.ndarray, n_resamples: int,
                       rng: np.random.Generator) -> np.ndarray:
    """θ* of ``n_resamples`` two-level cluster-bootstrap replicates.

    ``d`` holds the paired differences grouped by session (session 0's R_0 values first,
    then session 1's, ...), ``r_s`` the R_s. One replicate draws S sessions with
    replacement, then R_s pairs with replacement within every drawn copy; θ* is the mean
    over the S copies of the copy's mean. Per chunk the session indices are drawn first,
    then the pair indices, from ``rng``.
    """
    n_sessions = r_s.size
    offsets = np.concatenate(([0], np.cumsum(r_s)[:-1]))
    r_max = int(r_s.max())
    cols = np.arange(r_max)
    per_rep = n_sessions * r_max
    chunk = max(1, CHUNK_ELEMENTS // per_rep)
    dist = np.empty(n_resamples)
    for start in range(0, n_resamples, chunk):
        n = min(chunk, n_resamples - start)
        s_idx = rng.integers(0, n_sessions, size=(n, n_sessions))
        r_draw = r_s[s_idx]                                   # (n, S)
        pick = rng.integers(0, r_draw[..., None], size=(n, n_sessions, r_max))
        mask = cols < r_draw[..., None]                       # (n, S, r_max)
        vals = d[offsets[s_idx][..., None] + np.where(mask, pick, 0)]
        copy_means = np.where(mask, vals, 0.0).sum(axis=-1) / r_draw
        dist[start:start + n] = copy_means.mean(axis=-1)
    return dist


def cluster_bootstrap(a, b, session, n_resamples: int = 10_000, confidence: float = 0.95,
                      seed: int | None = 0) -> BootstrapResult:
    """Two-level cluster bootstrap of the session-equal effect θ̂ (paper Sec. IV).

    One replicate: draw S sessions with replacement; within each drawn copy (a session
    drawn twice gives two independent copies) draw R_s pairs with replacement from that
    session's R_s pairs -- a pair (y_A, y_B) stays whole, arms are never resampled apart;
    θ* = mean over the S drawn copies of the mean paired difference. The interval is
    the percentile interval of the n_resamples replicates.

    Vectorised: a chunk of n replicates draws an (n, S) array of session indices and an
    (n, S, max R_s) array of pair indices (entries beyond R_s are masked).
    """
    a, b, codes, labels = paired_inputs(a, b, session)
    n_resamples = check_n_resamples(n_resamples)
    confidence = check_confidence(confidence)
    order = np.argsort(codes, kind="stable")
    d = (a - b)[order]
    n_sessions = len(labels)
    r_s = np.bincount(codes, minlength=n_sessions)
    session_means = np.bincount(codes, weights=a - b, minlength=n_sessions) / r_s
    estimate = float(np.mean(session_means))
    dist = cluster_replicates(d, r_s, n_resamples, np.random.default_rng(seed))
    low, high = percentile_interval(dist, confidence)
    return BootstrapResult(estimate, low, high, confidence, n_resamples, seed, dist)


def median_bootstrap(differences, n_resamples: int = 10_000, confidence: float = 0.95,
                     seed: int | None = 0) -> BootstrapResult:
    """Percentile bootstrap of the median paired difference (mechanism
    ladders, paper Sec. V).

    One replicate: draw n paired differences with replacement, take the median.
    """
    d = as_float_vector(differences, "differences", min_len=2)
    n_resamples = check_n_resamples(n_resamples)
    confidence = check_confidence(confidence)
    rng = np.random.default_rng(seed)
    chunk = max(1, CHUNK_ELEMENTS // d.size)
    dist = np.empty(n_resamples)
    for start in range(0, n_resamples, chunk):
        n = min(chunk, n_resamples - start)
        idx = rng.integers(0, d.size, size=(n, d.size))
        dist[start:start + n] = np.median(d[idx], axis=1)
    low, high = percentile_interval(dist, confidence)
    return BootstrapResult(float(np.median(d)), low, high, confidence, n_resamples, seed, dist)
