"""Rules of each study's document and of the profile's studies together.

One study: it is named by its file; it has at least ``MIN_SESSIONS`` sessions (a
session-level test needs two) and ``MIN_PAIRS`` paired repetitions per session (every arm
once per pair; paper Sec. IV); its physics step divides the vehicle's control step into
whole sub-steps; its noise model, terrains and controllers exist; its condition and arm ids
are unique; a located condition has a valid source and its study is neither a calibration
nor a boundary scan (their conditions are fixed points); an arm sets no gate table (the
pipeline embeds it) and its params merged over its controller's are params the simulator
accepts; its vehicle and terrain overrides leave ``vehicle.yaml`` and ``terrain.yaml`` valid
under their schemas.

All studies: each has its own seed, so that no two (in particular a calibration study and
the studies it calibrates) share a session seed stream. The endpoints' control period is the
one the vehicle runs at (``vehicle.yaml`` ``run.control_dt_s``)."""

import copy
from collections import Counter

from pipeline.protocol import controller_params, located, platform, sanity, schemas
from pipeline.protocol.errors import ProtocolError
from pipeline.protocol.rules.common import file_named

MIN_SESSIONS = 2
MIN_PAIRS = 1


def _unique(items: list[dict], key: str, file: str, where: str) -> None:
    counts = Counter(item[key] for item in items)
    for index, item in enumerate(items):
        if counts[item[key]] > 1:
            raise ProtocolError(file, f"{where}[{index}].{key}", "duplicate id",
                                f"'{item[key]}' appears {counts[item[key]]} times")


def check_study(protocol, study_id: str) -> None:
    """Counts, unique ids and references of one study."""
    rel = f"studies/{study_id}.yaml"
    file = protocol.path(rel)
    study = protocol.documents[rel]
    file_named(protocol, rel, "study")
    if study["sessions"] < MIN_SESSIONS:
        raise ProtocolError(file, "sessions", f"sessions must be >= {MIN_SESSIONS}",
                            f"got {study['sessions']}: a session-level test needs two sessions")
    if study["pairs_per_session"] < MIN_PAIRS:
        raise ProtocolError(file, "pairs_per_session",
                            f"paired repetitions must be >= {MIN_PAIRS}",
                            f"got {study['pairs_per_session']}")
    sanity.check_physics_step(study, protocol.vehicle["run"]["control_dt_s"], file)
    if study["noise"] not in protocol.noise_models:
        raise ProtocolError(file, "noise", "unknown noise model",
                            f"'{study['noise']}' is not in {protocol.path('noise.yaml')}")
    _unique(study["conditions"], "id", file, "conditions")
    _unique(study["arms"], "id", file, "arms")
    terrains = platform.terrain_profiles(protocol.terrain)
    for index, condition in enumerate(study["conditions"]):
        if located.is_located(condition):
            located.check_source(protocol, study_id, index)
            for block in ("calibration", "boundary"):
                if block in study:
                    raise ProtocolError(file, f"conditions[{index}].located_from",
                                        f"a study with a {block} block has no located "
                                        "conditions", "its conditions are fixed points")
            continue
        if condition["terrain"] not in terrains:
            raise ProtocolError(file, f"conditions[{index}].terrain", "unknown terrain",
                                f"'{condition['terrain']}' is not in "
                                f"{protocol.path('terrain.yaml')}")
    for index, arm in enumerate(study["arms"]):
        if arm["controller"] not in protocol.controller_docs:
            raise ProtocolError(file, f"arms[{index}].controller", "unknown controller",
                                f"'{arm['controller']}' is not in "
                                f"{protocol.path('controllers.yaml')}")
        if "gate_table" in arm.get("params", {}):
            raise ProtocolError(file, f"arms[{index}].params.gate_table",
                                "the gate table is embedded by the pipeline",
                                "use a speed-gated controller and calibrated_by; the table "
                                "comes from the calibration's gate.parquet")
        if "params" in arm:
            controller_params.check_merged(protocol, arm["controller"], arm["params"], file,
                                           f"arms[{index}].params")


def check_overrides(protocol, study_id: str) -> None:
    """Study overrides must leave vehicle.yaml and terrain.yaml valid under their schemas."""
    rel = f"studies/{study_id}.yaml"
    file = protocol.path(rel)
    study = protocol.documents[rel]

    def revalidate(document, schema_name, field):
        try:
            schemas.validate(document, schemas.load_schema(schema_name), file)
        except ProtocolError as exc:
            raise ProtocolError(file, field, exc.rule,
                                f"{exc.field}: {exc.detail} (after applying the overrides)"
                                ) from None

    if study.get("vehicle_overrides"):
        merged = platform.resolve_vehicle(protocol.vehicle, study["vehicle_overrides"])
        revalidate(merged, "vehicle", "vehicle_overrides")
    for index, condition in enumerate(study["conditions"]):
        if condition.get("terrain_overrides"):
            terrain = copy.deepcopy(protocol.terrain)
            terrain["profiles"][condition["terrain"]] = platform.resolve_terrain(
                protocol.terrain, condition["terrain"], condition["terrain_overrides"])
            revalidate(terrain, "terrain", f"conditions[{index}].terrain_overrides")


def check_seeds(protocol) -> None:
    """Every study of a profile has its own seed, so that no two studies (in particular a
    calibration study and the studies it calibrates) share a session seed stream, even
    under a renaming of studies or conditions."""
    seen: dict[int, str] = {}
    for study_id, study in protocol.study_docs.items():
        if study["seed"] in seen:
            raise ProtocolError(protocol.path(f"studies/{study_id}.yaml"), "seed",
                                "duplicate study seed",
                                f"{study['seed']} is also the seed of study "
                                f"'{seen[study['seed']]}'")
        seen[study["seed"]] = study_id


def check_control_period(protocol) -> None:
    """Endpoints must use the control period the vehicle runs at."""
    vehicle_dt = protocol.vehicle.get("run", {}).get("control_dt_s")
    endpoint_dt = protocol.endpoints["control_period_s"]
    if vehicle_dt is not None and vehicle_dt != endpoint_dt:
        raise ProtocolError(protocol.path("endpoints.yaml"), "control_period_s",
                            "must equal vehicle.yaml run.control_dt_s",
                            f"{endpoint_dt} != {vehicle_dt}")
