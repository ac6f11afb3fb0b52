"""Design expansion: the session spec (docs/interfaces.md, session spec) of one session."""

from typing import Any

from pipeline import layout
from pipeline.protocol import platform
from pipeline.protocol.errors import ProtocolError
from pipeline.protocol.model import Arm, Condition
from pipeline.sessions import embedding, seeds


def run_id(study: str, condition: str, session: int, pair: int, arm: str) -> str:
    """``study/condition/sNN/pP/arm``, unique within the protocol."""
    return f"{study}/{condition}/s{session:02d}/p{pair}/{arm}"


def controller_of(protocol, study_id: str, arm: Arm, condition: Condition,
                  calibration: dict[str, list[dict]] | None) -> dict[str, Any]:
    """The run spec's ``controller`` of an arm: the named controller with the arm's params
    deep-merged over its own; a selector's params completed with the condition's profile
    class and the ``calibration`` tables (rows by table name) of that class; a speed-gated
    arm's ``gate_table`` = the gate rows of the condition's class and ramp angle."""
    named = protocol.controllers[arm.controller]
    params = platform.deep_merge(named.params, arm.params)
    needs = [what for what, needed in (("a selector", named.action == "selector"),
                                       ("speed-gated", named.speed_gate)) if needed]
    if needs and calibration is None:
        raise ValueError(f"arm '{arm.id}' of study '{study_id}' is {needs[0]}: "
                         "the calibration tables are required")
    if named.action == "selector":
        params["selector"] = embedding.selector_params(protocol, study_id, condition,
                                                       params["selector"], calibration)
    if named.speed_gate:
        params["gate_table"] = embedding.gate_params(protocol, study_id, condition,
                                                     calibration[layout.GATE_TABLE])
    return {"action": named.action, "airborne": named.airborne,
            "speed_gate": named.speed_gate, "params": params}


def session_spec(protocol, study_id: str, condition_id: str, session: int,
                 provenance: dict[str, Any],
                 calibration: dict[str, list[dict]] | None = None) -> dict[str, Any]:
    """Every run of one session, pair by pair, arms in their seeded order.

    ``calibration``: the tables a calibrated study's arms embed (``embedding.load``)."""
    study = protocol.studies.get(study_id)
    if study is None:
        raise ProtocolError(protocol.path(f"profiles/{protocol.profile}.yaml"), "studies",
                            "unknown study", f"'{study_id}'")
    conditions = {c.id: c for c in study.conditions}
    file = protocol.path(f"studies/{study_id}.yaml")
    state = protocol.located.get((study_id, condition_id))
    if state is not None and condition_id not in conditions:
        raise ProtocolError(file, "conditions", f"located condition not run ({state.status})",
                            f"'{condition_id}' from '{state.source}': {state.reason}")
    if condition_id not in conditions:
        raise ProtocolError(file, "conditions", "unknown condition", f"'{condition_id}'")
    if not 1 <= session <= study.sessions:
        raise ProtocolError(file, "sessions", "session index out of range",
                            f"{session} not in 1..{study.sessions}")
    condition = conditions[condition_id]
    model = protocol.noise_models[study.noise]
    entropy = seeds.session_entropy(study.seed, protocol.sha256, study_id, condition_id,
                                    session)
    session_seed = seeds.session_seed(entropy)
    session_noise = seeds.session_nuisance(model, entropy)
    terrain = platform.resolve_terrain(protocol.terrain, condition.terrain,
                                       condition.terrain_overrides)
    vehicle = platform.resolve_vehicle(protocol.vehicle, study.vehicle_overrides)
    arms = {a.id: a for a in study.arms}
    controllers = {arm_id: controller_of(protocol, study_id, arm, condition, calibration)
                   for arm_id, arm in arms.items()}
    runs = []
    for pair in range(1, study.pairs_per_session + 1):
        nuisance = {**session_noise, **seeds.pair_nuisance(model, entropy, pair)}
        for order, arm_id in enumerate(seeds.arm_order(list(arms), entropy, pair)):
            runs.append({
                "run_id": run_id(study_id, condition_id, session, pair, arm_id),
                "meta": {"study": study_id, "condition": condition_id, "session": session,
                         "pair": pair, "arm": arm_id, "order": order},
                "terrain": terrain,
                "entry_speed_mps": condition.entry_speed_mps,
                "controller": controllers[arm_id],
                "vehicle": vehicle,
                "nuisance": nuisance,
                "timeout_s": study.timeout_s,
                "physics_dt_s": study.physics_dt_s,
            })
    seeds_info = {"session_seed": session_seed, "entropy": [str(e) for e in entropy]}
    return {"session": {"study": study_id, "condition": condition_id, "session": session,
                        "seed": session_seed, "nuisance": session_noise},
            "provenance": {**provenance, "seeds": seeds_info},
            "runs": runs}
