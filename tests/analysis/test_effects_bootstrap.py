"""Session-equal effect, two-level cluster bootstrap and LOSO (paper Sec. IV;
docs/statistics.md)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from analysis.stats import (
    cluster_bootstrap,
    cluster_bootstrap_ci,
    loso_consistent,
    loso_means,
    session_equal_effect,
)


# ------------------------------------------------------------------ effect
def test_session_equal_not_pooled():
    # session 1: 1 pair, difference 1; session 2: 3 pairs, differences 0
    a = [1, 0, 0, 0]
    b = [0, 0, 0, 0]
    s = ["s1", "s2", "s2", "s2"]
    res = session_equal_effect(a, b, s)
    assert res.effect == 0.5                     # pooled mean would be 0.25
    assert isinstance(res.by_session, pd.Series)
    assert res.by_session.to_dict() == {"s1": 1.0, "s2": 0.0}
    assert res.n_pairs.to_dict() == {"s1": 1, "s2": 3}
    assert res.n_sessions == 2


def test_by_session_index_is_labels_sorted():
    res = session_equal_effect([1, 1, 0, 1], [0, 0, 0, 1], [3, 1, 3, 2])
    assert list(res.by_session.index) == [1, 2, 3]
    np.testing.assert_allclose(res.by_session.to_numpy(), [1.0, 0.0, 0.5])


@settings(max_examples=100, deadline=None)
@given(st.lists(st.tuples(st.integers(0, 5), st.floats(-5, 5), st.floats(-5, 5)),
                min_size=2, max_size=40))
def test_effect_is_mean_of_session_means(rows):
    df = pd.DataFrame(rows, columns=["s", "a", "b"])
    if df["s"].nunique() < 2:
        return
    res = session_equal_effect(df["a"], df["b"], df["s"])
    ref = (df["a"] - df["b"]).groupby(df["s"]).mean()
    np.testing.assert_allclose(res.by_session.to_numpy(), ref.to_numpy(), atol=1e-12)
    assert res.effect == pytest.approx(ref.mean(), abs=1e-12)


# ------------------------------------------------------------------ bootstrap
def test_bootstrap_all_success_vs_all_failure_is_degenerate():
    s = np.repeat(np.arange(8), 3)
    assert cluster_bootstrap_ci(np.ones(24), np.zeros(24), s) == (1.0, 1.0)


def test_pairs_stay_whole():
    """a = b + 0.25 in every pair: any replicate that keeps pairs whole is 0.25 exactly;
    resampling arms apart would spread the interval by the (huge) spread of b."""
    rng = np.random.default_rng(3)
    b = rng.normal(0, 100, 24)
    s = np.repeat(np.arange(8), 3)
    lo, hi = cluster_bootstrap_ci(b + 0.25, b, s, n_resamples=2000)
    assert lo == pytest.approx(0.25, abs=1e-12)
    assert hi == pytest.approx(0.25, abs=1e-12)


def test_bootstrap_reproducible_and_seeded():
    rng = np.random.default_rng(4)
    a, b = rng.normal(size=24), rng.normal(size=24)
    s = np.repeat(np.arange(8), 3)
    assert cluster_bootstrap_ci(a, b, s, seed=11) == cluster_bootstrap_ci(a, b, s, seed=11)
    assert cluster_bootstrap_ci(a, b, s, seed=11) != cluster_bootstrap_ci(a, b, s, seed=12)


def test_two_level_moments():
    """The bootstrap distribution has the two-level moments.

    θ* = mean of S i.i.d. copies m_j: session s uniform, then the mean of R_s draws from
    its pairs, so E θ* = θ̂ and Var θ* = (Var_s d̄_s + mean_s σ²_s / R_s) / S (population
    variances). A sessions-only bootstrap would miss the within term, a pooled pair
    bootstrap would get a different between term.
    """
    rng = np.random.default_rng(5)
    r_s = np.array([2, 3, 3, 4, 3, 5])
    s = np.repeat(np.arange(r_s.size), r_s)
    d = rng.normal(0, 1.0, s.size) + np.repeat(rng.normal(0, 0.7, r_s.size), r_s)
    df = pd.DataFrame({"s": s, "d": d})
    means = df.groupby("s")["d"].mean()
    within = df.groupby("s")["d"].var(ddof=0) / pd.Series(r_s)
    var_theory = (means.var(ddof=0) + within.mean()) / r_s.size
    res = cluster_bootstrap(d, np.zeros_like(d), s, n_resamples=40_000, seed=1)
    assert res.estimate == pytest.approx(means.mean())
    se = np.sqrt(var_theory / 40_000)
    assert res.distribution.mean() == pytest.approx(means.mean(), abs=4 * se)
    assert res.distribution.var() == pytest.approx(var_theory, rel=0.04)
    between_only = means.var(ddof=0) / r_s.size
    assert abs(res.distribution.var() - between_only) > 0.1 * var_theory


def test_bootstrap_interval_is_percentile_of_distribution():
    rng = np.random.default_rng(6)
    a, b = rng.normal(1, 1, 24), rng.normal(0, 1, 24)
    s = np.repeat(np.arange(8), 3)
    res = cluster_bootstrap(a, b, s, n_resamples=5000, confidence=0.9, seed=2)
    assert res.interval == pytest.approx(tuple(np.quantile(res.distribution, [0.05, 0.95])))
    assert res.distribution.shape == (5000,)
    assert res.low <= res.estimate <= res.high


def test_bootstrap_chunking_does_not_change_result(monkeypatch):
    import analysis._resampling as r
    rng = np.random.default_rng(8)
    a, b = rng.normal(size=24), rng.normal(size=24)
    s = np.repeat(np.arange(8), 3)
    full = cluster_bootstrap(a, b, s, n_resamples=3000, seed=5)
    monkeypatch.setattr(r, "CHUNK_ELEMENTS", 24 * 1000)      # chunks of 1000 replicates
    chunked = cluster_bootstrap(a, b, s, n_resamples=3000, seed=5)
    assert full.distribution.shape == chunked.distribution.shape
    # different draw blocks -> different replicates, but the same distribution
    assert abs(full.distribution.mean() - chunked.distribution.mean()) < 0.05


# ------------------------------------------------------------------ LOSO
@pytest.mark.parametrize("d, expected", [
    ([1.0, 1.0, 1.0], True),
    ([-0.5, -1.0, -0.2], True),
    ([3.0, -1.0, -1.0], False),        # leaving out 3 flips the sign
    ([1.0, -1.0], False),              # full mean zero
    ([2.0, -1.0, -1.0, 1.0], False),   # leaving out the last gives exactly zero
    ([0.1, 0.2, -0.3, 0.5], False),    # 0.1 + 0.2 - 0.3 = 5.6e-17 in floats: a zero
    ([1.0, 0.0, 0.0, 0.0], False),
    ([1.0, 1.0, 0.0, 0.0], True),
])
def test_loso(d, expected):
    assert loso_consistent(d) is expected


def test_loso_means():
    np.testing.assert_allclose(loso_means([1.0, 2.0, 3.0]), [2.5, 2.0, 1.5])


# ------------------------------------------------------------------ bad input
@pytest.mark.parametrize("fn", [session_equal_effect, cluster_bootstrap_ci])
@pytest.mark.parametrize("a, b, s, msg", [
    ([1, 0, 1], [0, 0], [1, 2, 2], "equal length"),
    ([], [], [], "at least 1"),
    ([1, np.nan], [0, 0], [1, 2], "NaN"),
    ([1, 0], [0, np.nan], [1, 2], "NaN"),
    ([1, 0, 1], [0, 0, 0], [1, 1, 1], "at least S = 2"),
    ([1, 0, 1], [0, 0, 0], [1, 2], "3 paired outcomes"),
    ([1, 0, 1], [0, 0, 0], [1, None, 2], "missing labels"),
    ([1, 0, 1], [0, 0, 0], pd.Categorical([1, 2, 2], categories=[1, 2, 3]), "empty session"),
])
def test_paired_bad_input(fn, a, b, s, msg):
    with pytest.raises(ValueError, match=msg):
        fn(a, b, s)


def test_bootstrap_bad_parameters():
    s = np.repeat(np.arange(3), 2)
    with pytest.raises(ValueError, match="n_resamples"):
        cluster_bootstrap_ci(np.ones(6), np.zeros(6), s, n_resamples=0)
    with pytest.raises(ValueError, match="confidence"):
        cluster_bootstrap_ci(np.ones(6), np.zeros(6), s, confidence=95)


@pytest.mark.parametrize("d, msg", [([1.0], "S = 2"), ([1.0, np.nan], "NaN")])
def test_loso_bad_input(d, msg):
    with pytest.raises(ValueError, match=msg):
        loso_consistent(d)


loso_effects = st.lists(
    st.one_of(st.floats(-5, 5, allow_nan=False, allow_subnormal=False),
              st.sampled_from([0.0, 1 / 3, -1 / 3, 1.0, 0.1, 0.2, -0.3])),
    min_size=2, max_size=12)


@settings(max_examples=200, deadline=None)
@given(loso_effects, st.randoms(use_true_random=False), st.integers(0, 3))
def test_loso_invariant_to_order_and_zero_effects(d, rnd, n_zero):
    shuffled = list(d) + [0.0] * n_zero
    rnd.shuffle(shuffled)
    assert loso_consistent(shuffled) == loso_consistent(d)
    nonzero = [x for x in d if x != 0.0]
    if len(nonzero) >= 2:
        assert loso_consistent(nonzero) == loso_consistent(d)


@settings(max_examples=200, deadline=None)
@given(loso_effects)
def test_loso_matches_definition_away_from_zero(d):
    """Against the plain definition with means, when no mean is near zero."""
    d = np.asarray(d)
    full, loo = d.mean(), loso_means(d)
    if min(abs(full), np.min(np.abs(loo))) > 1e-6:
        assert loso_consistent(d) == bool(np.all(np.sign(loo) == np.sign(full)))
