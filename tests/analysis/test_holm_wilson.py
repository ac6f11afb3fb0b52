"""Holm step-down and Wilson intervals (plain Holm, not Holm–Šidák; Wilson
clipped to [0, 1]) against statsmodels, hand cases and
properties."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from statsmodels.stats.multitest import multipletests
from statsmodels.stats.proportion import proportion_confint

from analysis.stats import holm, wilson_interval


# ------------------------------------------------------------------ Holm
def test_holm_hand_case():
    np.testing.assert_allclose(holm([0.01, 0.04, 0.03, 0.5]), [0.04, 0.09, 0.09, 0.5])


def test_holm_paper_boundary_family():
    """Paper Sec. V: three boundary contrasts at 2/256 each -> Holm 3 * 2/256 = 0.0234."""
    np.testing.assert_allclose(holm([2 / 256] * 3), [0.0234375] * 3)
    np.testing.assert_allclose(holm([2 / 256] * 2), [0.015625] * 2)


def test_holm_is_not_holm_sidak():
    p = [0.01, 0.02, 0.03]
    hs = multipletests(p, method="hs")[1]
    assert not np.allclose(holm(p), hs)
    np.testing.assert_allclose(holm(p), multipletests(p, method="holm")[1])


@pytest.mark.parametrize("m", [1, 2, 3, 5, 10, 30])
def test_holm_against_statsmodels(m):
    rng = np.random.default_rng(m)
    for _ in range(6):  # multipletests costs ~30 ms a call
        p = rng.uniform(0, 1, m) ** 3
        if m > 2:
            p[1] = p[0]  # a tie
        np.testing.assert_allclose(holm(p), multipletests(p, method="holm")[1],
                                   rtol=0, atol=1e-15)


pvals = st.lists(st.floats(0, 1, allow_nan=False), min_size=1, max_size=20)


@settings(max_examples=200, deadline=None)
@given(pvals)
def test_holm_properties(p):
    adj = holm(p)
    p = np.asarray(p)
    assert adj.shape == p.shape
    assert np.all(adj >= p)
    assert np.all(adj <= 1.0)
    order = np.argsort(p, kind="stable")
    assert np.all(np.diff(adj[order]) >= 0)          # monotone in the raw p
    # same raw p -> same adjusted p
    for v in np.unique(p):
        assert np.unique(adj[p == v]).size == 1


def test_holm_bad_input():
    with pytest.raises(ValueError, match=r"in \[0, 1\]"):
        holm([0.5, 1.2])
    with pytest.raises(ValueError, match="NaN"):
        holm([0.5, np.nan])
    with pytest.raises(ValueError, match="at least 1"):
        holm([])


# ------------------------------------------------------------------ Wilson
def test_wilson_hand_cases():
    lo, hi = wilson_interval(0, 24)
    assert lo == 0.0
    assert hi == pytest.approx(0.13797620467498, abs=1e-12)
    lo, hi = wilson_interval(24, 24)
    assert (lo, hi) == (pytest.approx(0.86202379532502, abs=1e-12), 1.0)


@pytest.mark.parametrize("confidence", [0.9, 0.95, 0.99])
def test_wilson_against_statsmodels(confidence):
    for n in (1, 2, 3, 10, 24, 30, 115, 300):
        for k in range(n + 1):
            lo, hi = wilson_interval(k, n, confidence)
            rlo, rhi = proportion_confint(k, n, alpha=1 - confidence, method="wilson")
            assert lo == pytest.approx(max(rlo, 0.0), abs=1e-12)
            assert hi == pytest.approx(min(rhi, 1.0), abs=1e-12)


@settings(max_examples=300, deadline=None)
@given(st.integers(1, 2000).flatmap(lambda n: st.tuples(st.integers(0, n), st.just(n))),
       st.sampled_from([0.5, 0.8, 0.9, 0.95, 0.99, 0.999]))
def test_wilson_contains_k_over_n(kn, confidence):
    k, n = kn
    lo, hi = wilson_interval(k, n, confidence)
    assert 0.0 <= lo <= k / n <= hi <= 1.0


@pytest.mark.parametrize("args, msg", [
    ((3, 0), "n must be positive"),
    ((5, 4), r"k must lie in \[0, n\]"),
    ((-1, 4), r"k must lie in \[0, n\]"),
    ((1.5, 4), "integer count"),
    ((1, 4, 1.0), "confidence"),
])
def test_wilson_bad_input(args, msg):
    with pytest.raises(ValueError, match=msg):
        wilson_interval(*args)
