"""Mechanism-ladder tests (paper Sec. V): exact Wilcoxon signed-rank, sign test, bootstrap CI
of the median paired difference; against scipy and an exact enumeration."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import stats

from analysis.stats import (
    median_bootstrap,
    median_bootstrap_ci,
    sign_test,
    wilcoxon_exact,
)


def brute_force_wilcoxon(d, alternative):
    """Exact conditional p by enumerating all sign vectors over the nonzero |d|."""
    nz = np.asarray([x for x in d if x != 0.0])
    ranks = stats.rankdata(np.abs(nz))
    w_obs = ranks[nz > 0].sum()
    ws = np.array([ranks[np.array(e) > 0].sum()
                   for e in itertools.product((1, -1), repeat=nz.size)])
    pg, pl = np.mean(ws >= w_obs - 1e-9), np.mean(ws <= w_obs + 1e-9)
    return {"greater": pg, "less": pl, "two-sided": min(1.0, 2 * min(pg, pl))}[alternative]


@pytest.mark.parametrize("alternative", ["greater", "less", "two-sided"])
@pytest.mark.parametrize("n", [3, 6, 10, 20, 30])
def test_wilcoxon_against_scipy_exact_without_ties(alternative, n):
    rng = np.random.default_rng(n)
    for _ in range(5):
        d = rng.normal(0.3, 1.0, n)
        res = wilcoxon_exact(d, alternative)
        ref = stats.wilcoxon(d, alternative=alternative, method="exact")
        assert res.method == "exact"
        assert res.pvalue == pytest.approx(ref.pvalue, rel=1e-12)
        if alternative != "two-sided":
            assert res.statistic == pytest.approx(ref.statistic)


@pytest.mark.parametrize("alternative", ["greater", "less", "two-sided"])
def test_wilcoxon_with_ties_and_zeros_is_exact(alternative):
    rng = np.random.default_rng(1)
    for _ in range(20):
        d = rng.integers(-3, 5, size=rng.integers(3, 12)).astype(float)
        if not np.any(d):
            continue
        res = wilcoxon_exact(d, alternative)
        assert res.pvalue == pytest.approx(brute_force_wilcoxon(d, alternative), abs=1e-12)
        assert res.n_zero == int(np.sum(d == 0))


def test_wilcoxon_ties_against_scipy_permutation():
    d = np.array([1.0, 2.0, 2.0, 3.0, -1.0, 4.0, 0.0, 2.0])
    res = wilcoxon_exact(d, "greater")
    ref = stats.wilcoxon(d, alternative="greater", zero_method="wilcox",
                         method=stats.PermutationMethod(n_resamples=np.inf))
    assert res.method == "exact-conditional"
    assert res.pvalue == pytest.approx(ref.pvalue, abs=1e-12)


def test_wilcoxon_hand_case():
    # all 10 positive, distinct: W+ = 55, p = 1/1024
    res = wilcoxon_exact(np.arange(1.0, 11.0), "greater")
    assert (res.statistic, res.pvalue, res.n_nonzero) == (55.0, 1 / 1024, 10)
    assert wilcoxon_exact(np.zeros(4)).pvalue == 1.0


@pytest.mark.parametrize("alternative", ["greater", "less", "two-sided"])
def test_sign_test_against_binomtest(alternative):
    rng = np.random.default_rng(2)
    for _ in range(20):
        d = rng.integers(-2, 4, size=15).astype(float)
        res = sign_test(d, alternative)
        k, n = int(np.sum(d > 0)), int(np.sum(d != 0))
        assert (res.k_positive, res.n_nonzero) == (k, n)
        assert res.pvalue == stats.binomtest(k, n, 0.5, alternative=alternative).pvalue


def test_sign_test_hand_case():
    assert sign_test(np.ones(10), "greater").pvalue == 1 / 1024
    assert sign_test([0.0, 0.0]).pvalue == 1.0


@settings(max_examples=100, deadline=None)
@given(st.lists(st.integers(-5, 5).map(float), min_size=1, max_size=25),
       st.sampled_from(["greater", "less", "two-sided"]))
def test_rank_p_values_in_unit_interval(d, alternative):
    for res in (wilcoxon_exact(d, alternative), sign_test(d, alternative)):
        assert 0.0 < res.pvalue <= 1.0


def test_median_bootstrap():
    rng = np.random.default_rng(3)
    d = rng.normal(2.0, 1.0, 30)
    res = median_bootstrap(d, n_resamples=4000, seed=1)
    assert res.estimate == np.median(d)
    assert res.low < res.estimate < res.high
    assert median_bootstrap_ci(d, n_resamples=4000, seed=1) == res.interval
    assert median_bootstrap_ci(np.full(5, 0.7)) == (0.7, 0.7)
    assert np.all((res.distribution >= d.min()) & (res.distribution <= d.max()))


@pytest.mark.parametrize("fn", [wilcoxon_exact, sign_test])
def test_rank_bad_input(fn):
    with pytest.raises(ValueError, match="NaN"):
        fn([1.0, np.nan])
    with pytest.raises(ValueError, match="at least 1"):
        fn([])
    with pytest.raises(ValueError, match="alternative"):
        fn([1.0, 2.0], "up")


def test_median_bootstrap_bad_input():
    with pytest.raises(ValueError, match="at least 2"):
        median_bootstrap_ci([1.0])
