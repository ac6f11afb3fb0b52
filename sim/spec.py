"""Run-spec validation (docs/interfaces.md, run spec).

``parse_run_spec`` turns the JSON mapping into a ``RunSpec`` or raises ``ValueError``
naming the field path (``controller.action``, ``terrain.rise_m``, ...) and the rule.
With ``controller.action: selector``, ``controller.params.selector`` (its embedded CalMap,
outcome and baseline tables included) becomes a ``latch.SelectorConfig``
(docs/selector.md, selector in the run loop).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING

from sim.control import baseline as baseline_table
from sim.control import calmap as calmap_table
from sim.control import outcome as outcome_table
from sim.control.approach import latch_distance
from sim.control.baseline import BaselineParams, BaselineTable
from sim.control.calmap import CalMap, CalMapParams, SupportScales
from sim.control.latch import GROUND_ACTIONS, SELECTOR_ACTIONS, SelectorConfig
from sim.control.outcome import OutcomeParams, OutcomeRule, OutcomeTable
from sim.control.selector import VARIANTS, SelectorParams
from sim.terrain import PROFILES, Terrain, build_terrain, face_rise_m, load_mesh_defaults
from sim.vehicle import GRAVITY_MPS2, Vehicle, load_vehicle

if TYPE_CHECKING:
    import pandas as pd

AIRBORNE = ("none", "dart", "dart_unguarded")
NUISANCE_DEFAULTS = {"friction_scale": 1.0, "damper_scale": 1.0, "mass_offset_kg": 0.0,
                     "speed_bias_mps": 0.0, "entry_speed_offset_mps": 0.0,
                     "start_offset_m": 0.0}
TOP_KEYS = {"run_id", "meta", "terrain", "entry_speed_mps", "controller", "vehicle",
            "nuisance", "timeout_s", "physics_dt_s"}
TERRAIN_KEYS = {"profile", "angle_deg", "rise_m", "fillet_radius_m", "lip_radius_m",
                "lip_arc_m", "gap_m", "washboard", "facet_deg", "width_m"}
CONTROL_DT_S = 0.01
SELECTOR_REQUIRED = ("variant", "profile_class", "delta_angle_deg", "delta_speed_mps",
                     "n_min_mps2", "calmap", "outcome", "baseline")
SELECTOR_OPTIONAL = ("candidates", "forced_action", "theta_half_deg", "omega_half_degps",
                     "angle_estimate_offset_deg", "speed_estimate_offset_mps", "support",
                     "baseline_support")
SUPPORT_KEYS = ("angle_scale_deg", "speed_scale_mps", "idw_power", "calmap_radius",
                "outcome_radius")
BASELINE_SUPPORT_KEYS = ("angle_tol_deg", "speed_tol_mps")


def _field_kind(column: str) -> str:
    """Type of an embedded table column: ``str`` keys, ``count`` (integer ≥ 0), ``bool``,
    otherwise a finite ``num``."""
    if column in ("profile_class", "action"):
        return "str"
    if column in ("n_pairs", "n_runs", "k_preset", "n_preset", "k_dart", "n_dart",
                  "rule_min_success_difference"):
        return "count"
    return "bool" if column == "eligible" else "num"


TABLE_FIELDS = {"calmap": calmap_table.TABLE_COLUMNS, "outcome": outcome_table.TABLE_COLUMNS,
                "baseline": baseline_table.TABLE_COLUMNS}
"""Embedded tables under controller.params.selector: one mapping per row with exactly
these keys (the rows of calmap.parquet, outcome.parquet, baseline.parquet)."""


@dataclass(frozen=True)
class RunSpec:
    run_id: str
    meta: dict
    terrain: Terrain
    entry_speed_mps: float
    action: str
    airborne: str
    speed_gate: bool
    params: dict
    vehicle: Vehicle
    nuisance: dict
    timeout_s: float
    physics_dt_s: float
    substeps: int
    target_speed_mps: float = 0.0
    """The approach's target: the entry speed with the nuisance speed offsets (m/s)."""
    t_act_s: float = 0.0
    """The latch lead time: the arm's ``controller.params.t_act_s``, else the vehicle's."""
    start_x_m: float = 0.0
    """Where the car starts (before the pair's ``start_offset_m``; ``start_x``)."""


