"""Calibration studies (paper Sec. III-C: the selector's tables and the speed gate are
built from calibration runs at points of ramp-profile class, ramp angle and entry speed).

Every terrain of a condition has a profile class, every point has a ramp angle and the
points are distinct (a point is one cell of the tables); the arms are one DART (neutral)
arm plus distinct forced presets (``CALIBRATION_ACTIONS``), all flying the DART airborne
law (``DART_LAWS``) without the speed gate, so that every calibration pair compares a
preset with DART at the commanded point. The calibration's audit blocks are checked in
``rules.audits``."""

from pipeline.protocol import model, platform, points
from pipeline.protocol.errors import ProtocolError

CALIBRATION_ACTIONS = ("neutral", "static", "timed")
"""Ground actions of calibration arms: the DART arm (neutral) and the forced presets."""
DART_LAWS = ("dart", "dart_unguarded")


def check_calibration(protocol, study_id: str) -> None:
    """A calibration study: classed terrains, distinct points with a ramp angle, and arms
    that are one DART (neutral) arm plus distinct forced presets, all flying DART."""
    rel = f"studies/{study_id}.yaml"
    file = protocol.path(rel)
    study = protocol.documents[rel]
    classes = study["calibration"]["profile_classes"]
    terrains = platform.terrain_profiles(protocol.terrain)
    for name in classes:
        if name not in terrains:
            raise ProtocolError(file, f"calibration.profile_classes.{name}", "unknown terrain",
                                f"'{name}' is not in {protocol.path('terrain.yaml')}")
    seen: dict[tuple, str] = {}
    for index, condition in enumerate(study["conditions"]):
        point = points.calibration_point(protocol, classes, model.Condition.from_doc(condition))
        if point["profile_class"] is None:
            raise ProtocolError(file, f"conditions[{index}].terrain",
                                "terrain has no profile class",
                                f"'{condition['terrain']}' is not in "
                                "calibration.profile_classes")
        if point["angle_deg"] is None:
            raise ProtocolError(file, f"conditions[{index}].terrain",
                                "a calibration point needs a ramp angle",
                                f"terrain '{condition['terrain']}' has angle_deg null")
        key = tuple(point.values())
        if key in seen:
            raise ProtocolError(file, f"conditions[{index}]", "duplicate calibration point",
                                f"{key} is also the point of condition '{seen[key]}'")
        seen[key] = condition["id"]
    actions: dict[str, str] = {}
    for index, arm in enumerate(study["arms"]):
        controller = protocol.controller_docs[arm["controller"]]
        where, name = f"arms[{index}].controller", arm["controller"]
        if controller["action"] not in CALIBRATION_ACTIONS:
            raise ProtocolError(file, where, "calibration arms are neutral or a forced preset",
                                f"'{name}' has action '{controller['action']}' (allowed: "
                                f"{', '.join(CALIBRATION_ACTIONS)})")
        if controller["airborne"] not in DART_LAWS:
            raise ProtocolError(file, where, "calibration arms fly the DART airborne law",
                                f"'{name}' has airborne '{controller['airborne']}'")
        if controller["speed_gate"]:
            raise ProtocolError(file, where, "calibration arms run without the speed gate",
                                f"'{name}': the point is the commanded entry speed")
        if controller["action"] in actions:
            raise ProtocolError(file, where, "duplicate calibration action",
                                f"'{controller['action']}' is also the action of arm "
                                f"'{actions[controller['action']]}'")
        actions[controller["action"]] = arm["id"]
    if "neutral" not in actions:
        raise ProtocolError(file, "arms", "a calibration study needs a neutral (DART) arm",
                            "it is the reference arm of every calibration pair")
