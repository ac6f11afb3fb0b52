"""Exact sign-flip test (paper Sec. IV) against hand cases, an exact rational enumeration,
scipy.stats.permutation_test, and properties."""

from __future__ import annotations

import itertools
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import stats

from analysis.stats import sign_flip_count, sign_flip_test


def scipy_sign_flip(d, alternative):
    """Reference: one-sample sign flip in scipy (statistic on a single sample)."""
    res = stats.permutation_test((np.asarray(d, float),), lambda x, axis: np.sum(x, axis=axis),
                                 permutation_type="samples", n_resamples=np.inf,
                                 alternative=alternative, vectorized=True)
    return res.pvalue


def exact_fraction_p(strings, alternative="two-sided"):
    """Independent exact reference: enumerate all sign vectors in rational arithmetic."""
    fr = [Fraction(s) for s in strings]
    t = sum(fr)
    count = 0
    for eps in itertools.product((1, -1), repeat=len(fr)):
        x = sum(e * v for e, v in zip(eps, fr, strict=True))
        if alternative == "two-sided":
            count += abs(x) >= abs(t)
        elif alternative == "greater":
            count += x >= t
        else:
            count += x <= t
    return count / 2 ** len(fr)


# ------------------------------------------------------------------ hand cases
def test_s8_all_positive():
    d = np.ones(8)
    assert sign_flip_test(d) == 2 / 256 == 0.0078125
    assert sign_flip_test(d, "greater") == 1 / 256
    assert sign_flip_test(d, "less") == 1.0


def test_s8_all_negative():
    d = -np.linspace(0.2, 1.0, 8)
    assert sign_flip_test(d, "less") == 1 / 256
    assert sign_flip_test(d, "greater") == 1.0
    assert sign_flip_test(d) == 2 / 256


def test_s4_two_sided():
    assert sign_flip_test([0.5, 1.0, 1 / 3, 2 / 3]) == 0.125


def test_one_negative_session():
    # |Σεd| >= |T| = 6: all-plus, and flipping the -1 or any single +1 ... hand count
    d = [1.0] * 7 + [-1.0]
    # sums of eight ±1 with |sum| >= 6: 1 + 8 per tail -> 18 / 256
    assert sign_flip_test(d) == 18 / 256


def test_all_zero_effects_give_one():
    assert sign_flip_test(np.zeros(5)) == 1.0
    assert sign_flip_test(np.zeros(5), "greater") == 1.0
    assert sign_flip_test(np.zeros(5), "less") == 1.0


def test_count_and_total():
    assert sign_flip_count([1.0, 2.0, 3.0]) == (2, 8)
    assert sign_flip_count([1.0, 2.0, 3.0], "greater") == (1, 8)


# ------------------------------------------------------------------ ties
TIE_CASES = [
    ["-0.9", "1.1", "-0.1", "0.9", "-0.4", "-1.1"],
    ["0.2", "1.1", "0.7", "-0.9", "-0.4", "-0.3"],
    ["-0.3", "0.4", "0.7", "0.2", "0.1"],
    ["-0.1", "-0.2", "0.1", "0.2"],          # T = 0 exactly in R, 5.6e-17 in floats
    ["1.1", "0.4", "-0.3", "-1.1", "-0.1"],
]


@pytest.mark.parametrize("strings", TIE_CASES)
@pytest.mark.parametrize("alternative", ["two-sided", "greater", "less"])
def test_ties_match_exact_rational_enumeration(strings, alternative):
    d = np.array([float(s) for s in strings])
    assert sign_flip_test(d, alternative) == exact_fraction_p(strings, alternative)


def test_naive_float_comparison_would_be_wrong():
    """The tie case the tolerance exists for: naive |Σεd| >= |T| undercounts."""
    strings = TIE_CASES[2]
    d = np.array([float(s) for s in strings])
    t = d.sum()
    naive = np.mean([abs(np.dot(e, d)) >= abs(t)
                     for e in itertools.product((1, -1), repeat=d.size)])
    exact = exact_fraction_p(strings)
    assert naive != exact
    assert sign_flip_test(d) == exact == 0.3125


def test_binary_session_effects_lattice():
    """Session effects of binary outcomes with R_s = 3 are multiples of 1/3."""
    rng = np.random.default_rng(7)
    for _ in range(40):
        k = rng.integers(-3, 4, size=rng.integers(2, 9))
        strings = [str(Fraction(int(v), 3)) for v in k]
        d = np.array([v / 3 for v in k])
        for alt in ("two-sided", "greater", "less"):
            assert sign_flip_test(d, alt) == exact_fraction_p(strings, alt)


# ------------------------------------------------------------------ against scipy
@pytest.mark.parametrize("alternative", ["two-sided", "greater", "less"])
@pytest.mark.parametrize("s", [2, 3, 5, 8, 11])
def test_against_scipy_permutation_test(alternative, s):
    rng = np.random.default_rng(100 + s)
    for _ in range(5):
        d = rng.normal(0.3, 1.0, size=s)
        assert sign_flip_test(d, alternative) == pytest.approx(
            scipy_sign_flip(d, alternative), abs=1e-12)


