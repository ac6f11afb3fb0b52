"""Protocol rules a JSON Schema cannot express: references, counts, uniqueness."""

import copy
import math
from collections import Counter

from pipeline.protocol import (
    controller_params,
    located,
    model,
    platform,
    points,
    sanity,
    schemas,
    selection_rule,
)
from pipeline.protocol.errors import ProtocolError

MIN_SESSIONS = 2
MIN_PAIRS = 1
CALIBRATION_ACTIONS = ("neutral", "static", "timed")
"""Ground actions of calibration arms: the DART arm (neutral) and the forced presets."""
DART_LAWS = ("dart", "dart_unguarded")
WEIGHT_SUM_TOL = 1e-12
"""Largest |sum of the weights| of a weighted contrast (analysis._checks uses the same)."""


def _unique(items: list[dict], key: str, file: str, where: str) -> None:
    counts = Counter(item[key] for item in items)
    for index, item in enumerate(items):
        if counts[item[key]] > 1:
            raise ProtocolError(file, f"{where}[{index}].{key}", "duplicate id",
                                f"'{item[key]}' appears {counts[item[key]]} times")


def _check_arms(named: dict[str, str], arms: set[str], study_id: str, file: str) -> None:
    """Every value of ``named`` (field path -> arm id) is an arm of the study."""
    for where, arm in named.items():
        if arm not in arms:
            raise ProtocolError(file, where, "unknown arm",
                                f"'{arm}' is not an arm of study '{study_id}' "
                                f"(arms: {', '.join(sorted(arms))})")


def _check_arm_pair(block: dict, keys: tuple[str, str], arms: set[str], study_id: str,
                    file: str, where: str, differ_rule: str) -> None:
    """``block[keys[0]]`` and ``block[keys[1]]`` name two different arms of the study."""
    _check_arms({f"{where}.{key}": block[key] for key in keys}, arms, study_id, file)
    if block[keys[0]] == block[keys[1]]:
        raise ProtocolError(file, f"{where}.{keys[1]}", differ_rule,
                            f"both are '{block[keys[0]]}'")


def _check_zero_sum(weights: dict, file: str, where: str) -> None:
    """The weights of a contrast sum to zero (math.fsum within WEIGHT_SUM_TOL, as
    ``analysis._checks.check_weights``); ``where`` names the mapping."""
    total = math.fsum(weights.values())
    if abs(total) > WEIGHT_SUM_TOL:
        raise ProtocolError(file, where, "weights must sum to zero",
                            f"sum is {total:g} over "
                            + ", ".join(f"{key}: {w:g}" for key, w in weights.items()))


def _check_weights(weights: dict, arms: set[str], study_id: str, file: str,
                   where: str) -> None:
    """A weighted contrast: its arms are arms of the study and its weights sum to zero.
    The schema gives at least two arms with nonzero weights."""
    _check_arms({f"{where}.weights.{arm}": arm for arm in weights}, arms, study_id, file)
    _check_zero_sum(weights, file, f"{where}.weights")


def _check_condition_weights(weights: dict, conditions: set[str], study_id: str, file: str,
                             where: str) -> None:
    """A condition-weighted contrast: its conditions are conditions of the study and its
    weights sum to zero. The schema gives at least two conditions with nonzero weights."""
    for condition in weights:
        if condition not in conditions:
            raise ProtocolError(file, f"{where}.conditions.{condition}", "unknown condition",
                                f"'{condition}' is not a condition of study '{study_id}' "
                                f"(conditions: {', '.join(sorted(conditions))})")
    _check_zero_sum(weights, file, f"{where}.conditions")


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


