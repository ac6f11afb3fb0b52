"""The identification method of an identification profile (docs/identification.md): what
its schema cannot say.

- its id equals its file name; parameter, condition and target ids are unique;
- every parameter is one the stage knows (``pipeline.identify.parameters.PARAMETERS``),
  with low < high (low > 0 on a log scale);
- every condition names a terrain profile, a noise model and a *baseline* controller:
  neutral ground action with no airborne law or DART, or, on flat ground at zero speed
  only, a static preset (the static-authority runs). Never a preset, timed, torque-bias,
  selector or speed-gated arm on a jump: those are the treatments tested afterwards;
- entry speed 0 exactly on flat ground, above 0 on a ramp;
- every target names a known quantity (``pipeline.identify.quantities.QUANTITIES``) and a
  condition (or ``all_jumps``); a static change has a reference condition, other
  quantities none; lower <= upper; a hard target has a check, a soft one none; a count
  check fits the check's pairs per condition and reads the criterion on a jump condition;
- the Sobol points are a power of two (a balanced Sobol sample), the check's candidates no
  more than the points.
"""

from pipeline.protocol.errors import ProtocolError
from pipeline.protocol.identification import ALL_JUMPS
from pipeline.protocol.rules.common import file_named

BASELINE_GROUND = ("neutral",)
"""Ground actions of a baseline jump arm (neutral suspension)."""
BASELINE_AIRBORNE = ("none", "dart")
"""Airborne laws of a baseline arm: coasting wheels or DART."""
STATIC_ACTIONS = ("neutral", "static", "nose_down")
"""Ground actions allowed on flat ground at zero speed (static authority, Table I)."""


def _unique(doc, key: str, file: str) -> None:
    seen: set[str] = set()
    for i, item in enumerate(doc[key]):
        if item["id"] in seen:
            raise ProtocolError(file, f"{key}[{i}].id", "duplicate id", f"'{item['id']}'")
        seen.add(item["id"])


def check_identification(protocol) -> None:
    """Refuse an identification method that breaks a rule of the module docstring."""
    # deferred: pipeline.identify reads runs (pandas, analysis); only an identification
    # profile needs its ids, and every study job loads the rules
    from pipeline.identify.parameters import PARAMETERS
    from pipeline.identify.quantities import PAIRED_QUANTITIES, QUANTITIES

    name = protocol.profile_doc["identification"]
    rel = f"identification/{name}.yaml"
    file = protocol.path(rel)
    file_named(protocol, rel, "identification")
    doc = protocol.documents[rel]
    for key in ("parameters", "conditions", "targets"):
        _unique(doc, key, file)
    for i, p in enumerate(doc["parameters"]):
        where = f"parameters[{i}]"
        if p["id"] not in PARAMETERS:
            raise ProtocolError(file, f"{where}.id", "unknown parameter",
                                f"'{p['id']}' (known: {', '.join(PARAMETERS)})")
        if not p["low"] < p["high"]:
            raise ProtocolError(file, f"{where}.high", "must exceed low",
                                f"low {p['low']} >= high {p['high']}")
        if p["scale"] == "log" and p["low"] <= 0:
            raise ProtocolError(file, f"{where}.low", "must be > 0 on a log scale",
                                f"{p['low']}")
    terrains = protocol.terrain["profiles"]
    noise = protocol.noise_models
    conditions = {}
    for i, c in enumerate(doc["conditions"]):
        where = f"conditions[{i}]"
        if c["terrain"] not in terrains:
            raise ProtocolError(file, f"{where}.terrain", "unknown terrain profile",
                                f"'{c['terrain']}' is not in terrain.yaml")
        if c["noise"] not in noise:
            raise ProtocolError(file, f"{where}.noise", "unknown noise model",
                                f"'{c['noise']}' is not in noise.yaml")
        if c["controller"] not in protocol.controllers:
            raise ProtocolError(file, f"{where}.controller", "unknown controller",
                                f"'{c['controller']}' is not in controllers.yaml")
        flat = terrains[c["terrain"]]["profile"] == "flat"
        if flat != (c["entry_speed_mps"] == 0.0):
            raise ProtocolError(file, f"{where}.entry_speed_mps",
                                "0 on flat ground and only there",
                                f"{c['entry_speed_mps']} on '{c['terrain']}'")
        ctrl = protocol.controllers[c["controller"]]
        actions = STATIC_ACTIONS if flat else BASELINE_GROUND
        if (ctrl.action not in actions or ctrl.airborne not in BASELINE_AIRBORNE
                or ctrl.speed_gate):
            raise ProtocolError(file, f"{where}.controller", "not a baseline arm",
                                f"'{c['controller']}' ({ctrl.action}, airborne "
                                f"{ctrl.airborne}, speed gate {ctrl.speed_gate}); a jump "
                                "runs neutral or DART only, flat ground also a static "
                                "preset")
        conditions[c["id"]] = c
    design = doc["design"]
    pairs = design["check"]["sessions"] * design["check"]["pairs_per_session"]
    for i, t in enumerate(doc["targets"]):
        where = f"targets[{i}]"
        if t["quantity"] not in QUANTITIES:
            raise ProtocolError(file, f"{where}.quantity", "unknown quantity",
                                f"'{t['quantity']}' (known: {', '.join(QUANTITIES)})")
        if t["condition"] != ALL_JUMPS and t["condition"] not in conditions:
            raise ProtocolError(file, f"{where}.condition", "unknown condition",
                                f"'{t['condition']}' is not a condition (or {ALL_JUMPS})")
        paired = t["quantity"] in PAIRED_QUANTITIES
        if paired != ("reference" in t):
            raise ProtocolError(file, f"{where}.reference",
                                "a static change and only it has a reference",
                                f"quantity '{t['quantity']}'")
        if paired and (t["reference"] not in conditions or t["condition"] == ALL_JUMPS):
            raise ProtocolError(file, f"{where}.reference", "unknown condition",
                                f"'{t['reference']}'")
        if "lower" in t and "upper" in t and t["lower"] > t["upper"]:
            raise ProtocolError(file, f"{where}.upper", "must be >= lower",
                                f"{t['upper']} < {t['lower']}")
        if t["hard"] != ("check" in t):
            raise ProtocolError(file, f"{where}.check", "a hard target and only it has a check",
                                f"hard: {t['hard']}")
        check = t.get("check") or {}
        counts = [k for k in ("max_successes", "min_successes") if k in check]
        for key in counts:
            if check[key] > pairs:
                raise ProtocolError(file, f"{where}.check.{key}", "more than the check's pairs",
                                    f"{check[key]} > {pairs} = sessions x pairs_per_session")
            if t["condition"] == ALL_JUMPS or conditions[t["condition"]]["entry_speed_mps"] == 0:
                raise ProtocolError(file, f"{where}.check.{key}",
                                    "a count check reads one jump condition",
                                    f"condition '{t['condition']}'")
    points = design["sobol"]["points"]
    if points & (points - 1):
        raise ProtocolError(file, "design.sobol.points", "must be a power of two",
                            f"{points} (a balanced Sobol sample)")
    if design["check"]["candidates"] > points:
        raise ProtocolError(file, "design.check.candidates", "more than the Sobol points",
                            f"{design['check']['candidates']} > {points}")
