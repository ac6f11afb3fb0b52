"""SAE J211-1 (ISO 6487) channel-frequency-class filter (paper Sec. IV: CFC 10
is the highest class compliant with the 100 Hz state stream, since J211 requires
f_s >= 10 · CFC).

Coefficients (SAE J211-1 Appendix C), T = 1/f_s:

    ω_d = 2π · CFC · 2.0775,  ω_a = tan(ω_d T / 2),  D = 1 + √2 ω_a + ω_a²
    a0 = ω_a² / D,  a1 = 2 a0,  a2 = a0
    b1 = −2 (ω_a² − 1) / D,  b2 = (−1 + √2 ω_a − ω_a²) / D
    Y[t] = a0 X[t] + a1 X[t−1] + a2 X[t−2] + b1 Y[t−1] + b2 Y[t−2]

run forward over the data, then backward over the forward output (phaseless, 4-pole;
−3 dB at about 1.667 · CFC in the analogue limit).

Start-up convention (documented choice, docs/statistics.md): each pass starts in the
steady state of its own first input sample. Before the first sample the input is taken
to have been constant at that sample forever, and, because the DC gain is exactly 1,
so was the output: the forward pass uses X[−1] = X[−2] = Y[−1] = Y[−2] = x[0]; the
backward pass runs over the forward output y_f reversed and uses
X[−1] = X[−2] = Y[−1] = Y[−2] = y_f[N−1], i.e. it starts from the end of the forward
output, not from a zero state. This equals ``scipy.signal.lfilter`` with
``zi = lfilter_zi(b, a) · first_sample`` for each pass; a constant signal passes
unchanged, and there is no start-up transient for a signal that is flat at its ends.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._checks import as_float_vector


@dataclass(frozen=True)
class CFCCoefficients:
    """Single-pass coefficients of the J211-1 second-order section.

    ``a0, a1, a2`` multiply X[t], X[t−1], X[t−2]; ``b1, b2`` multiply Y[t−1], Y[t−2]
    (J211 sign convention: Y[t] = Σ a X + b1 Y[t−1] + b2 Y[t−2]).
    """

    a0: float
    a1: float
    a2: float
    b1: float
    b2: float
    fs: float
    cfc: float


def cfc_coefficients(fs: float, cfc: float = 10) -> CFCCoefficients:
    """J211-1 coefficients for sampling rate ``fs`` (Hz) and class ``cfc``.

    Raises ValueError if fs < 10 · CFC (the J211-1 sampling requirement) or the
    prewarped frequency lies beyond Nyquist.
    """
    fs = float(fs)
    cfc = float(cfc)
    if not (math.isfinite(fs) and fs > 0 and math.isfinite(cfc) and cfc > 0):
        raise ValueError(f"fs and cfc must be positive and finite, got fs={fs}, cfc={cfc}")
    if fs < 10.0 * cfc:
        raise ValueError(
            f"SAE J211-1 requires fs >= 10 * CFC; got fs = {fs:g} Hz for CFC {cfc:g} "
            f"(highest compliant class at this rate: CFC {fs / 10:g})"
        )
    t = 1.0 / fs
    wd = 2.0 * math.pi * cfc * 2.0775
    wa = math.tan(wd * t / 2.0)
    d = 1.0 + math.sqrt(2.0) * wa + wa * wa
    a0 = wa * wa / d
    return CFCCoefficients(
        a0=a0, a1=2.0 * a0, a2=a0,
        b1=-2.0 * (wa * wa - 1.0) / d,
        b2=(-1.0 + math.sqrt(2.0) * wa - wa * wa) / d,
        fs=fs, cfc=cfc,
    )


def _one_pass(x: np.ndarray, c: CFCCoefficients) -> np.ndarray:
    """Direct transcription of the J211 difference equation, steady-state start."""
    y = np.empty_like(x)
    x1 = x2 = y1 = y2 = float(x[0])
    a0, a1, a2, b1, b2 = c.a0, c.a1, c.a2, c.b1, c.b2
    for i, xi in enumerate(x.tolist()):
        yi = a0 * xi + a1 * x1 + a2 * x2 + b1 * y1 + b2 * y2
        y[i] = yi
        x2, x1 = x1, xi
        y2, y1 = y1, yi
    return y


def cfc_filter(x, fs: float, cfc: float = 10) -> np.ndarray:
    """Filter ``x`` (sampled at ``fs`` Hz) with the SAE J211-1 CFC ``cfc`` filter.

    Two passes of the second-order section of :func:`cfc_coefficients`, forward then
    backward over the forward output, each started in the steady state of its first
    input sample (module docstring). Returns an array of the same length.
    Raises ValueError for empty or non-finite input and for fs < 10 · CFC.
    """
    arr = as_float_vector(x, "x")
    c = cfc_coefficients(fs, cfc)
    forward = _one_pass(arr, c)
    return _one_pass(forward[::-1], c)[::-1].copy()
