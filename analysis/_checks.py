"""Input validation shared by the statistics functions.

Every check raises :class:`ValueError` with a message that names the argument and
what is wrong with it (our rule: bad input is an error, never silently repaired).
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np
import pandas as pd

ALTERNATIVES = ("two-sided", "greater", "less")
WEIGHT_SUM_TOL = 1e-12
"""Largest |Σ w| of a contrast's weights (pipeline/protocol/rules/families.py uses the same)."""


def check_alternative(alternative: str) -> str:
    """Return ``alternative`` if it is one of :data:`ALTERNATIVES`."""
    if alternative not in ALTERNATIVES:
        raise ValueError(
            f"alternative must be one of {ALTERNATIVES}, got {alternative!r}"
        )
    return alternative


def check_weights(weights, what: str) -> dict[str, float]:
    """Contrast weights ``{what: coefficient}`` as ``{str: float}``: at least two, each a
    finite nonzero number, summing to zero (``math.fsum`` within :data:`WEIGHT_SUM_TOL`).
    ``what`` ("arm", "condition") names the keys in the messages."""
    if not isinstance(weights, Mapping) or len(weights) < 2:
        raise ValueError(f"weights must map at least two {what}s to coefficients, "
                         f"got {weights!r}")
    for key, v in weights.items():
        if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v) \
                or v == 0:
            raise ValueError(f"weight of {what} {key!r} must be a nonzero number, got {v!r}")
    total = math.fsum(weights.values())
    if abs(total) > WEIGHT_SUM_TOL:
        raise ValueError(f"weights must sum to zero (a contrast), got sum {total}")
    return {str(k): float(v) for k, v in weights.items()}


def check_confidence(confidence: float) -> float:
    """Return ``confidence`` as float if it lies strictly inside (0, 1)."""
    c = float(confidence)
    if not 0.0 < c < 1.0:
        raise ValueError(f"confidence must lie strictly between 0 and 1, got {confidence!r}")
    return c


def check_n_resamples(n_resamples: int) -> int:
    """Return ``n_resamples`` as int if it is a positive integer."""
    if isinstance(n_resamples, bool) or int(n_resamples) != n_resamples or n_resamples < 1:
        raise ValueError(f"n_resamples must be a positive integer, got {n_resamples!r}")
    return int(n_resamples)


def as_float_vector(x, name: str, *, min_len: int = 1) -> np.ndarray:
    """Return ``x`` as a 1-D float64 array; reject wrong shape, NaN/inf, too few values."""
    try:
        arr = np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be numeric: {exc}") from None
    if arr.ndim != 1:
        raise ValueError(f"{name} must be one-dimensional, got shape {arr.shape}")
    if arr.size < min_len:
        raise ValueError(f"{name} needs at least {min_len} value(s), got {arr.size}")
    bad = ~np.isfinite(arr)
    if bad.any():
        idx = np.flatnonzero(bad)[:5].tolist()
        raise ValueError(f"{name} contains NaN or infinite values (positions {idx})")
    return arr


def as_session_effects(session_effects, name: str = "session_effects") -> np.ndarray:
    """Per-session effects d̄_s as a float vector with S >= 2."""
    d = as_float_vector(session_effects, name)
    if d.size < 2:
        raise ValueError(f"{name} needs at least S = 2 sessions, got S = {d.size}")
    return d


def factorize_sessions(session, n: int) -> tuple[np.ndarray, pd.Index]:
    """Integer codes 0..S-1 (sorted labels) and the label index for ``session``.

    Rejects a length different from ``n``, missing labels, and categorical levels that
    carry no pairs (an empty session).
    """
    if np.ndim(session) != 1:
        raise ValueError(f"session must be a one-dimensional sequence of labels, got {session!r}")
    values = pd.Series(session).reset_index(drop=True)
    if len(values) != n:
        raise ValueError(
            f"session has {len(values)} labels but there are {n} paired outcomes"
        )
    if values.isna().any():
        raise ValueError("session contains missing labels")
    if isinstance(getattr(values, "dtype", None), pd.CategoricalDtype):
        cat = values.array
        used = set(pd.unique(cat.codes))
        empty = [c for i, c in enumerate(cat.categories) if i not in used]
        if empty:
            raise ValueError(f"empty session(s) with no pairs: {empty}")
        values = pd.Series(np.asarray(cat, dtype=object))
    codes, labels = pd.factorize(values, sort=True)
    return codes.astype(np.intp), pd.Index(labels, name="session")


def paired_inputs(a, b, session, *, min_sessions: int = 2):
    """Validate paired outcomes and their session labels.

    Returns ``(a, b, codes, labels)`` with float vectors ``a`` and ``b`` of equal length,
    integer session codes and the sorted label index. Raises ValueError on unequal
    lengths, empty input, NaN outcomes, missing labels, empty sessions, or fewer than
    ``min_sessions`` sessions.
    """
    a = as_float_vector(a, "a")
    b = as_float_vector(b, "b")
    if a.size != b.size:
        raise ValueError(
            f"a and b must be paired outcomes of equal length, got {a.size} and {b.size}"
        )
    codes, labels = factorize_sessions(session, a.size)
    if len(labels) < min_sessions:
        raise ValueError(
            f"need at least S = {min_sessions} sessions, got S = {len(labels)}"
        )
    return a, b, codes, labels