def _num(value, where: str, *, lo=None, hi=None, lo_open=False) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise ValueError(f"{where}: must be a finite number, got {value!r}")
    if lo is not None and (value < lo or (lo_open and value == lo)):
        raise ValueError(f"{where}: must be {'>' if lo_open else '>='} {lo}, got {value!r}")
    if hi is not None and value > hi:
        raise ValueError(f"{where}: must be <= {hi}, got {value!r}")
    return float(value)


def _mapping(value, where: str) -> Mapping:
    if not isinstance(value, Mapping):
        raise ValueError(f"{where}: must be a mapping, got {type(value).__name__}")
    return value


def _unknown(m: Mapping, allowed, where: str) -> None:
    for key in m:
        if key not in allowed:
            raise ValueError(f"{where + '.' if where else ''}{key}: unknown key")


def _command(value, where: str) -> tuple[float, float, float, float]:
    if not isinstance(value, list | tuple) or len(value) != 4:
        raise ValueError(f"{where}: must be four element commands (fl fr rl rr)")
    return tuple(_num(c, f"{where}[{i}]", lo=-1.0, hi=1.0) for i, c in enumerate(value))


def _terrain(t: Mapping) -> Terrain:
    t = dict(_mapping(t, "terrain"))
    _unknown(t, TERRAIN_KEYS, "terrain")
    profile = t.get("profile")
    if profile not in PROFILES:
        raise ValueError(f"terrain.profile: must be one of {PROFILES}, got {profile!r}")
    mesh = load_mesh_defaults()
    for key in ("facet_deg", "width_m"):
        if t.get(key) is not None:
            mesh[key] = _num(t[key], f"terrain.{key}", lo=0.0, lo_open=True)
    if mesh["facet_deg"] > 0.5:
        raise ValueError("terrain.facet_deg: must be <= 0.5 (facets of 0.25-0.5 deg)")
    if profile == "flat":
        return build_terrain(t, mesh)
    _num(t.get("angle_deg"), "terrain.angle_deg", lo=0.0, hi=60.0, lo_open=True)
    _num(t.get("rise_m"), "terrain.rise_m", lo=0.0, lo_open=True)
    _num(t.get("fillet_radius_m"), "terrain.fillet_radius_m", lo=0.0, lo_open=True)
    _num(t.get("gap_m"), "terrain.gap_m", lo=0.0)
    if profile == "kicker":
        _num(t.get("lip_radius_m"), "terrain.lip_radius_m", lo=0.0, lo_open=True)
        _num(t.get("lip_arc_m"), "terrain.lip_arc_m", lo=0.0, lo_open=True)
        if t["lip_arc_m"] / t["lip_radius_m"] >= math.radians(t["angle_deg"]):
            raise ValueError("terrain.lip_arc_m: the lip turns the face past horizontal")
    else:
        for key in ("lip_radius_m", "lip_arc_m"):
            if t.get(key) is not None:
                raise ValueError(f"terrain.{key}: must be null on a tabletop")
    if face_rise_m(t) <= 0.0:
        raise ValueError("terrain.rise_m: R_f (1 - cos a) (+ lip rise) >= rise_m; "
                         "the profile has no straight face")
    wb = t.get("washboard")
    if wb is not None:
        wb = _mapping(wb, "terrain.washboard")
        _unknown(wb, {"amplitude_m", "wavelength_m", "count"}, "terrain.washboard")
        _num(wb.get("amplitude_m"), "terrain.washboard.amplitude_m", lo=0.0, lo_open=True)
        _num(wb.get("wavelength_m"), "terrain.washboard.wavelength_m", lo=0.0, lo_open=True)
        count = wb.get("count")
        if isinstance(count, bool) or not isinstance(count, int) or count < 1:
            raise ValueError(f"terrain.washboard.count: must be an integer >= 1, got {count!r}")
    return build_terrain(t, mesh)


