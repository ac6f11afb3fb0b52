"""SAE J211-1 CFC filter (paper Sec. IV: CFC 10): coefficients, an independent lfilter
reference with the documented start-up convention, zero phase, DC gain and the −3 dB point."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import signal

from analysis.cfc import cfc_coefficients, cfc_filter

from .reference.make_reference import cfc_reference


def lfilter_reference(x, fs, cfc):
    """Independent reference: scipy.signal.lfilter with each pass started in the steady
    state of its first input sample (zi = lfilter_zi · x[0]), coefficients rebuilt from SAE
    J211-1 (reference/make_reference.py, which also generates the stored values)."""
    return cfc_reference(x, fs, cfc)[0]


def amplitude_at(y, f, fs):
    """Least-squares amplitude of a sinusoid of frequency f in y."""
    t = np.arange(y.size) / fs
    basis = np.column_stack([np.sin(2 * np.pi * f * t), np.cos(2 * np.pi * f * t)])
    coef, *_ = np.linalg.lstsq(basis, y, rcond=None)
    return float(np.hypot(*coef))


def test_coefficients_cfc10_100hz():
    c = cfc_coefficients(100.0, 10)
    wa = math.tan(math.pi * 20.775 / 100.0)
    d = 1 + math.sqrt(2) * wa + wa * wa
    assert c.a0 == pytest.approx(wa * wa / d, rel=1e-15)
    assert (c.a1, c.a2) == (2 * c.a0, c.a0)
    assert c.b1 == pytest.approx(-2 * (wa * wa - 1) / d, rel=1e-15)
    assert c.b2 == pytest.approx((-1 + math.sqrt(2) * wa - wa * wa) / d, rel=1e-15)
    # DC gain of one section: (a0 + a1 + a2) / (1 - b1 - b2) = 1
    assert (c.a0 + c.a1 + c.a2) / (1 - c.b1 - c.b2) == pytest.approx(1.0, rel=1e-14)


@pytest.mark.parametrize("fs, cfc", [(100.0, 10), (1000.0, 60), (10_000.0, 180)])
@pytest.mark.parametrize("kind", ["impulse", "step", "noise", "ramp"])
def test_against_lfilter_reference(fs, cfc, kind):
    rng = np.random.default_rng(0)
    n = 400
    x = {"impulse": np.eye(1, n, 150).ravel(),
         "step": (np.arange(n) >= 100).astype(float),
         "noise": rng.normal(size=n),
         "ramp": 3.0 + 0.01 * np.arange(n)}[kind]
    np.testing.assert_allclose(cfc_filter(x, fs, cfc), lfilter_reference(x, fs, cfc),
                               rtol=0, atol=1e-12)


def test_dc_gain_is_one_and_constant_passes():
    x = np.full(300, -9.81)
    np.testing.assert_allclose(cfc_filter(x, 100.0), x, rtol=0, atol=1e-12)


def test_zero_phase_impulse_symmetric():
    x = np.zeros(401)
    x[200] = 1.0
    y = cfc_filter(x, 100.0)
    np.testing.assert_allclose(y[:200][::-1], y[201:], atol=1e-12)
    assert np.argmax(y) == 200
    assert y.sum() == pytest.approx(1.0, abs=1e-10)


def test_zero_phase_sine_has_no_delay():
    fs, f = 100.0, 5.0
    t = np.arange(2000) / fs
    y = cfc_filter(np.sin(2 * np.pi * f * t), fs)
    mid = slice(500, 1500)
    # quadrature (cosine) component is zero: no phase shift
    t_mid = t[mid]
    cos_part = 2 * np.mean(y[mid] * np.cos(2 * np.pi * f * t_mid))
    assert abs(cos_part) < 1e-6


def test_minus_3db_at_the_bilinear_frequency():
    """Two passes: |H|² = 1 / (1 + (tan(πfT)/ω_a)⁴) = 1/√2 at
    f₃ = atan(ω_a (√2 − 1)^¼) / (πT); measured on the filter output."""
    fs = 100.0
    wa = math.tan(math.pi * 10 * 2.0775 / fs)
    f3 = math.atan(wa * (math.sqrt(2) - 1) ** 0.25) / math.pi * fs
    t = np.arange(6000) / fs
    y = cfc_filter(np.sin(2 * np.pi * f3 * t), fs)
    assert amplitude_at(y[1000:5000], f3, fs) == pytest.approx(1 / math.sqrt(2), rel=2e-3)
    assert f3 == pytest.approx(10 * 5 / 3, rel=0.06)   # J211: F_H ≈ 1.667 CFC (warped)


def test_minus_3db_near_1667_cfc_when_oversampled():
    fs, cfc = 20_000.0, 60
    f_nominal = 1.6667 * cfc
    t = np.arange(40_000) / fs
    y = cfc_filter(np.sin(2 * np.pi * f_nominal * t), fs, cfc)
    gain_db = 20 * math.log10(amplitude_at(y[10_000:30_000], f_nominal, fs))
    assert gain_db == pytest.approx(-3.01, abs=0.05)


def test_backward_pass_starts_from_end_of_forward_output():
    """A step that holds to the end must end at its final value; a zero backward
    start state would pull the end towards zero."""
    x = (np.arange(300) >= 50).astype(float) * 40.0
    y = cfc_filter(x, 100.0)
    assert y[-1] == pytest.approx(40.0, abs=1e-9)
    assert y[0] == pytest.approx(0.0, abs=1e-9)
    # the discriminating power of this test: a zero-state backward pass ends far off
    c = cfc_coefficients(100.0)
    b, a = [c.a0, c.a1, c.a2], [1.0, -c.b1, -c.b2]
    fwd = signal.lfilter(b, a, x, zi=signal.lfilter_zi(b, a) * x[0])[0]
    zero_state = signal.lfilter(b, a, fwd[::-1])[::-1]
    assert abs(zero_state[-1] - 40.0) > 10.0


def test_short_inputs():
    assert cfc_filter([2.0], 100.0).tolist() == [2.0]
    np.testing.assert_allclose(cfc_filter([1.0, 1.0, 1.0], 100.0), [1.0, 1.0, 1.0])


@pytest.mark.parametrize("x, fs, cfc, msg", [
    ([1.0, 2.0], 100.0, 60, "fs >= 10"),
    ([], 100.0, 10, "at least 1"),
    ([1.0, np.nan], 100.0, 10, "NaN"),
    ([1.0, 2.0], -1.0, 10, "positive"),
])
def test_bad_input(x, fs, cfc, msg):
    with pytest.raises(ValueError, match=msg):
        cfc_filter(x, fs, cfc)
