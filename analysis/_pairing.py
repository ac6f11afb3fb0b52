"""Pairing of runs within one condition (docs/statistics.md, pairing; runs
that fail the time-base check are excluded and counted) for the contrast and ladder rows of
``analysis.contrasts`` and the condition-weighted rows of ``analysis.condition_contrasts``.

Rows of the run table (docs/interfaces.md, run table) are paired by ``(condition, session,
pair)``; within a condition each pair must hold exactly one run of every arm. A missing
arm or a duplicated run is a ValueError naming the pairs -- never a silent drop. The only
exclusion is the time-base gate: a pair in which any run has ``timebase_ok == False``
leaves the analysis set, and the excluded runs and pairs are counted.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from .stats import session_equal_effect

PAIR_KEYS = ("condition", "session", "pair")


@dataclass(frozen=True, eq=False)
class PairedRuns:
    """Runs of the arms of one condition, one row per pair (index: session, pair).

    ``arms`` maps each arm to its run rows (all run-table columns, the same sorted
    (session, pair) index for every arm), restricted to the analysis set;
    ``n_timebase_excluded_runs``/``_pairs`` count what the time-base exclusion removed.
    """

    arms: dict
    n_timebase_excluded_runs: int
    n_timebase_excluded_pairs: int

    @property
    def index(self) -> pd.MultiIndex:
        """(session, pair) of the analysis set."""
        return next(iter(self.arms.values())).index

    def column(self, col: str) -> np.ndarray:
        """(n_pairs, n_arms) float matrix of a run-table column, arms in spec order."""
        return np.column_stack([df[col].astype(float).to_numpy()
                                for df in self.arms.values()])


def bool_column(df: pd.DataFrame, col: str, cid: str) -> pd.Series:
    """A boolean run-table column as bools; a missing value is an error, not a False."""
    if col not in df.columns:
        raise ValueError(f"contrast {cid}: run table is missing column {col!r}")
    values = df[col]
    if values.isna().any():
        keys = list(values.index[values.isna()])[:5]
        raise ValueError(f"contrast {cid}: column {col!r} is missing (NA) in "
                         f"(session, pair) {keys}")
    return values.astype(bool)


def pair_runs(runs: pd.DataFrame, cid: str, condition: str, arms) -> PairedRuns:
    """Pair the runs of ``arms`` in ``condition`` by (session, pair).

    Raises ValueError for missing columns, an arm without runs, duplicated runs and pairs
    missing an arm. Pairs in which any run failed the time-base check are excluded and
    counted.
    """
    arms = list(arms)
    need = [*PAIR_KEYS, "arm", "timebase_ok"]
    missing = [c for c in need if c not in runs.columns]
    if missing:
        raise ValueError(f"contrast {cid}: run table is missing column(s) {missing}")
    sub = runs[(runs["condition"].astype(str) == condition) & runs["arm"].isin(arms)]
    for arm in arms:
        if not (sub["arm"] == arm).any():
            raise ValueError(f"contrast {cid}: no runs of arm {arm!r} in condition "
                             f"{condition!r}")
    dup = sub.duplicated(["session", "pair", "arm"], keep=False)
    if dup.any():
        keys = sub.loc[dup, ["session", "pair", "arm"]].drop_duplicates()
        raise ValueError(f"contrast {cid}: duplicated runs for (session, pair, arm) "
                         f"{list(keys.itertuples(index=False, name=None))[:5]}")
    frames = {arm: sub[sub["arm"] == arm].set_index(["session", "pair"]).sort_index()
              for arm in arms}
    union = frames[arms[0]].index
    for df in frames.values():
        union = union.union(df.index)
    msg = [f"arm {arm!r} missing in (session, pair) {list(union.difference(df.index))[:5]}"
           for arm, df in frames.items() if len(union.difference(df.index))]
    if msg:
        raise ValueError(f"contrast {cid} (condition {condition!r}): incomplete pairs: "
                         + "; ".join(msg))
    ok = pd.DataFrame({arm: bool_column(df, "timebase_ok", cid) for arm, df in frames.items()})
    keep = ok.all(axis=1)
    n_runs = int((~ok).to_numpy().sum())
    return PairedRuns({arm: df[keep] for arm, df in frames.items()}, n_runs,
                      int((~keep).sum()))


def endpoint_matrix(p: PairedRuns, endpoint: str, cid: str):
    """(n_pairs, n_arms) endpoint values (arms in spec order) and whether the endpoint is
    binary (bool in every arm)."""
    first = next(iter(p.arms.values()))
    if endpoint not in first.columns:
        raise ValueError(f"contrast {cid}: endpoint {endpoint!r} is not a run-table column")
    binary = all(pd.api.types.is_bool_dtype(df[endpoint]) for df in p.arms.values())
    return p.column(endpoint), binary


def finite_endpoint_matrix(p: PairedRuns, endpoint: str, cid: str):
    """:func:`endpoint_matrix`; a missing (NaN) value is a ValueError naming the pairs."""
    y, binary = endpoint_matrix(p, endpoint, cid)
    bad = ~np.all(np.isfinite(y), axis=1)
    if bad.any():
        raise ValueError(f"contrast {cid}: endpoint {endpoint!r} is missing (NaN) in "
                         f"(session, pair) {list(p.index[bad])[:5]}")
    return y, binary


def speed_match(p: PairedRuns, session: np.ndarray, n_sessions: int):
    """Speed-match statistic: session-equal mean paired entry-speed difference.

    Two arms: θ̂(v_a − v_b). More arms: of all arm pairs (i before j in spec order) the
    θ̂(v_i − v_j) of largest magnitude. Also the largest |v_i − v_j| within any pair.
    NaN when any entry speed is missing or fewer than two sessions remain.
    """
    v = p.column("entry_speed_mps")
    if v.shape[0] == 0 or not np.all(np.isfinite(v)) or n_sessions < 2:
        return math.nan, math.nan
    diffs = [session_equal_effect(v[:, i], v[:, j], session).effect
             for i in range(v.shape[1]) for j in range(i + 1, v.shape[1])]
    best = max(diffs, key=abs)          # the first of largest magnitude
    spread = float(np.max(v.max(axis=1) - v.min(axis=1)))
    return float(best), spread