def _gate_table(table, where: str) -> list[dict]:
    if not isinstance(table, list) or not table:
        raise ValueError(f"{where}: must be a non-empty list of rows")
    rows = []
    for i, row in enumerate(table):
        row = _mapping(row, f"{where}[{i}]")
        _unknown(row, {"entry_speed_mps", "feasible"}, f"{where}[{i}]")
        speed = _num(row.get("entry_speed_mps"), f"{where}[{i}].entry_speed_mps", lo=0.0)
        if not isinstance(row.get("feasible"), bool):
            raise ValueError(f"{where}[{i}].feasible: must be true or false")
        rows.append({"entry_speed_mps": speed, "feasible": row["feasible"]})
    return rows


def _table(value, where: str, columns: tuple[str, ...]) -> pd.DataFrame:
    """An embedded table: a non-empty list of rows, each with exactly ``columns``."""
    if not isinstance(value, list) or not value:
        raise ValueError(f"{where}: must be a non-empty list of rows")
    rows = []
    for i, row in enumerate(value):
        at = f"{where}[{i}]"
        row = _mapping(row, at)
        _unknown(row, columns, at)
        for col in columns:
            kind, x = _field_kind(col), row.get(col)
            if col not in row:
                raise ValueError(f"{at}.{col}: required")
            if kind == "str" and (not isinstance(x, str) or not x):
                raise ValueError(f"{at}.{col}: must be a non-empty string, got {x!r}")
            if kind == "bool" and not isinstance(x, bool):
                raise ValueError(f"{at}.{col}: must be true or false, got {x!r}")
            if kind == "count" and (isinstance(x, bool) or not isinstance(x, int) or x < 0):
                raise ValueError(f"{at}.{col}: must be an integer >= 0, got {x!r}")
            if kind == "num":
                _num(x, f"{at}.{col}")
        rows.append(dict(row))
    import pandas as pd  # deferred: 0.6 s of a session's start; only the selector needs it

    return pd.DataFrame(rows, columns=list(columns))


def _radius(value, where: str, default: Mapping[str, float]) -> dict[str, float]:
    if value is None:
        return dict(default)
    value = _mapping(value, where)
    return {str(k): _num(r, f"{where}.{k}", lo=0.0) for k, r in value.items()}


def _built(where: str, build):
    """Build a table object; its own consistency errors name the field."""
    try:
        return build()
    except ValueError as exc:
        raise ValueError(f"{where}: {exc}") from None


