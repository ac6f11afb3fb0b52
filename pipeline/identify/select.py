"""The identification's result (docs/identification.md, selection): which checked
candidate, if any, becomes the identified platform, and, if none, which targets conflict.
Pure functions of the method, the search's candidates and the check's runs.

- A hard target passes the check when its rule holds over the candidate's check runs:
  at most / at least a count of successes (the post-touchdown criterion) among the
  condition's pairs, or every run's quantity within [lower, upper] (a static change
  computed per pair against the reference condition's run of the same session and pair).
  A missing quantity fails ``all_runs``.
- A candidate is at the edge if a parameter without ``physical_bounds`` lies within
  ``design.edge`` of its range (in unit-cube coordinates) of a bound.
- The chosen candidate is the lowest-loss checked candidate (the check ranks) that passes
  every hard target and is at no edge; none if there is none.
- Conflicts, over every candidate the search evaluated: for each pair of hard targets, the
  best compromise min over candidates of max(h_i, h_j) and the candidate reaching it; a
  pair whose best compromise is above 0 was never met at once.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import pandas as pd

from pipeline.identify.quantities import PAIRED_QUANTITIES
from pipeline.protocol.identification import Identification, Target

PAIR_KEYS = ["session", "pair"]


@dataclass(frozen=True)
class TargetCheck:
    """One hard target's check for one candidate."""

    candidate_id: str
    rank: int
    target: str
    rule: str
    n: int
    successes: int
    low: float
    high: float
    passed: bool


def _values(target: Target, runs: pd.DataFrame, method: Identification) -> pd.Series:
    """The target's quantity per check run (per pair for a static change)."""
    if target.quantity in PAIRED_QUANTITIES:
        column, factor = PAIRED_QUANTITIES[target.quantity]
        own = runs[runs["condition"] == target.condition].set_index(PAIR_KEYS)[column]
        ref = runs[runs["condition"] == target.reference].set_index(PAIR_KEYS)[column]
        return (own - ref.reindex(own.index)) * factor
    ids = [c.id for c in method.target_conditions(target)]
    return runs.loc[runs["condition"].isin(ids), target.quantity]


def judge(method: Identification, target: Target, runs: pd.DataFrame) -> TargetCheck:
    """The check of hard ``target`` on one candidate's check runs."""
    check = target.check
    values = _values(target, runs, method).astype(float)
    cond = runs[runs["condition"] == target.condition]
    successes = int(cond["success"].sum())
    finite = values.dropna()
    low = float(finite.min()) if len(finite) else math.nan
    high = float(finite.max()) if len(finite) else math.nan
    if check.max_successes is not None:
        rule, passed = f"successes <= {check.max_successes}", successes <= check.max_successes
        n = len(cond)
    elif check.min_successes is not None:
        rule, passed = f"successes >= {check.min_successes}", successes >= check.min_successes
        n = len(cond)
    else:
        bounds = [f">= {target.lower:g}" if target.lower is not None else "",
                  f"<= {target.upper:g}" if target.upper is not None else ""]
        rule = "every run " + " and ".join(b for b in bounds if b)
        passed = bool(len(values) > 0 and values.map(target.within).all())
        n = len(values)
    candidate = runs["candidate_id"].iloc[0]
    return TargetCheck(str(candidate), int(runs["rank"].iloc[0]), target.id, rule, n,
                       successes, low, high, bool(passed))


def edges(method: Identification, candidate: pd.Series) -> list[str]:
    """The parameters of a candidate at the edge of their range."""
    e = method.design.edge
    return [p.id for p in method.parameters if not p.physical_bounds
            and not e <= float(candidate[f"u_{p.id}"]) <= 1.0 - e]


@dataclass(frozen=True)
class Identified:
    """The result: the chosen candidate (None if none), why, the checks and the
    conflicts."""

    chosen: str | None
    reason: str
    checks: pd.DataFrame
    conflicts: pd.DataFrame


def conflicts(method: Identification, candidates: pd.DataFrame) -> pd.DataFrame:
    """Best compromise of every pair of hard targets over the evaluated candidates."""
    rows = []
    hard = [t.id for t in method.targets if t.hard]
    for a, b in itertools.combinations(hard, 2):
        worst = candidates[[f"term_{a}", f"term_{b}"]].max(axis=1)
        best = candidates.assign(worst=worst).sort_values(["worst", "candidate_id"],
                                                          kind="mergesort").iloc[0]
        rows.append({"target_a": a, "target_b": b, "best_compromise": float(best["worst"]),
                     "candidate_id": best["candidate_id"],
                     "met_together": bool(best["worst"] == 0.0)})
    return pd.DataFrame(rows, columns=["target_a", "target_b", "best_compromise",
                                       "candidate_id", "met_together"])


def decide(method: Identification, candidates: pd.DataFrame, checked: pd.DataFrame,
           check_runs: pd.DataFrame) -> Identified:
    """The identification's result from the search's candidates, the checked candidates
    (rank order) and their check runs."""
    rows, chosen, reason = [], None, ""
    for _, cand in checked.iterrows():
        runs = check_runs[check_runs["candidate_id"] == cand["candidate_id"]]
        results = [judge(method, t, runs) for t in method.targets if t.hard]
        at_edge = edges(method, cand)
        failed = [r.target for r in results if not r.passed]
        rows += [{**r.__dict__, "at_edge": ", ".join(at_edge)} for r in results]
        if chosen is None and not failed and not at_edge:
            chosen = str(cand["candidate_id"])
            reason = (f"{chosen} (search loss {cand['loss']:.4g}) passes every hard target "
                      "under nuisance and has no parameter at the edge of its range")
    if chosen is None:
        reason = ("no checked candidate passes every hard target under nuisance with no "
                  "parameter at the edge of its range; the nominal platform stays the only one")
    return Identified(chosen, reason, pd.DataFrame(rows), conflicts(method, candidates))
