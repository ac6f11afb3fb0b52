"""Paired one-sample rank and sign tests for mechanism ladders (paper Sec. V
"Holm-adjusted one-sided Wilcoxon", "sign-test p").

- Wilcoxon signed-rank: zeros dropped (Wilcox's method, scipy's default
  ``zero_method="wilcox"``), ranks of |d| with average ranks for ties, statistic
  W+ = sum of the ranks of the positive differences. The p-value is exact: without ties
  it is scipy's ``wilcoxon(..., method="exact")``; with ties scipy's exact table is not
  exact (scipy documents this and switches to a permutation test), so the exact
  conditional null of W+ given the tie pattern is computed here by a small dynamic
  programme over the doubled (integer) average ranks -- each nonzero rank enters W+
  with probability 1/2 independently.
- Sign test: ``scipy.stats.binomtest(#positive, #nonzero, 0.5)``, zeros dropped.

All differences zero (no information): p = 1 for both tests.

``scipy.stats`` is imported by the first test, not with this module: it is a second of
CPU per process, and most of a profile's statistics jobs never run a rank test.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._checks import as_float_vector, check_alternative


@dataclass(frozen=True)
class WilcoxonResult:
    """Exact Wilcoxon signed-rank test of paired differences.

    ``statistic`` is W+ (sum of ranks of positive differences after dropping zeros),
    ``n_nonzero``/``n_zero`` the counts used/dropped, ``method`` ``"exact"`` (scipy, no
    ties) or ``"exact-conditional"`` (ties present, DP over the tie pattern).
    """

    statistic: float
    pvalue: float
    n_nonzero: int
    n_zero: int
    alternative: str
    method: str


@dataclass(frozen=True)
class SignTestResult:
    """Exact sign test: ``k_positive`` of ``n_nonzero`` nonzero differences positive."""

    k_positive: int
    n_nonzero: int
    n_zero: int
    pvalue: float
    alternative: str


def _conditional_wplus_pmf(doubled_ranks: np.ndarray) -> np.ndarray:
    """pmf of 2·W+ over 0..sum(doubled_ranks) under independent fair signs."""
    pmf = np.zeros(int(doubled_ranks.sum()) + 1)
    pmf[0] = 1.0
    top = 0
    for r in doubled_ranks.astype(int):
        new = 0.5 * pmf[: top + r + 1]
        new[r:] += 0.5 * pmf[: top + 1]
        top += r
        pmf[: top + 1] = new
    return pmf


def wilcoxon_exact(differences, alternative: str = "greater") -> WilcoxonResult:
    """Exact Wilcoxon signed-rank test of paired differences d = y_A − y_B.

    ``greater`` tests whether d tends to be positive (large W+). Two-sided p is twice
    the smaller one-sided p, capped at 1 (scipy's convention).
    """
    d = as_float_vector(differences, "differences", min_len=1)
    alternative = check_alternative(alternative)
    nz = d[d != 0.0]
    n_zero = int(d.size - nz.size)
    if nz.size == 0:
        return WilcoxonResult(0.0, 1.0, 0, n_zero, alternative, "exact")
    from scipy import stats  # deferred: a second of CPU, paid only by a rank test

    ranks = stats.rankdata(np.abs(nz), method="average")
    w_plus = float(ranks[nz > 0].sum())
    has_ties = np.unique(np.abs(nz)).size < nz.size
    if not has_ties:
        res = stats.wilcoxon(nz, alternative=alternative, method="exact")
        pvalue = float(res.pvalue)  # (scipy's two-sided statistic is min(W+, W-))
        return WilcoxonResult(w_plus, pvalue, int(nz.size), n_zero, alternative, "exact")
    doubled = np.rint(2.0 * ranks).astype(np.int64)
    pmf = _conditional_wplus_pmf(doubled)
    w2 = int(np.rint(2.0 * w_plus))
    p_greater = float(pmf[w2:].sum())
    p_less = float(pmf[: w2 + 1].sum())
    if alternative == "greater":
        pvalue = p_greater
    elif alternative == "less":
        pvalue = p_less
    else:
        pvalue = min(1.0, 2.0 * min(p_greater, p_less))
    return WilcoxonResult(w_plus, min(pvalue, 1.0), int(nz.size), n_zero, alternative,
                          "exact-conditional")


def sign_test(differences, alternative: str = "greater") -> SignTestResult:
    """Exact sign test of paired differences (zeros dropped) via scipy.stats.binomtest."""
    d = as_float_vector(differences, "differences", min_len=1)
    alternative = check_alternative(alternative)
    k = int(np.sum(d > 0))
    n = int(np.sum(d != 0))
    if n == 0:
        return SignTestResult(k, n, int(d.size), 1.0, alternative)
    from scipy import stats  # deferred: a second of CPU, paid only by a sign test

    pvalue = float(stats.binomtest(k, n, 0.5, alternative=alternative).pvalue)
    return SignTestResult(k, n, int(d.size - n), pvalue, alternative)
