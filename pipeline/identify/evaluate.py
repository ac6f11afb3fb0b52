"""Run a candidate platform on the method's baseline conditions and score it
(docs/identification.md, loss).

A candidate's run on a condition is an ordinary run spec (docs/interfaces.md, run spec):
the condition's terrain profile (its fillet replaced by the candidate's), entry speed,
named baseline controller, timeout, and the candidate's vehicle overrides; nuisance-free in
the search (every nuisance key at its neutral value), drawn from the condition's noise
model in the check. All of a job's runs share one PyBullet connection, reset between
runs (sim.session), so a record does not depend on which job ran it.

Loss of a candidate: L = Σ_t w_t h_t over the targets, h_t = max(0, (lower − q_t) /
scale_t, (q_t − upper) / scale_t) of its quantity q_t (``missing_term`` if q_t is NaN).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass

from pipeline.identify import quantities
from pipeline.identify.parameters import PlatformOverrides, platform_overrides
from pipeline.protocol import platform
from pipeline.protocol.identification import Condition, Identification
from pipeline.protocol.model import thaw
from sim.records import run_record
from sim.session import Session


def controller_spec(protocol, controller_id: str) -> dict:
    """The run spec's ``controller`` of a named baseline controller."""
    named = protocol.controllers[controller_id]
    return {"action": named.action, "airborne": named.airborne,
            "speed_gate": named.speed_gate, "params": thaw(named.params or {})}


def run_spec(protocol, overrides: PlatformOverrides, condition: Condition, run_id: str,
             meta: Mapping, nuisance: Mapping | None = None) -> dict:
    """One run spec of a candidate platform on a condition."""
    terrain = platform.resolve_terrain(protocol.terrain, condition.terrain, None)
    return {"run_id": run_id, "meta": dict(meta), "terrain": overrides.terrain(terrain),
            "entry_speed_mps": condition.entry_speed_mps,
            "controller": controller_spec(protocol, condition.controller),
            "vehicle": platform.resolve_vehicle(protocol.vehicle, overrides.vehicle),
            "nuisance": dict(nuisance or {}), "timeout_s": condition.timeout_s,
            "physics_dt_s": 0.001}


@dataclass(frozen=True)
class Scored:
    """A candidate's score: per target its value and term, the loss, its hard and soft
    parts."""

    values: dict[str, float]
    terms: dict[str, float]
    loss: float
    hard_loss: float
    soft_loss: float


def score(method: Identification, runs: Mapping[str, Mapping[str, float]]) -> Scored:
    """The loss of one candidate from its runs' quantities (condition id -> quantities)."""
    values, terms = {}, {}
    hard = soft = 0.0
    for target in method.targets:
        q = quantities.target_value(target, runs, method.target_conditions(target))
        h = target.term(q, method.missing_term)
        values[target.id], terms[target.id] = q, h
        if target.hard:
            hard += target.weight * h
        else:
            soft += target.weight * h
    return Scored(values, terms, hard + soft, hard, soft)


class Evaluator:
    """Runs candidate platforms in one sim session (the job's PyBullet connection)."""

    def __init__(self, protocol):
        self.protocol = protocol
        self.session = Session()
        self.endpoint_params = dict(protocol.endpoints)

    def close(self) -> None:
        self.session.close()

    def __enter__(self) -> Evaluator:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def run(self, spec: dict) -> tuple[dict, dict[str, float]]:
        """(record, quantities) of one run spec; a run that ends incomplete is kept with
        its reason, its quantities NaN. A spec sim refuses (a candidate platform that is not
        a physical car, e.g. a chassis inertia that violates the triangle inequality) is
        kept the same way, with ``refused: <sim's message>`` as its reason: it is a point of
        the search, not an error of the job."""
        try:
            parsed = self.session.validate(spec)
        except ValueError as exc:
            record = {"run_id": spec["run_id"], **spec["meta"], "complete": False,
                      "reason": f"{REFUSED}{exc}"}
            return record, quantities.run_quantities(None, record, self.endpoint_params,
                                                     math.nan, math.nan)
        run = self.session.run_parsed(parsed, spec)
        record = run_record(run, parsed)
        q = quantities.run_quantities(run.trace, record, self.endpoint_params,
                                      parsed.vehicle.wheel_spin_inertia,
                                      parsed.vehicle.pitch_inertia)
        return record, q

    def candidate(self, method: Identification, candidate_id: str,
                  values: Mapping[str, float]) -> tuple[list[dict], Scored]:
        """Every condition of the method once, nuisance-free: the run rows and the score."""
        overrides = platform_overrides(values, self.protocol.vehicle)
        rows, by_condition = [], {}
        for condition in method.conditions:
            spec = run_spec(self.protocol, overrides, condition,
                            f"{candidate_id}/{condition.id}",
                            {"candidate_id": candidate_id, "condition": condition.id})
            record, q = self.run(spec)
            by_condition[condition.id] = q
            rows.append(run_row(record, q))
        return rows, score(method, by_condition)


REFUSED = "refused: "
"""The reason prefix of a run whose spec sim refused (``Evaluator.run``)."""
RUN_KEYS = ("run_id", "candidate_id", "condition", "complete", "reason")


def run_row(record: Mapping, q: Mapping[str, float]) -> dict:
    """The identification run-table row of one run: identity, completion, the nuisance it
    ran under, and its quantities."""
    row = {k: record.get(k) for k in RUN_KEYS}
    for key in ("session", "pair"):
        if key in record:
            row[key] = record[key]
    row.update({k: v for k, v in record.items() if k.startswith("nuisance_")})
    row.update({k: float(q[k]) for k in quantities.RUN_QUANTITIES})
    row["success"] = bool(q["success"])
    return row


def candidate_row(candidate, method: Identification, scored: Scored,
                  runs: list[dict]) -> dict:
    """The candidates-table row: identity, unit coordinates, parameter values, how many of
    its runs ended incomplete and whether sim refused its platform, loss and every
    target's value and term."""
    row = {"candidate_id": candidate.id, "stage": candidate.stage, "round": candidate.round,
           "centre": candidate.centre,
           "incomplete_runs": sum(not r["complete"] for r in runs),
           "refused": any(str(r["reason"]).startswith(REFUSED) for r in runs)}
    values = candidate.values(method)
    for p, u in zip(method.parameters, candidate.unit, strict=True):
        row[f"u_{p.id}"] = u
        row[p.id] = values[p.id]
    row.update(loss=scored.loss, hard_loss=scored.hard_loss, soft_loss=scored.soft_loss)
    for target in method.targets:
        row[f"value_{target.id}"] = scored.values[target.id]
        row[f"term_{target.id}"] = scored.terms[target.id]
    return row


def evaluate(protocol, method: Identification, candidates: Iterable
             ) -> tuple[list[dict], list[dict]]:
    """(candidate rows, run rows) of a search job's candidates."""
    cand_rows, run_rows = [], []
    with Evaluator(protocol) as ev:
        for candidate in candidates:
            rows, scored = ev.candidate(method, candidate.id, candidate.values(method))
            run_rows += rows
            cand_rows.append(candidate_row(candidate, method, scored, rows))
    return cand_rows, run_rows
