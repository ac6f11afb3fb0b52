"""Studies with selector or speed-gated arms (paper Sec. III-C: DART-S selects a preset
from the calibration's tables; the speed gate reads the calibration's gate table).

Such a study names, in ``calibrated_by``, a calibration study of the profile (and a study
without such arms names none); that study classes and calibrates the terrain of every
condition the study may run (for a located condition: every condition of its boundary
study, since any may be chosen). A speed-gated arm's calibration has a ``gate_rule`` (so it
yields gate.parquet) and a point of each condition's class at its exact ramp angle: the
gate interpolates in speed only. A selector arm's params merged over its controller's still
satisfy the controllers schema (``check_merged_selector``, which the audits use too)."""

from pipeline.protocol import controller_params, located, model, platform, points, schemas
from pipeline.protocol.errors import ProtocolError


def _candidate_conditions(protocol, study_id: str):
    """(field, condition, note) of every condition a study may run: a declared one
    (field ``conditions[i].terrain``), and for a located one every condition of its
    boundary study (field ``conditions[i].located_from``), since any may be chosen."""
    for index, condition in enumerate(protocol.study_docs[study_id]["conditions"]):
        if not located.is_located(condition):
            yield f"conditions[{index}].terrain", condition, ""
            continue
        source = condition["located_from"]
        for candidate in protocol.study_docs[source]["conditions"]:
            yield (f"conditions[{index}].located_from", candidate,
                   f" (condition '{candidate['id']}' of boundary study '{source}', which "
                   "the located condition may take)")


def check_selector_study(protocol, study_id: str) -> None:
    """Selector and speed-gated arms need ``calibrated_by`` (and it needs one): a
    calibration study of the profile that classes every condition's terrain; an arm's
    merged selector params must still satisfy the controllers schema; a speed-gated arm's
    calibration yields the gate table and covers every condition's class and exact ramp
    angle (``check_gated_conditions``)."""
    rel = f"studies/{study_id}.yaml"
    file = protocol.path(rel)
    study = protocol.documents[rel]
    controllers = [protocol.controller_docs[arm["controller"]] for arm in study["arms"]]
    selector_arms = [i for i, c in enumerate(controllers) if c["action"] == "selector"]
    gated_arms = [i for i, c in enumerate(controllers) if c["speed_gate"]]
    calibration_id = study.get("calibrated_by")
    if calibration_id is None:
        for arms, what, embeds in ((selector_arms, "a selector arm", "the tables"),
                                   (gated_arms, "a speed-gated arm", "the gate table")):
            if arms:
                raise ProtocolError(file, "calibrated_by", f"required: the study has {what}",
                                    f"arm '{study['arms'][arms[0]]['id']}' embeds {embeds} "
                                    "of a calibration study")
        return
    if not selector_arms and not gated_arms:
        raise ProtocolError(file, "calibrated_by", "the study has no selector or speed-gated arm",
                            "remove calibrated_by or add an arm with a selector or speed-gated "
                            "controller")
    if "calibration" not in protocol.study_docs.get(calibration_id, {}):
        raise ProtocolError(file, "calibrated_by", "unknown calibration study",
                            f"'{calibration_id}' is not a calibration study of profile "
                            f"'{protocol.profile}'")
    classes = protocol.study_docs[calibration_id]["calibration"]["profile_classes"]
    calibrated = {p["profile_class"] for p in points.calibration_points(protocol,
                                                                 calibration_id).values()}
    for where, condition, note in _candidate_conditions(protocol, study_id):
        cls = classes.get(condition["terrain"])
        if cls is None:
            raise ProtocolError(file, where, "terrain has no profile class",
                                f"'{condition['terrain']}'{note} is not in calibration."
                                f"profile_classes of study '{calibration_id}'")
        if cls not in calibrated:
            raise ProtocolError(file, where, "profile class not calibrated",
                                f"no condition of study '{calibration_id}' is of class "
                                f"'{cls}'{note}")
    if gated_arms:
        check_gated_conditions(protocol, study_id, study["arms"][gated_arms[0]]["id"])
    for index in selector_arms:
        arm = study["arms"][index]
        if "params" in arm:
            check_merged_selector(protocol, arm["controller"], arm["params"], file,
                                  f"arms[{index}].params")


def check_gated_conditions(protocol, study_id: str, arm_id: str) -> None:
    """A study with a speed-gated arm (``arm_id``, the first): its calibration study has a
    ``gate_rule`` (so it yields gate.parquet), and every condition it may run has a ramp
    angle at which that study has a calibration point of the condition's class. The gate
    reads the rows at exactly the condition's designed angle (``gatetable.gate_rows``): it
    interpolates in speed only, so another angle is refused here, not approximated."""
    file = protocol.path(f"studies/{study_id}.yaml")
    calibration_id = protocol.study_docs[study_id]["calibrated_by"]
    block = protocol.study_docs[calibration_id]["calibration"]
    if "gate_rule" not in block:
        raise ProtocolError(file, "calibrated_by", "the calibration study has no gate_rule",
                            f"arm '{arm_id}' is speed-gated and embeds gate.parquet, which "
                            f"study '{calibration_id}' yields only with calibration.gate_rule")
    classes = block["profile_classes"]
    covered = {(p["profile_class"], p["angle_deg"])
               for p in points.calibration_points(protocol, calibration_id).values()}
    for where, condition, note in _candidate_conditions(protocol, study_id):
        point = points.calibration_point(protocol, classes, model.Condition.from_doc(condition))
        if point["angle_deg"] is None:
            raise ProtocolError(file, where, "a speed-gated arm needs a ramp angle",
                                f"terrain '{condition['terrain']}'{note} has angle_deg null "
                                f"(arm '{arm_id}')")
        if (point["profile_class"], point["angle_deg"]) not in covered:
            angles = sorted(a for c, a in covered if c == point["profile_class"])
            raise ProtocolError(file, where, "ramp angle not calibrated for the speed gate",
                                f"study '{calibration_id}' has no point of class "
                                f"'{point['profile_class']}' at {point['angle_deg']:g} deg"
                                f"{note} (its angles: {', '.join(f'{a:g}' for a in angles)}); "
                                f"the gate table is read at the exact angle (arm '{arm_id}')")


def check_merged_selector(protocol, controller: str, params: dict, file: str,
                          where: str) -> dict:
    """``params`` deep-merged over selector ``controller``'s params must still satisfy the
    controllers schema's ``$defs.params`` (``controller_params.check_merged``) and
    ``$defs.selector``; errors name ``<where>.selector.<key>``.
    Returns the merged ``selector`` mapping."""
    controller_params.check_merged(protocol, controller, params, file, where)
    schema = schemas.load_schema("controllers")
    selector_schema = {"$defs": schema["$defs"], "$ref": "#/$defs/selector"}
    merged = platform.deep_merge(protocol.controller_docs[controller].get("params", {}), params)
    try:
        schemas.validate(merged.get("selector"), selector_schema, file)
    except ProtocolError as exc:
        field = f"{where}.selector" + (f".{exc.field}" if exc.field else "")
        raise ProtocolError(file, field, exc.rule,
                            f"{exc.detail} (merged over controller '{controller}')") from None
    return merged["selector"]