def check_controllers(protocol) -> None:
    """Only a selector controller takes ``params.selector`` (the schema checks its keys);
    no controller sets ``params.gate_table``: the pipeline embeds it from the calibration's
    gate.parquet (a hand-written table would not be the calibration's)."""
    for name, controller in protocol.controller_docs.items():
        if controller["action"] != "selector" and "selector" in controller.get("params", {}):
            raise ProtocolError(protocol.path("controllers.yaml"),
                                f"controllers.{name}.params.selector",
                                "only a selector controller takes selector params",
                                f"action is '{controller['action']}'")
        if "gate_table" in controller.get("params", {}):
            raise ProtocolError(protocol.path("controllers.yaml"),
                                f"controllers.{name}.params.gate_table",
                                "the gate table is embedded by the pipeline",
                                "set speed_gate: true and calibrated_by in the study; the "
                                "table comes from its calibration's gate.parquet")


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
            _check_merged_selector(protocol, arm["controller"], arm["params"], file,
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


def _check_merged_selector(protocol, controller: str, params: dict, file: str,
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


ESTIMATE_OFFSETS = ("angle_estimate_offset_deg", "speed_estimate_offset_mps")
"""Selector keys the perturbation audit's grid and the branch-fidelity suite set
(docs/selector.md section 6)."""


def _check_audited_selector(protocol, block: dict, file, where: str, offsets_rule: str
                            ) -> dict:
    """An audit block's controller: it exists, is a selector without the speed gate (the
    audit's planned speed is the calibration point's), its params merged with the block's
    satisfy the selector schema and leave the estimate offsets to the audit. Returns the
    merged ``params.selector``."""
    name = block["controller"]
    controller = protocol.controller_docs.get(name)
    if controller is None:
        raise ProtocolError(file, f"{where}.controller", "unknown controller",
                            f"'{name}' is not in {protocol.path('controllers.yaml')}")
    if controller["action"] != "selector":
        raise ProtocolError(file, f"{where}.controller", "the audit needs a selector controller",
                            f"'{name}' has action '{controller['action']}'")
    if controller["speed_gate"]:
        raise ProtocolError(file, f"{where}.controller",
                            "the audited selector runs without the speed gate",
                            f"'{name}': the planned speed is the calibration point's speed")
    selector = _check_merged_selector(protocol, name, block.get("params", {}), file,
                                      f"{where}.params")
    own = block.get("params", {}).get("selector", {})
    for key in ESTIMATE_OFFSETS:
        if key in selector:
            field = f"{where}.params.selector.{key}" if key in own else f"{where}.controller"
            raise ProtocolError(file, field, offsets_rule,
                                f"'{key}' is set (controller '{name}'); remove it")
    return selector


def check_perturbation_audit(protocol, study_id: str) -> None:
    """A calibration study's ``calibration.perturbation_audit``: an audited selector
    (:func:`_check_audited_selector`) whose estimate offsets the grid sets."""
    rel = f"studies/{study_id}.yaml"
    block = protocol.documents[rel]["calibration"].get("perturbation_audit")
    if block is not None:
        _check_audited_selector(protocol, block, protocol.path(rel),
                                "calibration.perturbation_audit",
                                "the audit grid sets the estimate offsets")


def check_branch_fidelity(protocol, study_id: str) -> None:
    """A calibration study's ``calibration.branch_fidelity``: an audited selector
    (:func:`_check_audited_selector`) whose estimate offsets the query suite sets, of
    variant ``joint`` (pipeline/audits/branch_spec.py states the joint rule: outcome evidence and
    interval transition)."""
    rel = f"studies/{study_id}.yaml"
    file = protocol.path(rel)
    block = protocol.documents[rel]["calibration"].get("branch_fidelity")
    if block is None:
        return
    where = "calibration.branch_fidelity"
    selector = _check_audited_selector(protocol, block, file, where,
                                       "the query suite sets the estimate offsets")
    if selector["variant"] != "joint":
        own = block.get("params", {}).get("selector", {})
        field = f"{where}.params.selector.variant" if "variant" in own else f"{where}.controller"
        raise ProtocolError(file, field, "the branch specification is the joint selector's",
                            f"variant '{selector['variant']}' (controller "
                            f"'{block['controller']}'); pipeline/audits/branch_spec.py states the "
                            "joint rule only")


def check_boundary(protocol, study_id: str) -> None:
    """A boundary study: its arms exist and differ, its rule is valid, and its conditions
    and endpoint fit the rule: a grid scan (``largest_success_gap``) counts a binary
    success endpoint at distinct grid points (designed angle, entry speed) with a ramp
    angle; a speed ladder (``most_negative_effect``) takes a continuous contrast endpoint
    at distinct entry speeds on one ramp."""
    rel = f"studies/{study_id}.yaml"
    file = protocol.path(rel)
    study = protocol.documents[rel]
    block = study["boundary"]
    _check_arm_pair(block, ("baseline_arm", "treatment_arm"), {a["id"] for a in study["arms"]},
                    study_id, file, "boundary", "baseline and treatment arms must differ")
    rule = selection_rule.SelectionRule.from_protocol(block["selection"], file,
                                                      "boundary.selection")
    scan = points.scan_points(protocol, study_id)
    if rule.kind == selection_rule.GRID_RULE:
        if block["endpoint"] not in selection_rule.ENDPOINTS:
            raise ProtocolError(file, "boundary.endpoint",
                                "a grid scan counts a binary success endpoint",
                                f"'{block['endpoint']}' is not one of "
                                f"{', '.join(selection_rule.ENDPOINTS)}")
        keys = dict(scan)
        what = "grid point"
    else:
        _check_ladder_endpoint(block["endpoint"], file)
        if len({(c["terrain"], repr(c.get("terrain_overrides"))) for c in study["conditions"]}) > 1:
            raise ProtocolError(file, "conditions", "a speed ladder runs on one ramp",
                                "every condition needs the same terrain and overrides")
        keys = {c: p[1] for c, p in scan.items()}
        what = "ladder speed"
    seen: dict = {}
    for index, (condition, key) in enumerate(keys.items()):
        if rule.kind == selection_rule.GRID_RULE and key[0] is None:
            raise ProtocolError(file, f"conditions[{index}].terrain",
                                "a boundary grid point needs a ramp angle",
                                f"terrain '{study['conditions'][index]['terrain']}' has "
                                "angle_deg null")
        if key in seen:
            raise ProtocolError(file, f"conditions[{index}]", f"duplicate {what}",
                                f"{key} is also the {what} of condition '{seen[key]}'")
        seen[key] = condition


def _property_enum(node, name: str) -> list:
    """The ``enum`` of the first property ``name`` found in a JSON Schema (depth first)."""
    if isinstance(node, dict):
        prop = node.get("properties", {}).get(name)
        if isinstance(prop, dict) and "enum" in prop:
            return prop["enum"]
        children = node.values()
    elif isinstance(node, list):
        children = node
    else:
        return []
    for child in children:
        found = _property_enum(child, name)
        if found:
            return found
    return []


def _check_ladder_endpoint(endpoint: str, file: str) -> None:
    """A ladder's endpoint is a contrast endpoint (claims schema) that is not binary."""
    known = _property_enum(schemas.load_schema("claims"), "endpoint")
    if endpoint not in known or endpoint in (*selection_rule.ENDPOINTS, "tumble"):
        raise ProtocolError(file, "boundary.endpoint",
                            "a speed ladder takes a continuous contrast endpoint",
                            f"'{endpoint}' is binary or not a contrast endpoint")


def check_family(protocol, family_id: str, seen_contrasts: dict[str, str]) -> None:
    """References of one claim family: its study, conditions (one, or weights on conditions
    of the study summing to zero), arms (two different arms, or weights on arms of the
    study summing to zero) and gate sets."""
    rel = f"claims/{family_id}.yaml"
    file = protocol.path(rel)
    family = protocol.documents[rel]
    _file_named(protocol, rel, "family")
    if family["study"] not in protocol.profile_doc["studies"]:
        raise ProtocolError(file, "study", "unknown study",
                            f"'{family['study']}' is not a study of profile "
                            f"'{protocol.profile}'")
    study = protocol.study_docs[family["study"]]
    conditions = {c["id"] for c in study["conditions"]}
    arms = {a["id"] for a in study["arms"]}
    for index, contrast in enumerate(family["contrasts"]):
        where = f"contrasts[{index}]"
        _check_contrast_id(contrast, seen_contrasts, file, where)
        if "terms" in contrast:
            raise ProtocolError(file, f"{where}.terms", "terms need a cross-study family",
                                f"family '{family_id}' names one study ('{family['study']}'); "
                                "a contrast across studies belongs in a family with "
                                "studies: [...]")
        if "conditions" in contrast:
            _check_condition_weights(contrast["conditions"], conditions, family["study"],
                                     file, where)
        elif contrast["condition"] not in conditions:
            raise ProtocolError(file, f"{where}.condition", "unknown condition",
                                f"'{contrast['condition']}' is not a condition of study "
                                f"'{family['study']}'")
        if "weights" in contrast:
            _check_weights(contrast["weights"], arms, family["study"], file, where)
        else:
            _check_arm_pair(contrast, ("arm_a", "arm_b"), arms, family["study"], file,
                            where, "arms of a contrast must differ")
        _check_gate_set(protocol, contrast, file, where)


def _check_contrast_id(contrast: dict, seen_contrasts: dict[str, str], file: str,
                       where: str) -> None:
    """Contrast ids are unique over the profile's families."""
    if contrast["id"] in seen_contrasts:
        raise ProtocolError(file, f"{where}.id", "duplicate contrast id",
                            f"'{contrast['id']}' is also in {seen_contrasts[contrast['id']]}")
    seen_contrasts[contrast["id"]] = file


def _check_gate_set(protocol, contrast: dict, file: str, where: str) -> None:
    if contrast["gates"] not in protocol.gate_sets:
        raise ProtocolError(file, f"{where}.gates", "unknown gate set",
                            f"'{contrast['gates']}' is not in {protocol.path('gates.yaml')}")


def check_cross_study_family(protocol, family_id: str, seen_contrasts: dict[str, str]) -> None:
    """A cross-study family (``studies``): its studies are distinct studies of the profile,
    each used by a term; every contrast has ``terms``, each naming one of the family's
    studies, a fixed (not located) condition of it and two different arms of it, at most
    once per (study, condition), over at least two studies, with weights summing to zero.
    The schema gives at least two terms with nonzero weights and one endpoint per
    contrast (a term has no endpoint key)."""
    rel = f"claims/{family_id}.yaml"
    file = protocol.path(rel)
    family = protocol.documents[rel]
    _file_named(protocol, rel, "family")
    for index, study_id in enumerate(family["studies"]):
        if study_id not in protocol.profile_doc["studies"]:
            raise ProtocolError(file, f"studies[{index}]", "unknown study",
                                f"'{study_id}' is not a study of profile '{protocol.profile}'")
    used: set[str] = set()
    for index, contrast in enumerate(family["contrasts"]):
        where = f"contrasts[{index}]"
        _check_contrast_id(contrast, seen_contrasts, file, where)
        if "terms" not in contrast:
            raise ProtocolError(file, where, "a cross-study family holds cross-study "
                                "contrasts", f"contrast '{contrast['id']}' has no terms; a "
                                "contrast within one study belongs in a family of that study")
        seen_terms: dict[tuple[str, str], int] = {}
        for k, term in enumerate(contrast["terms"]):
            at = f"{where}.terms[{k}]"
            _check_term(protocol, family, term, file, at)
            key = (term["study"], term["condition"])
            if key in seen_terms:
                raise ProtocolError(file, at, "duplicate term",
                                    f"study '{key[0]}', condition '{key[1]}' is also "
                                    f"terms[{seen_terms[key]}]: a (study, condition) enters a "
                                    "contrast once (its sessions are one sample)")
            seen_terms[key] = k
        studies = {term["study"] for term in contrast["terms"]}
        if len(studies) < 2:
            raise ProtocolError(file, f"{where}.terms", "a cross-study contrast spans at "
                                "least two studies", f"every term is of study "
                                f"'{next(iter(studies))}'; use a contrast of that study's "
                                "own family (conditions: for several conditions)")
        used |= studies
        _check_zero_sum({f"terms[{k}]": t["weight"] for k, t in enumerate(contrast["terms"])},
                        file, f"{where}.terms")
        _check_gate_set(protocol, contrast, file, where)
    for index, study_id in enumerate(family["studies"]):
        if study_id not in used:
            raise ProtocolError(file, f"studies[{index}]", "study used by no term",
                                f"'{study_id}': remove it or add a term of it")


def _check_term(protocol, family: dict, term: dict, file: str, at: str) -> None:
    """One term of a cross-study contrast: a study of the family, a fixed condition of it,
    two different arms of it."""
    study_id = term["study"]
    if study_id not in family["studies"]:
        raise ProtocolError(file, f"{at}.study", "study not in the family",
                            f"'{study_id}' is not in studies ({', '.join(family['studies'])})")
    study = protocol.study_docs[study_id]
    conditions = {c["id"]: c for c in study["conditions"]}
    if term["condition"] not in conditions:
        raise ProtocolError(file, f"{at}.condition", "unknown condition",
                            f"'{term['condition']}' is not a condition of study '{study_id}' "
                            f"(conditions: {', '.join(sorted(conditions))})")
    if located.is_located(conditions[term["condition"]]):
        raise ProtocolError(file, f"{at}.condition", "a cross-study term needs a fixed "
                            "condition", f"'{term['condition']}' of study '{study_id}' is "
                            "located from stage 1")
    _check_arm_pair(term, ("arm_a", "arm_b"), {a["id"] for a in study["arms"]}, study_id,
                    file, at, "arms of a term must differ")


def check_control_period(protocol) -> None:
    """Endpoints must use the control period the vehicle runs at."""
    vehicle_dt = protocol.vehicle.get("run", {}).get("control_dt_s")
    endpoint_dt = protocol.endpoints["control_period_s"]
    if vehicle_dt is not None and vehicle_dt != endpoint_dt:
        raise ProtocolError(protocol.path("endpoints.yaml"), "control_period_s",
                            "must equal vehicle.yaml run.control_dt_s",
                            f"{endpoint_dt} != {vehicle_dt}")


def check_replays(protocol) -> None:
    """Every replay names a study of the profile, one of its conditions and arms, and a
    session and pair it has; no two replays draw the same file."""
    file = protocol.path(f"profiles/{protocol.profile}.yaml")
    seen: dict[tuple, int] = {}
    for index, replay in enumerate(protocol.profile_doc.get("replays", [])):
        where = f"replays[{index}]"
        if replay["study"] not in protocol.study_docs:
            raise ProtocolError(file, f"{where}.study", "unknown study",
                                f"'{replay['study']}' is not a study of profile "
                                f"'{protocol.profile}'")
        study = protocol.study_docs[replay["study"]]
        conditions = [c["id"] for c in study["conditions"]]
        if replay["condition"] not in conditions:
            raise ProtocolError(file, f"{where}.condition", "unknown condition",
                                f"'{replay['condition']}' is not a condition of study "
                                f"'{replay['study']}' (conditions: {', '.join(conditions)})")
        if (replay["study"], replay["condition"]) in protocol.located:
            raise ProtocolError(file, f"{where}.condition", "a replay needs a fixed condition",
                                f"'{replay['condition']}' is located from stage 1; replay a "
                                "declared condition")
        arms = [a["id"] for a in study["arms"]]
        for k, arm in enumerate(replay["arms"]):
            if arm not in arms:
                raise ProtocolError(file, f"{where}.arms[{k}]", "unknown arm",
                                    f"'{arm}' is not an arm of study '{replay['study']}' "
                                    f"(arms: {', '.join(arms)})")
        for key, count in (("session", "sessions"), ("pair", "pairs_per_session")):
            if replay[key] > study[count]:
                raise ProtocolError(file, f"{where}.{key}", f"{key} out of range",
                                    f"{replay[key]} > {count} = {study[count]} of study "
                                    f"'{replay['study']}'")
        key = (replay["study"], replay["condition"], replay["session"], replay["pair"])
        if key in seen:
            raise ProtocolError(file, f"{where}", "duplicate replay",
                                f"same study, condition, session and pair as "
                                f"replays[{seen[key]}] (one file per pair)")
        seen[key] = index


def check(protocol) -> None:
    """Run every semantic rule; raise ``ProtocolError`` at the first violation."""
    _file_named(protocol, f"profiles/{protocol.profile}.yaml", "profile")
    check_control_period(protocol)
    check_controllers(protocol)
    for study_id in protocol.profile_doc["studies"]:
        check_study(protocol, study_id)
        check_overrides(protocol, study_id)
    check_seeds(protocol)
    for study_id in protocol.calibration_studies:
        check_calibration(protocol, study_id)
        check_perturbation_audit(protocol, study_id)
        check_branch_fidelity(protocol, study_id)
    for study_id in protocol.profile_doc["studies"]:
        check_selector_study(protocol, study_id)
    for study_id in protocol.boundary_studies:
        check_boundary(protocol, study_id)
    seen: dict[str, str] = {}
    for family_id, family in protocol.family_docs.items():
        if "studies" in family:
            check_cross_study_family(protocol, family_id, seen)
        else:
            check_family(protocol, family_id, seen)
    check_replays(protocol)
    check_located(protocol)


def check_located(protocol) -> None:
    """Resolve every located condition from the stage-2 lock now (``located.resolve``
    refuses an entry locked under another protocol hash or naming an unknown condition),
    so that a stale lock stops the load, not a later job."""
    located.resolve(protocol, protocol.stage2_selections)
