"""Protocol rules a JSON Schema cannot express: references, counts, uniqueness."""

import copy
from collections import Counter

from pipeline import platform
from pipeline.errors import ProtocolError

MIN_SESSIONS = 2
MIN_PAIRS = 1


def _unique(items: list[dict], key: str, file: str, where: str) -> None:
    counts = Counter(item[key] for item in items)
    for index, item in enumerate(items):
        if counts[item[key]] > 1:
            raise ProtocolError(file, f"{where}[{index}].{key}", "duplicate id",
                                f"'{item[key]}' appears {counts[item[key]]} times")


def _file_named(protocol, rel: str, key: str) -> None:
    document = protocol.documents[rel]
    stem = rel.rpartition("/")[2].removesuffix(".yaml")
    if document[key] != stem:
        raise ProtocolError(protocol.path(rel), key, "must equal the file name",
                            f"'{document[key]}' in {stem}.yaml")


def check_study(protocol, study_id: str) -> None:
    """Counts, unique ids and references of one study."""
    rel = f"studies/{study_id}.yaml"
    file = protocol.path(rel)
    study = protocol.documents[rel]
    _file_named(protocol, rel, "study")
    if study["sessions"] < MIN_SESSIONS:
        raise ProtocolError(file, "sessions", f"sessions must be >= {MIN_SESSIONS}",
                            f"got {study['sessions']}: a session-level test needs two sessions")
    if study["pairs_per_session"] < MIN_PAIRS:
        raise ProtocolError(file, "pairs_per_session",
                            f"paired repetitions must be >= {MIN_PAIRS}",
                            f"got {study['pairs_per_session']}")
    if study["noise"] not in protocol.noise_models:
        raise ProtocolError(file, "noise", "unknown noise model",
                            f"'{study['noise']}' is not in {protocol.path('noise.yaml')}")
    _unique(study["conditions"], "id", file, "conditions")
    _unique(study["arms"], "id", file, "arms")
    terrains = platform.terrain_profiles(protocol.terrain)
    for index, condition in enumerate(study["conditions"]):
        if condition["terrain"] not in terrains:
            raise ProtocolError(file, f"conditions[{index}].terrain", "unknown terrain",
                                f"'{condition['terrain']}' is not in "
                                f"{protocol.path('terrain.yaml')}")
    for index, arm in enumerate(study["arms"]):
        if arm["controller"] not in protocol.controllers:
            raise ProtocolError(file, f"arms[{index}].controller", "unknown controller",
                                f"'{arm['controller']}' is not in "
                                f"{protocol.path('controllers.yaml')}")


def check_overrides(protocol, study_id: str) -> None:
    """Study overrides must leave vehicle.yaml and terrain.yaml valid under their schemas."""
    from pipeline import protocol as loader

    rel = f"studies/{study_id}.yaml"
    file = protocol.path(rel)
    study = protocol.documents[rel]

    def revalidate(document, schema_name, field):
        try:
            loader.validate(document, loader.load_schema(schema_name), file)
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


def check_family(protocol, family_id: str, seen_contrasts: dict[str, str]) -> None:
    """References of one claim family: its study, conditions, arms and gate sets."""
    rel = f"claims/{family_id}.yaml"
    file = protocol.path(rel)
    family = protocol.documents[rel]
    _file_named(protocol, rel, "family")
    if family["study"] not in protocol.profile_doc["studies"]:
        raise ProtocolError(file, "study", "unknown study",
                            f"'{family['study']}' is not a study of profile "
                            f"'{protocol.profile}'")
    study = protocol.studies[family["study"]]
    conditions = {c["id"] for c in study["conditions"]}
    arms = {a["id"] for a in study["arms"]}
    for index, contrast in enumerate(family["contrasts"]):
        where = f"contrasts[{index}]"
        if contrast["id"] in seen_contrasts:
            raise ProtocolError(file, f"{where}.id", "duplicate contrast id",
                                f"'{contrast['id']}' is also in {seen_contrasts[contrast['id']]}")
        seen_contrasts[contrast["id"]] = file
        if contrast["condition"] not in conditions:
            raise ProtocolError(file, f"{where}.condition", "unknown condition",
                                f"'{contrast['condition']}' is not a condition of study "
                                f"'{family['study']}'")
        for key in ("arm_a", "arm_b"):
            if contrast[key] not in arms:
                raise ProtocolError(file, f"{where}.{key}", "unknown arm",
                                    f"'{contrast[key]}' is not an arm of study "
                                    f"'{family['study']}' (arms: {', '.join(sorted(arms))})")
        if contrast["arm_a"] == contrast["arm_b"]:
            raise ProtocolError(file, f"{where}.arm_b", "arms of a contrast must differ",
                                f"both are '{contrast['arm_a']}'")
        if contrast["gates"] not in protocol.gate_sets:
            raise ProtocolError(file, f"{where}.gates", "unknown gate set",
                                f"'{contrast['gates']}' is not in {protocol.path('gates.yaml')}")


def check_control_period(protocol) -> None:
    """Endpoints must use the control period the vehicle runs at."""
    vehicle_dt = protocol.vehicle.get("run", {}).get("control_dt_s")
    endpoint_dt = protocol.endpoints["control_period_s"]
    if vehicle_dt is not None and vehicle_dt != endpoint_dt:
        raise ProtocolError(protocol.path("endpoints.yaml"), "control_period_s",
                            "must equal vehicle.yaml run.control_dt_s",
                            f"{endpoint_dt} != {vehicle_dt}")


def check(protocol) -> None:
    """Run every semantic rule; raise ``ProtocolError`` at the first violation."""
    _file_named(protocol, f"profiles/{protocol.profile}.yaml", "profile")
    check_control_period(protocol)
    for study_id in protocol.profile_doc["studies"]:
        check_study(protocol, study_id)
        check_overrides(protocol, study_id)
    seen: dict[str, str] = {}
    for family_id in protocol.profile_doc["claims"]:
        check_family(protocol, family_id, seen)
