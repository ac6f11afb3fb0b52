"""Boundary studies: the stage-1 scans that locate the condition stage 2 runs (paper
Sec. V; the selection rule is ``pipeline.protocol.selection_rule``).

The block's baseline and treatment arms are two different arms of the study and its
selection rule is valid; the conditions and endpoint fit the rule: a grid scan counts a
binary success endpoint at distinct grid points (designed angle, entry speed), each with a
ramp angle; a speed ladder takes a continuous contrast endpoint (one of the claims
schema's, not binary) at distinct entry speeds on one ramp (one terrain, one set of
overrides), so that its points differ in speed only."""

from pipeline.protocol import points, schemas, selection_rule
from pipeline.protocol.errors import ProtocolError
from pipeline.protocol.rules.common import check_arm_pair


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
    check_arm_pair(block, ("baseline_arm", "treatment_arm"), {a["id"] for a in study["arms"]},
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