def _selector(raw, vehicle: Vehicle, where: str) -> SelectorConfig:
    """``controller.params.selector`` → SelectorConfig (docs/selector.md, selector in the run
    loop)."""
    raw = _mapping(raw, where)
    _unknown(raw, (*SELECTOR_REQUIRED, *SELECTOR_OPTIONAL), where)
    for key in SELECTOR_REQUIRED:
        if key not in raw:
            raise ValueError(f"{where}.{key}: required")
    variant = raw["variant"]
    if variant not in VARIANTS:
        raise ValueError(f"{where}.variant: must be one of {VARIANTS}, got {variant!r}")
    cls = raw["profile_class"]
    if not isinstance(cls, str) or not cls:
        raise ValueError(f"{where}.profile_class: must be a non-empty string, got {cls!r}")
    candidates = raw.get("candidates", list(SELECTOR_ACTIONS))
    if (not isinstance(candidates, list) or not candidates
            or len(set(candidates)) != len(candidates)
            or not set(candidates) <= set(SELECTOR_ACTIONS)):
        raise ValueError(f"{where}.candidates: must be distinct ids from {SELECTOR_ACTIONS}, "
                         f"got {candidates!r}")
    forced = raw.get("forced_action", "static")
    if forced not in SELECTOR_ACTIONS:
        raise ValueError(f"{where}.forced_action: must be one of {SELECTOR_ACTIONS}, "
                         f"got {forced!r}")
    params = SelectorParams(
        variant=variant, candidates=tuple(candidates), forced_action=forced,
        n_min=_num(raw["n_min_mps2"], f"{where}.n_min_mps2"),
        gravity=GRAVITY_MPS2,
        theta_half=math.radians(_num(raw.get("theta_half_deg", 35.0),
                                     f"{where}.theta_half_deg", lo=0.0)),
        omega_half=math.radians(_num(raw.get("omega_half_degps", 25.0),
                                     f"{where}.omega_half_degps", lo=0.0)),
        a_theta=4.0 * vehicle.airborne_torque_max / vehicle.pitch_inertia,
        wheel_inertia=vehicle.wheel_spin_inertia, pitch_inertia=vehicle.pitch_inertia,
        dt=CONTROL_DT_S)

    sup = _mapping(raw.get("support") or {}, f"{where}.support")
    _unknown(sup, SUPPORT_KEYS, f"{where}.support")
    defaults = CalMapParams()
    scales = SupportScales(
        _num(sup.get("angle_scale_deg", defaults.scales.angle_deg),
             f"{where}.support.angle_scale_deg", lo=0.0, lo_open=True),
        _num(sup.get("speed_scale_mps", defaults.scales.speed_mps),
             f"{where}.support.speed_scale_mps", lo=0.0, lo_open=True))
    calmap_params = CalMapParams(
        scales=scales,
        radius=_radius(sup.get("calmap_radius"), f"{where}.support.calmap_radius",
                       defaults.radius),
        power=_num(sup.get("idw_power", defaults.power), f"{where}.support.idw_power",
                   lo=0.0, lo_open=True))
    calmap = _built(f"{where}.calmap", lambda: CalMap.from_frame(
        _table(raw["calmap"], f"{where}.calmap", TABLE_FIELDS["calmap"]), calmap_params))

    outcome_rows = _table(raw["outcome"], f"{where}.outcome", TABLE_FIELDS["outcome"])
    rules = outcome_rows[["rule_min_success_difference", "rule_min_preset_rate"]]
    if len(rules.drop_duplicates()) != 1:
        raise ValueError(f"{where}.outcome: every row must carry the same rule")
    rule = OutcomeRule(int(rules.iloc[0, 0]), float(rules.iloc[0, 1]))
    outcome_params = OutcomeParams(
        scales=scales, rule=rule,
        radius=_radius(sup.get("outcome_radius"), f"{where}.support.outcome_radius",
                       OutcomeParams().radius))
    outcome = _built(f"{where}.outcome",
                     lambda: OutcomeTable.from_frame(outcome_rows, outcome_params))
    stored = outcome_rows["eligible"].to_numpy(dtype=bool)
    if (stored != outcome.to_frame()["eligible"].to_numpy(dtype=bool)).any():
        raise ValueError(f"{where}.outcome: 'eligible' disagrees with the stored rule")

    bsup = _mapping(raw.get("baseline_support") or {}, f"{where}.baseline_support")
    _unknown(bsup, BASELINE_SUPPORT_KEYS, f"{where}.baseline_support")
    bdef = BaselineParams()
    baseline_params = BaselineParams(
        _num(bsup.get("angle_tol_deg", bdef.angle_tol_deg),
             f"{where}.baseline_support.angle_tol_deg", lo=0.0),
        _num(bsup.get("speed_tol_mps", bdef.speed_tol_mps),
             f"{where}.baseline_support.speed_tol_mps", lo=0.0))
    baseline = _built(f"{where}.baseline", lambda: BaselineTable(
        _table(raw["baseline"], f"{where}.baseline", TABLE_FIELDS["baseline"]),
        baseline_params))
    return SelectorConfig(
        params=params, profile_class=cls,
        angle_err_deg=_num(raw["delta_angle_deg"], f"{where}.delta_angle_deg", lo=0.0),
        speed_err_mps=_num(raw["delta_speed_mps"], f"{where}.delta_speed_mps", lo=0.0),
        calmap=calmap, outcome=outcome, baseline=baseline,
        angle_offset_deg=_num(raw.get("angle_estimate_offset_deg", 0.0),
                              f"{where}.angle_estimate_offset_deg"),
        speed_offset_mps=_num(raw.get("speed_estimate_offset_mps", 0.0),
                              f"{where}.speed_estimate_offset_mps"))


