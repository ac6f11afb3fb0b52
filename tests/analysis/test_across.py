"""Contrasts across independent terms (analysis.across; docs/statistics.md, contrasts across
conditions): estimate, session tuples and their exact Wilcoxon test against scipy and the
committed reference values, the per-condition two-level bootstrap against its known moments
and scipy.stats.bootstrap, and the LOSO check."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from scipy import stats

from analysis.across import (
    across_contrast,
    contrast_bootstrap,
    contrast_loso,
    session_tuples,
)
from analysis.stats import session_equal_effect

REF = json.loads((Path(__file__).parent / "reference" / "reference_values.json").read_text())
GLOBAL = {"v11_5": 0.5, "v12": 0.5, "v10": -0.5, "v13": -0.5}


def _samples(nested):
    """{condition: [[pair values of session 1], ...]} -> {condition: (d, session)}."""
    out = {}
    for c, sessions in nested.items():
        d = [x for values in sessions for x in values]
        labels = [s + 1 for s, values in enumerate(sessions) for _ in values]
        out[c] = (np.array(d), np.array(labels))
    return out


def _ladder(mu, sessions=10, pairs=3, tau=1.0, sigma=1.0, seed=0):
    rng = np.random.default_rng(seed)
    return _samples({c: [list(m + rng.normal(0, tau) + rng.normal(0, sigma, pairs))
                         for _ in range(sessions)] for c, m in mu.items()})


@pytest.mark.parametrize("case", REF["across"],
                         ids=[f"{len(c['weights'])}c-{len(next(iter(c['samples'].values())))}"
                              f"s-{c['alternative']}" for c in REF["across"]])
def test_reference_tuples_effect_and_wilcoxon(case):
    res = across_contrast(_samples(case["samples"]), case["weights"], case["alternative"],
                             n_resamples=50, seed=1)
    np.testing.assert_allclose(res.tuples.to_numpy(), case["tuples"], rtol=0, atol=1e-12)
    assert res.effect == pytest.approx(case["effect"], abs=1e-12)
    assert res.test.pvalue == pytest.approx(case["p"], rel=1e-12)
    assert res.n_unmatched_sessions == 0


def test_effect_is_the_weighted_sum_of_session_equal_effects():
    samples = _ladder({"v10": 13.2, "v11_5": -1.35, "v12": -3.0, "v13": 13.25})
    res = across_contrast(samples, GLOBAL, "less", n_resamples=50)
    by_hand = sum(w * session_equal_effect(samples[c][0], 0 * samples[c][0],
                                           samples[c][1]).effect for c, w in GLOBAL.items())
    assert res.effect == pytest.approx(by_hand, abs=1e-12)
    assert res.tuples.mean() == pytest.approx(res.effect, abs=1e-12)   # equal S: same L̂
    assert list(res.term_effects) == list(GLOBAL)


def test_nuisance_shifts_that_leave_the_contrast_change_nothing():
    """Adding δ_c with Σ w_c δ_c = 0 (e.g. one constant everywhere) leaves L̂, the tuples
    and p unchanged: the test does not depend on the per-condition effects."""
    samples = _ladder({"v10": 5.0, "v11_5": 1.0, "v12": 3.0, "v13": 1.0}, seed=4)
    base = across_contrast(samples, GLOBAL, "less", n_resamples=50)
    for delta in ({"v10": 7, "v11_5": 7, "v12": 7, "v13": 7},
                  {"v10": 10, "v11_5": 4, "v12": 6, "v13": 0}):
        shifted = {c: (d + delta[c], s) for c, (d, s) in samples.items()}
        res = across_contrast(shifted, GLOBAL, "less", n_resamples=50)
        assert res.effect == pytest.approx(base.effect, abs=1e-9)
        np.testing.assert_allclose(res.tuples, base.tuples, atol=1e-9)
        assert res.test.pvalue == base.test.pvalue


def test_all_tuples_negative_give_the_smallest_p():
    samples = _ladder({"v10": 13.2, "v11_5": -1.35, "v12": -3.0, "v13": 13.25}, tau=0.2)
    res = across_contrast(samples, GLOBAL, "less", n_resamples=50)
    assert (res.tuples < 0).all()
    assert res.test.pvalue == 2.0 ** -10
    assert across_contrast(samples, GLOBAL, "two-sided", n_resamples=50).test.pvalue \
        == 2 * 2.0 ** -10


def test_a_session_without_partner_is_left_out_and_counted():
    samples = _ladder({"v12": -3.0, "v11_5": -1.35}, seed=2)
    d, s = samples["v12"]
    samples["v12"] = (d[s != 4], s[s != 4])
    res = across_contrast(samples, {"v12": 1, "v11_5": -1}, "less", n_resamples=50)
    assert list(res.tuples.index) == [1, 2, 3, 5, 6, 7, 8, 9, 10]
    assert res.n_unmatched_sessions == 1
    assert res.test.n_nonzero + res.test.n_zero == 9


def test_float_zeros_and_ties_of_the_tuples_are_exact_ones():
    """Binary-like session means (multiples of 1/3) give D_j that are 0 or tied in exact
    arithmetic; they are 0 and tied in the test too."""
    third = [[1, 0, 0], [1, 1, 0], [0, 0, 0], [1, 1, 1]]
    samples = _samples({"a": third, "b": [[1, 1, 0], [1, 0, 0], [0, 0, 0], [0, 1, 1]]})
    by = {c: session_equal_effect(d, 0 * d, s) for c, (d, s) in samples.items()}
    tuples, _ = session_tuples(by, {"a": 0.5, "b": -0.5})
    assert tuples.tolist() == pytest.approx([-1 / 6, 1 / 6, 0.0, 1 / 6])
    assert tuples.iloc[2] == 0.0
    assert len(set(np.abs(tuples.to_numpy()[[0, 1, 3]]))) == 1


def test_bootstrap_moments_are_the_sum_of_the_per_condition_ones():
    """E*L* = L̂ and Var*L* = Σ_c w_c² (Var_s d̄_{c,s} + mean_s σ²_{c,s}/R)/S (population
    variances): conditions resampled independently, each by sessions then pairs."""
    samples = _ladder({"v10": 13.2, "v11_5": -1.35, "v12": -3.0, "v13": 13.25}, seed=5)
    boot = contrast_bootstrap(samples, GLOBAL, n_resamples=40_000, seed=3)
    var = 0.0
    for c, w in GLOBAL.items():
        d, s = samples[c]
        groups = [d[s == k] for k in np.unique(s)]
        means = np.array([g.mean() for g in groups])
        within = np.mean([g.var() / g.size for g in groups])
        var += w * w * (means.var() + within) / len(groups)
    assert boot.distribution.mean() == pytest.approx(boot.estimate, abs=4 * np.sqrt(var / 40_000))
    assert boot.distribution.var() == pytest.approx(var, rel=0.03)


def test_bootstrap_streams_of_conditions_are_independent():
    """Two conditions with identical data and weights +1/−1: with shared random streams
    every replicate would be 0; independent streams give the variance of a difference."""
    samples = _ladder({"a": 1.0}, seed=6)
    twin = {"a": samples["a"], "b": samples["a"]}
    boot = contrast_bootstrap(twin, {"a": 1, "b": -1}, n_resamples=5000, seed=0)
    single = contrast_bootstrap({"a": samples["a"], "z": (0 * samples["a"][0],
                                                           samples["a"][1])},
                                {"a": 1, "z": -1}, n_resamples=5000, seed=0)
    assert boot.estimate == 0.0
    assert boot.distribution.var() == pytest.approx(2 * single.distribution.var(), rel=0.1)
    again = contrast_bootstrap(twin, {"a": 1, "b": -1}, n_resamples=5000, seed=0)
    np.testing.assert_array_equal(again.distribution, boot.distribution)


def test_bootstrap_interval_matches_scipy_with_one_pair_per_session():
    """With R = 1 the two-level bootstrap of each condition is the ordinary bootstrap of its
    session values, so scipy.stats.bootstrap over independent samples is a reference
    (different random streams: Monte Carlo tolerance)."""
    samples = _ladder({"v10": 13.2, "v11_5": -1.35, "v12": -3.0, "v13": 13.25}, pairs=1,
                      sessions=12, seed=7)
    ours = contrast_bootstrap(samples, GLOBAL, n_resamples=40_000, seed=11)
    data = tuple(samples[c][0] for c in GLOBAL)
    w = np.array(list(GLOBAL.values()))

    def statistic(*xs, axis=-1):
        return sum(wc * np.mean(x, axis=axis) for wc, x in zip(w, xs, strict=True))

    ref = stats.bootstrap(data, statistic, n_resamples=40_000, method="percentile",
                          paired=False, vectorized=True, rng=np.random.default_rng(12))
    sd = ref.standard_error
    assert ours.low == pytest.approx(ref.confidence_interval.low, abs=0.05 * sd)
    assert ours.high == pytest.approx(ref.confidence_interval.high, abs=0.05 * sd)


def test_loso_leaves_out_one_session_of_one_condition():
    samples = _samples({"a": [[3.0], [3.0], [3.0]], "b": [[0.0], [0.0], [8.5]]})
    by = {c: session_equal_effect(d, 0 * d, s) for c, (d, s) in samples.items()}
    # L = 3 − 8.5/3 = 0.167 > 0; leaving b's third session out gives 3 > 0, leaving one of
    # b's zeros out gives 3 − 4.25 < 0: fails
    assert not contrast_loso(by, {"a": 1, "b": -1})
    samples["b"] = (np.array([0.0, 0.0, 1.0]), samples["b"][1])
    by["b"] = session_equal_effect(samples["b"][0], 0 * samples["b"][0], samples["b"][1])
    assert contrast_loso(by, {"a": 1, "b": -1})


@pytest.mark.parametrize(("weights", "match"), [
    ({"a": 1, "b": 1}, "sum to zero"),
    ({"a": 1}, "at least two"),
    ({"a": 0, "b": 0}, "nonzero"),
])
def test_bad_weights_are_refused(weights, match):
    samples = _ladder({"a": 0.0, "b": 0.0})
    with pytest.raises(ValueError, match=match):
        across_contrast(samples, weights)


def test_samples_and_weights_must_name_the_same_conditions():
    with pytest.raises(ValueError, match="same terms"):
        across_contrast(_ladder({"a": 0.0, "b": 0.0}), {"a": 1, "c": -1})
