"""Exact session-level sign-flip test (paper Sec. IV "exact session-level
sign-flip tests").

Layout after scipy.stats ``_resampling.py``: an input-validation function, the
computational core, and a public function returning a plain float (the fixed interface
of :func:`analysis.stats.sign_flip_test`).

Null distribution: T(ε) = Σ_s ε_s d̄_s over all 2^S sign vectors ε ∈ {±1}^S (the
identity ε = +1 included). It is enumerated exactly by *meet in the middle*: the
2^m signed sums of the first m = ⌈S/2⌉ effects and the 2^(S-m) signed sums of the rest
are each built by repeated doubling (every sum is a sequence of S additions), the
second list is sorted, and the number of pairs (a, b) with a + b beyond the observed
value is counted with ``searchsorted``. Cost O(2^(S/2) log 2^(S/2)): S = 16 needs two
lists of 256 sums, S = 40 two lists of about 10^6.

Ties: sums are floats, so a sum that equals T in exact arithmetic can round to either
side of it. Two sums are treated as equal when they differ by at most
``tie_rtol · Σ_s |d̄_s|`` (default 1e-9). Σ|d̄_s| bounds every |T(ε)|, so the
tolerance is on the scale of the whole null distribution, is unchanged by adding or
removing zero effects and by reordering sessions, and is many orders of magnitude
above the rounding error of a 40-term sum (≈ 40 · 2.2e-16 relative) and below any
difference that matters for a session-level effect.

Order: the effects are sorted before enumeration. The p-value is a function of the
multiset of session effects, but float sums are not associative, so a sum lying at the
tie tolerance's edge could fall on either side depending on the order the sessions came
in; enumerating in a canonical order makes the result exactly invariant to it.
"""

from __future__ import annotations

import math

import numpy as np

from ._checks import as_session_effects, check_alternative

#: Relative tie tolerance (scale: Σ|d̄_s|), see the module docstring.
TIE_RTOL = 1e-9
#: Largest S handled exactly (2 · 2^20 sums in memory).
MAX_EXACT_S = 40


def _signed_sums(d: np.ndarray) -> np.ndarray:
    """All 2^len(d) sums Σ ε_i d_i, built by doubling (exact enumeration)."""
    sums = np.zeros(1)
    for x in d:
        sums = np.concatenate((sums + x, sums - x))
    return sums


def _sign_flip_iv(session_effects, alternative, tie_rtol):
    d = as_session_effects(session_effects)
    alternative = check_alternative(alternative)
    if d.size > MAX_EXACT_S:
        raise ValueError(
            f"exact sign-flip enumeration supports S <= {MAX_EXACT_S} sessions, got S = {d.size}"
        )
    tie_rtol = float(tie_rtol)
    if not (0.0 <= tie_rtol < 1e-3):
        raise ValueError(f"tie_rtol must lie in [0, 1e-3), got {tie_rtol!r}")
    return d, alternative, tie_rtol


def sign_flip_count(session_effects, alternative: str = "two-sided",
                    tie_rtol: float = TIE_RTOL) -> tuple[int, int]:
    """Number of sign vectors at least as extreme as the observed one, and 2^S.

    ``two-sided``: #{ε : |Σ ε_s d̄_s| ≥ |T|}; ``greater``: #{ε : Σ ε_s d̄_s ≥ T};
    ``less``: #{ε : Σ ε_s d̄_s ≤ T}; with T = Σ d̄_s and ties within
    ``tie_rtol · Σ|d̄_s|`` counted as equal (so the identity is always counted).
    """
    d, alternative, tie_rtol = _sign_flip_iv(session_effects, alternative, tie_rtol)
    d = np.sort(d)                      # canonical order (module docstring, "Order")
    total = 1 << d.size
    scale = math.fsum(np.abs(d))
    if scale == 0.0:  # every effect zero: every sign vector ties with T = 0
        return total, total
    tol = tie_rtol * scale
    t_obs = math.fsum(d)
    m = (d.size + 1) // 2
    a = _signed_sums(d[:m])
    b = np.sort(_signed_sums(d[m:]))
    nb = b.size
    if alternative == "greater":
        count = np.sum(nb - np.searchsorted(b, (t_obs - tol) - a, side="left"))
    elif alternative == "less":
        count = np.sum(np.searchsorted(b, (t_obs + tol) - a, side="right"))
    else:
        c = abs(t_obs) - tol
        if c <= 0.0:
            return total, total
        upper = nb - np.searchsorted(b, c - a, side="left")
        lower = np.searchsorted(b, -c - a, side="right")
        count = np.sum(upper) + np.sum(lower)
    return int(count), total


def sign_flip_test(session_effects, alternative: str = "two-sided", *,
                   tie_rtol: float = TIE_RTOL) -> float:
    """Exact sign-flip p-value of the session effects d̄_s (two-sided: p = #{ε ∈ {±1}^S :
    |Σ ε_s d̄_s| ≥ |Σ d̄_s|} / 2^S, identity counted, ties within ``tie_rtol``).

    Parameters
    ----------
    session_effects
        Per-session effects d̄_s = mean_r (y_A,sr − y_B,sr), S >= 2, finite.
    alternative
        ``"two-sided"`` (|Σ ε d̄| ≥ |T|), ``"greater"`` (Σ ε d̄ ≥ T, evidence for
        θ > 0) or ``"less"`` (Σ ε d̄ ≤ T).
    tie_rtol
        Relative tie tolerance on the scale Σ|d̄_s| (module docstring).

    Returns
    -------
    float
        count / 2^S over all 2^S sign assignments, the identity counted, so p lies in
        [2^-S, 1]. Zero effects double both count and 2^S and leave p unchanged.
        S = 8 sessions all positive: two-sided 2/256 = 0.0078125, one-sided 1/256.
    """
    count, total = sign_flip_count(session_effects, alternative, tie_rtol)
    return count / total