def _params(raw: Mapping, action: str, speed_gate: bool, defaults: Mapping,
            vehicle: Vehicle) -> dict:
    where = "controller.params"
    extra = GROUND_ACTIONS[action].param_keys
    _unknown(raw, set(defaults) | extra, where)
    p = {**defaults, **raw}
    p["preset_u"] = _command(p["preset_u"], f"{where}.preset_u")
    p["preset_scale"] = _num(p["preset_scale"], f"{where}.preset_scale", lo=0.0, hi=1.0)
    p["t_lead_s"] = _num(p["t_lead_s"], f"{where}.t_lead_s", lo=0.0)
    if p["t_act_s"] is not None:
        p["t_act_s"] = _num(p["t_act_s"], f"{where}.t_act_s", lo=0.0, lo_open=True)
    p["t_pulse_s"] = _num(p["t_pulse_s"], f"{where}.t_pulse_s", lo=0.0, lo_open=True)
    p["gamma_release"] = _num(p["gamma_release"], f"{where}.gamma_release", lo=0.0, hi=1.0)
    p["torque_split_front"] = _num(p["torque_split_front"], f"{where}.torque_split_front",
                                   lo=0.0, hi=1.0)
    p["throttle_cut_m"] = _num(p["throttle_cut_m"], f"{where}.throttle_cut_m", lo=0.0)
    for key in ("airborne_u", "landing_u"):
        if p[key] is not None:
            p[key] = _command(p[key], f"{where}.{key}")
    p["dart_gain_nm_per_radps"] = _num(p["dart_gain_nm_per_radps"],
                                       f"{where}.dart_gain_nm_per_radps", lo=0.0, lo_open=True)
    p["dart_t_min_s"] = _num(p["dart_t_min_s"], f"{where}.dart_t_min_s", lo=0.0, lo_open=True)
    if p["gate_table"] is not None:
        p["gate_table"] = _gate_table(p["gate_table"], f"{where}.gate_table")
    elif speed_gate:
        raise ValueError(f"{where}.gate_table: required when controller.speed_gate is true")
    if action == "selector":
        if "selector" not in raw:
            raise ValueError(f"{where}.selector: required when controller.action is selector")
        p["selector"] = _selector(raw["selector"], vehicle, f"{where}.selector")
    return p


