"""The search design (docs/identification.md, design): which candidates each search job
evaluates. Pure functions of the method and of the candidates evaluated before.

- Sobol batch: ``design.sobol.points`` points of a scrambled Sobol sequence in the unit
  cube of the free parameters (``scipy.stats.qmc.Sobol``, seeded by the method's seed),
  split in parts of ``design.sobol.batch`` in sequence order.
- Refinement: ``design.refine.rounds`` rounds of a coordinate search. Round r starts from
  the ``centres`` lowest-loss distinct candidates evaluated before it (ties by candidate
  id) and evaluates, for each, its neighbours ±h_r along every coordinate, clipped to the
  cube, with h_r = step / 2^(r−1). The search stops (later rounds evaluate nothing) once
  the best loss is 0, or when a round lowered the best loss by less than
  ``min_improvement``.
- Check: the ``design.check.candidates`` lowest-loss distinct candidates of the whole
  search.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from pipeline.protocol.identification import Identification

UNIT_PREFIX = "u_"
"""Column prefix of a candidate's unit-cube coordinates."""


@dataclass(frozen=True)
class Candidate:
    """A parameter set to evaluate: its id, where it came from, its unit coordinates (one
    per free parameter, in the method's order) and, for a refinement, its centre."""

    id: str
    stage: str
    round: int
    centre: str
    unit: tuple[float, ...]

    def values(self, method: Identification) -> dict[str, float]:
        """The parameter values (the method's parameter ids)."""
        return {p.id: p.value(u) for p, u in zip(method.parameters, self.unit, strict=True)}


def sobol_unit(method: Identification) -> np.ndarray:
    """All Sobol points, shape (points, parameters)."""
    from scipy.stats import qmc  # deferred: only the Sobol jobs draw points

    sampler = qmc.Sobol(d=len(method.parameters), scramble=True,
                        rng=np.random.default_rng(method.seed))
    return sampler.random(method.design.sobol_points)


def sobol_part(method: Identification, part: int) -> list[Candidate]:
    """The candidates of Sobol part ``part`` (1-based)."""
    size = method.design.sobol_batch
    if not 1 <= part <= method.design.sobol_batches:
        raise ValueError(f"Sobol part {part} not in 1..{method.design.sobol_batches}")
    points = sobol_unit(method)
    first = (part - 1) * size
    return [Candidate(f"s{i + 1:04d}", "sobol", 0, "", tuple(float(u) for u in points[i]))
            for i in range(first, min(first + size, len(points)))]


def ranked(candidates: pd.DataFrame, method: Identification) -> pd.DataFrame:
    """Evaluated candidates by loss (then id), one per distinct parameter set."""
    units = [f"{UNIT_PREFIX}{p}" for p in method.parameter_ids]
    ordered = candidates.sort_values(["loss", "candidate_id"], kind="mergesort")
    return ordered.drop_duplicates(subset=units, keep="first").reset_index(drop=True)


def _unit(row: pd.Series, method: Identification) -> tuple[float, ...]:
    return tuple(float(row[f"{UNIT_PREFIX}{p}"]) for p in method.parameter_ids)


def stopped(history: pd.DataFrame, method: Identification, round_: int) -> str:
    """Why round ``round_`` evaluates nothing ('' if it runs): ``history`` is every
    candidate evaluated before it."""
    best = float(history["loss"].min())
    if best == 0.0:
        return "the best loss is 0"
    if round_ >= 2:
        before = history[(history["stage"] == "sobol") | (history["round"] < round_ - 1)]
        gain = float(before["loss"].min()) - best
        if gain < method.design.min_improvement:
            return (f"round {round_ - 1} lowered the best loss by {gain:.6g} "
                    f"< min_improvement {method.design.min_improvement:g}")
    return ""


def refine_round(method: Identification, history: pd.DataFrame, round_: int,
                 centre: int) -> tuple[list[Candidate], str]:
    """The candidates of refinement round ``round_`` from centre ``centre`` (both 1-based)
    and, if the search has stopped, why (then no candidate)."""
    reason = stopped(history, method, round_)
    if reason:
        return [], reason
    best = ranked(history, method)
    if centre > len(best):
        return [], f"only {len(best)} distinct candidates"
    row = best.iloc[centre - 1]
    base = _unit(row, method)
    step = method.design.refine_step / 2 ** (round_ - 1)
    seen = {_unit(r, method) for _, r in history.iterrows()}
    out = []
    for j in range(len(base)):
        for sign in (-1.0, 1.0):
            unit = list(base)
            unit[j] = min(1.0, max(0.0, base[j] + sign * step))
            unit = tuple(unit)
            if unit in seen:
                continue
            seen.add(unit)
            out.append(Candidate(f"r{round_}c{centre}_{len(out) + 1:02d}", "refine", round_,
                                 str(row["candidate_id"]), unit))
    return out, ""


def check_candidates(method: Identification, history: pd.DataFrame) -> pd.DataFrame:
    """The candidates the check runs, best first (rank 1, 2, ...)."""
    return ranked(history, method).head(method.design.check_candidates)
