"""The check of the best candidates under the protocol's nuisance (docs/identification.md,
check): each checked candidate runs every condition a hard target reads,
``design.check.sessions`` sessions of ``pairs_per_session`` repetitions, with the
session- and pair-level nuisance of the condition's noise model (protocol/noise.yaml).

Seeds come from the protocol as a study's do (``pipeline.sessions.seeds``), with the study
name ``identification_check``: entropy [method seed, protocol hash, study, condition,
session]. The candidate is not in the entropy, so every candidate meets the same draws
(common random numbers): a difference between candidates is the platform's, not the
noise's.
"""

from __future__ import annotations

from collections.abc import Mapping

from pipeline.identify.evaluate import Evaluator, run_row, run_spec
from pipeline.identify.parameters import platform_overrides
from pipeline.protocol.identification import Condition, Identification
from pipeline.sessions import seeds

CHECK_STUDY = "identification_check"
"""The study name in the check's seed entropy."""


def check_conditions(method: Identification) -> list[Condition]:
    """The conditions the hard targets read (their reference conditions included), in the
    method's order."""
    wanted: set[str] = set()
    for target in method.targets:
        if target.hard:
            wanted |= {c.id for c in method.target_conditions(target)}
            if target.reference is not None:
                wanted.add(target.reference)
    return [c for c in method.conditions if c.id in wanted]


def check_session(protocol, method: Identification, candidate_id: str, rank: int,
                  values: Mapping[str, float], session: int) -> list[dict]:
    """The run rows of one check session of a candidate (every check condition, its
    pairs in order)."""
    overrides = platform_overrides(values, protocol.vehicle)
    rows = []
    with Evaluator(protocol) as ev:
        for condition in check_conditions(method):
            model = protocol.noise_models[condition.noise]
            entropy = seeds.session_entropy(method.seed, protocol.sha256, CHECK_STUDY,
                                            condition.id, session)
            session_noise = seeds.session_nuisance(model, entropy)
            for pair in range(1, method.design.check_pairs + 1):
                nuisance = {**session_noise, **seeds.pair_nuisance(model, entropy, pair)}
                spec = run_spec(protocol, overrides, condition,
                                f"{candidate_id}/{condition.id}/s{session:02d}/p{pair}",
                                {"candidate_id": candidate_id, "rank": rank,
                                 "condition": condition.id, "session": session,
                                 "pair": pair}, nuisance)
                record, q = ev.run(spec)
                rows.append({**run_row(record, q), "rank": rank})
    return rows