def parse_run_spec(spec: Mapping, session_nuisance: Mapping | None = None) -> RunSpec:
    """Validate one run spec; ``session_nuisance`` fills nuisance keys the run omits."""
    spec = _mapping(spec, "spec")
    _unknown(spec, TOP_KEYS, "")
    for key in ("run_id", "terrain", "entry_speed_mps", "controller"):
        if key not in spec:
            raise ValueError(f"{key}: required")
    run_id = spec["run_id"]
    if not isinstance(run_id, str) or not run_id:
        raise ValueError("run_id: must be a non-empty string")
    meta = dict(_mapping(spec.get("meta", {}), "meta"))
    for key, value in meta.items():
        if not (value is None or isinstance(value, str | int | float | bool)):
            raise ValueError(f"meta.{key}: must be a scalar (the run record is flat)")
    terrain = _terrain(spec["terrain"])
    speed = _num(spec["entry_speed_mps"], "entry_speed_mps", lo=0.0, hi=40.0)
    if terrain.lip_x is not None and speed <= 0.0:
        raise ValueError("entry_speed_mps: must be > 0 on a ramp profile")

    nuisance = dict(NUISANCE_DEFAULTS)
    for source, where in ((session_nuisance or {}, "session.nuisance"),
                          (spec.get("nuisance") or {}, "nuisance")):
        source = _mapping(source, where)
        _unknown(source, NUISANCE_DEFAULTS, where)
        for key, value in source.items():
            nuisance[key] = _num(value, f"{where}.{key}")
    for key in ("friction_scale", "damper_scale"):
        _num(nuisance[key], f"nuisance.{key}", lo=0.0, lo_open=True)

    vehicle = load_vehicle(_mapping(spec.get("vehicle") or {}, "vehicle"),
                           mass_offset_kg=nuisance["mass_offset_kg"])

    ctrl = _mapping(spec["controller"], "controller")
    _unknown(ctrl, {"action", "airborne", "speed_gate", "params"}, "controller")
    action = ctrl.get("action")
    if action not in GROUND_ACTIONS:
        raise ValueError(f"controller.action: must be one of {sorted(GROUND_ACTIONS)}, "
                         f"got {action!r}")
    airborne = ctrl.get("airborne", "none")
    if airborne not in AIRBORNE:
        raise ValueError(f"controller.airborne: must be one of {AIRBORNE}, got {airborne!r}")
    speed_gate = ctrl.get("speed_gate", False)
    if not isinstance(speed_gate, bool):
        raise ValueError("controller.speed_gate: must be true or false")
    if speed_gate and terrain.lip_x is None:
        raise ValueError("controller.speed_gate: needs a ramp profile (no lip on flat)")
    if action == "selector" and airborne not in ("dart", "dart_unguarded"):
        raise ValueError("controller.airborne: the selector needs the DART airborne law "
                         f"(its abstain branch is neutral + DART), got {airborne!r}")
    params = _params(_mapping(ctrl.get("params") or {}, "controller.params"), action,
                     speed_gate, vehicle.controller_defaults, vehicle)

    timeout = _num(spec.get("timeout_s", 30.0), "timeout_s", lo=0.0, lo_open=True, hi=600.0)
    dt = _num(spec.get("physics_dt_s", 0.001), "physics_dt_s", lo=0.0, lo_open=True)
    substeps = round(CONTROL_DT_S / dt)
    if substeps < 1 or abs(substeps * dt - CONTROL_DT_S) > 1e-12 or substeps > 100:
        raise ValueError(f"physics_dt_s: must divide the 10 ms control step into 1-100 "
                         f"sub-steps, got {dt!r}")
    target = max(0.0, speed + nuisance["entry_speed_offset_mps"] + nuisance["speed_bias_mps"])
    t_act = params["t_act_s"] if params["t_act_s"] is not None else vehicle.approach["t_act_s"]
    return RunSpec(run_id=run_id, meta=meta, terrain=terrain, entry_speed_mps=speed,
                   action=action, airborne=airborne, speed_gate=speed_gate, params=params,
                   vehicle=vehicle, nuisance=nuisance, timeout_s=timeout, physics_dt_s=dt,
                   substeps=substeps, target_speed_mps=target, t_act_s=t_act,
                   start_x_m=start_x(terrain, vehicle, target, t_act))


def start_x(terrain: Terrain, vehicle: Vehicle, target_mps: float, t_act_s: float) -> float:
    """Where a run starts (m; docs/platform.md, run phases): ``approach.settle_s`` at the
    target speed before its latch point, the latch distance d_latch(target speed, t_act)
    before the lip (``sim.control.approach.latch_distance``), and at least 5 m before a
    washboard's first bump; 0 on flat ground.  The placement transient has decayed by the
    latch (benchmarks/approach_settling.py)."""
    if terrain.lip_x is None:
        return 0.0
    ap = vehicle.approach
    d_latch = latch_distance(target_mps, t_act_s, ap["a_brake_stop_mps2"], ap["d_margin_m"])
    x = terrain.lip_x - d_latch - target_mps * ap["settle_s"]
    if terrain.washboard is not None:
        _, lam, count = terrain.washboard
        x = min(x, -count * lam - WASHBOARD_SETTLE_M)
    return x


WASHBOARD_SETTLE_M = 5.0
"""Flat ground between the start and a washboard's first bump, at least (m)."""