def test_s16_against_brute_force_matrix():
    rng = np.random.default_rng(16)
    d = rng.normal(0.4, 1.0, size=16)
    signs = 1 - 2 * ((np.arange(2 ** 16)[:, None] >> np.arange(16)) & 1)
    sums = signs @ d
    t = d.sum()
    assert sign_flip_test(d) == pytest.approx(np.mean(np.abs(sums) >= abs(t) - 1e-12))
    assert sign_flip_test(d, "greater") == pytest.approx(np.mean(sums >= t - 1e-12))
    assert sign_flip_test(d, "less") == pytest.approx(np.mean(sums <= t + 1e-12))


# ------------------------------------------------------------------ properties
effects = st.lists(
    st.one_of(st.floats(-10, 10, allow_nan=False, allow_subnormal=False),
              st.sampled_from([0.0, 1 / 3, -1 / 3, 2 / 3, 1.0, -1.0])),
    min_size=2, max_size=12)


@settings(max_examples=150, deadline=None)
@given(effects, st.sampled_from(["two-sided", "greater", "less"]))
def test_p_in_unit_interval(d, alternative):
    p = sign_flip_test(d, alternative)
    assert 2.0 ** -len(d) <= p <= 1.0


def test_order_invariant_at_the_tie_edge():
    """A signed sum exactly one tie tolerance from T (flipping the 1e-9 effect moves the sum
    by 2e-9 = 1e-9 · Σ|d|) fell on either side of the edge depending on session order
    before the effects were sorted (found by the property test below)."""
    d = [2 / 3, 1 / 3, 1 / 3, 1 / 3, 1e-9, -1 / 3]
    reordered = [1 / 3, 1 / 3, 2 / 3, 1 / 3, 1e-9, -1 / 3]
    assert sign_flip_test(reordered) == sign_flip_test(d)


@settings(max_examples=150, deadline=None)
@given(effects, st.randoms(use_true_random=False))
def test_invariant_to_session_order(d, rnd):
    shuffled = list(d)
    rnd.shuffle(shuffled)
    for alt in ("two-sided", "greater", "less"):
        assert sign_flip_test(shuffled, alt) == sign_flip_test(d, alt)


@settings(max_examples=150, deadline=None)
@given(effects, st.integers(1, 4))
def test_invariant_to_zero_effects(d, n_zero):
    """A zero effect doubles count and 2^S: p is exactly unchanged (adding or dropping)."""
    padded = list(d) + [0.0] * n_zero
    for alt in ("two-sided", "greater", "less"):
        assert sign_flip_test(padded, alt) == sign_flip_test(d, alt)
    nonzero = [x for x in d if x != 0.0]
    if len(nonzero) >= 2:
        assert sign_flip_test(nonzero) == sign_flip_test(d)


@settings(max_examples=150, deadline=None)
@given(effects)
def test_two_sided_is_twice_the_smaller_one_sided(d):
    """The null of Σ ε d is symmetric: two-sided = min(1, 2 min(p_greater, p_less))."""
    pg, pl = sign_flip_test(d, "greater"), sign_flip_test(d, "less")
    assert pg + pl >= 1.0
    assert sign_flip_test(d) == min(1.0, 2 * min(pg, pl))


@settings(max_examples=100, deadline=None)
@given(effects)
def test_negation_swaps_alternatives(d):
    neg = [-x for x in d]
    assert sign_flip_test(neg, "greater") == sign_flip_test(d, "less")
    assert sign_flip_test(neg) == sign_flip_test(d)


# ------------------------------------------------------------------ bad input
@pytest.mark.parametrize("bad, msg", [
    ([1.0], "at least S = 2"),
    ([], "at least"),
    ([1.0, np.nan, 2.0], "NaN"),
    ([1.0, np.inf], "NaN or infinite"),
    ([[1.0, 2.0], [3.0, 4.0]], "one-dimensional"),
    (np.ones(41), "S <= 40"),
    (["a", "b"], "numeric"),
])
def test_bad_input(bad, msg):
    with pytest.raises(ValueError, match=msg):
        sign_flip_test(bad)


def test_bad_alternative():
    with pytest.raises(ValueError, match="alternative must be one of"):
        sign_flip_test([1.0, 2.0], "bigger")


def test_where_scipys_relative_tolerance_miscounts():
    """T = 0 exactly, -2.8e-17 in floats: scipy's 100·eps·|T| tolerance is ~0 and
    misses ties that ours (scale Σ|d|) catches; the rational reference decides.
    (Pins scipy 1.17 behaviour: if a scipy upgrade fixes it, drop the last line.)"""
    strings = ["-0.1", "-0.2", "0.1", "0.2"]
    d = np.array([float(s) for s in strings])
    assert exact_fraction_p(strings) == 1.0 == sign_flip_test(d)
    assert scipy_sign_flip(d, "two-sided") == 0.875
