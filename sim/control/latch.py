"""The decision latch: the single seam where the ground action is chosen (paper Sec.
III-A, III-C; docs/platform.md, run phases; docs/selector.md, selector in the run loop).

``choose_ground_action`` is called exactly once per run, at d_latch before the lip, with
the latch state. The fixed actions ignore the state. ``selector`` is DART-S (paper
Sec. III C): it predicts the natural takeoff state at the nominal point and the four
corners from the per-profile baseline table (sim/control/baseline.py), runs
``selector.select`` on the embedded CalMap and outcome tables, and executes the chosen
discrete action (neutral / static / timed) through the same ``GROUND_ACTIONS`` entry a fixed
arm uses; its decision record travels in ``GroundAction.record``. ``latch_events`` and
``liftoff_events`` turn records into ``Run.events`` items (``action_<key>`` for a plain
record, ``selector_<key>`` and ``selector_realized_*`` for the selector;
docs/selector.md, selector in the run loop).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, replace

import numpy as np

from sim.control import presets
from sim.control.baseline import BaselineTable
from sim.control.calmap import CalMap
from sim.control.outcome import OutcomeTable
from sim.control.presets import GroundAction
from sim.control.selector import (
    NEUTRAL,
    POINTS,
    SelectorParams,
    SelectorRequest,
    TakeoffState,
    audit_columns,
    decision_columns,
    point_grid,
    realized_audit,
    select,
)


@dataclass(frozen=True)
class LatchState:
    """What the vehicle knows at the latch (paper Sec. III-C coarse inputs)."""

    t_s: float
    x_m: float
    speed_mps: float                 # forward speed at the latch (the entry speed)
    planned_speed_mps: float         # speed taken into the fillet: the speed gate's
                                     #   reshape target, else speed_mps
    pitch_rad: float
    pitch_rate_radps: float
    wheel_speed_radps: tuple[float, float, float, float]
    d_lip_m: float                   # lip distance ahead of the COM
    d_latch_m: float
    profile: str                     # ramp-profile class: tabletop | kicker | flat
    angle_deg: float                 # ramp-angle estimate
    rise_m: float
    lip_radius_m: float | None       # lip-curvature category (None: abrupt tabletop)
    lip_arc_m: float | None
    exit_angle_deg: float            # surface angle at the termination (α − s/R on a kicker)
    rough: bool                      # roughness flag (washboard)


@dataclass(frozen=True)
class MeasuredTakeoff:
    """Measured takeoff state (last step with a wheel in contact): pitch (rad), pitch rate
    (rad/s) and the four wheel spins (rad/s, fl fr rl rr)."""

    pitch_rad: float
    pitch_rate_radps: float
    wheel_speed_radps: tuple[float, float, float, float]


@dataclass(frozen=True, eq=False)
class SelectorConfig:
    """``controller.params.selector`` as validated by sim.spec (docs/selector.md, selector
    in the run loop): selector parameters, the CalMap/outcome key ``profile_class``, the
    uncertainty bounds δα (deg) and δv (m/s), the three tables, and the input-estimate
    offsets (deg, m/s) added to the latch's ramp angle and speed (perturbation audit; 0
    otherwise)."""

    params: SelectorParams
    profile_class: str
    angle_err_deg: float
    speed_err_mps: float
    calmap: CalMap
    outcome: OutcomeTable
    baseline: BaselineTable
    angle_offset_deg: float = 0.0
    speed_offset_mps: float = 0.0


BASELINE_COLUMNS = ("baseline_reason", "baseline_angle_deg")
"""Record columns after :func:`selector.decision_columns`: ``ok`` or the first unsupported
point as ``<point>:<reason>``; the calibrated angle used at the nominal point."""


def selector_columns(candidates: tuple[str, ...]) -> tuple[str, ...]:
    """Keys of the selector's decision record (before the ``selector_`` prefix)."""
    return (*decision_columns(candidates), *BASELINE_COLUMNS)


def _json_safe(record: Mapping) -> dict:
    out = {}
    for key, value in record.items():
        if isinstance(value, np.generic):
            value = value.item()
        if not (value is None or isinstance(value, str | bool | int | float)):
            raise TypeError(f"record value {key}={value!r} is not a JSON scalar")
        out[key] = value
    return out


def _without_prediction(cfg: SelectorConfig, request: Mapping) -> tuple[str, dict]:
    """Action and record when the baseline cannot predict every point: the rule variants
    route to DART (neutral, ``baseline_unsupported``); forced and fallback keep their
    action. Columns the selector did not evaluate are NaN."""
    p = cfg.params
    if p.variant == "forced_preset":
        action, branch, reason, source = p.forced_action, "forced", "forced_variant", "forced"
    elif p.variant == "fallback":
        action, branch, reason, source = NEUTRAL, "fallback", "fallback_variant", "none"
    else:
        action, branch, reason, source = NEUTRAL, "fallback", "baseline_unsupported", "none"
    record = dict.fromkeys(decision_columns(p.candidates), math.nan)
    record.update(variant=p.variant, **request, action=action, branch=branch, reason=reason,
                  evidence_source=source)
    return action, record


def decide(cfg: SelectorConfig, latch: LatchState) -> tuple[str, dict]:
    """The DART-S action id and its flat decision record (:func:`selector_columns`).

    α̂ = latch angle + offset, v̂ = planned speed + offset; the natural state at each of
    the five points is the baseline prediction at that point's (angle, speed)."""
    angle = latch.angle_deg + cfg.angle_offset_deg
    speed = latch.planned_speed_mps + cfg.speed_offset_mps
    request = dict(profile_class=cfg.profile_class, angle_deg=angle, speed_mps=speed,
                   angle_err_deg=cfg.angle_err_deg, speed_err_mps=cfg.speed_err_mps,
                   lip_radius_m=math.inf if latch.lip_radius_m is None else latch.lip_radius_m,
                   rough=latch.rough)
    grid = point_grid(angle, speed, cfg.angle_err_deg, cfg.speed_err_mps)
    predictions = [cfg.baseline.predict(cfg.profile_class, a, v) for _, a, v in grid]
    failed = [f"{label}:{p.reason}" for label, p in zip(POINTS, predictions, strict=True)
              if not p.supported]
    if failed:
        action, record = _without_prediction(cfg, request)
    else:
        states = [p.state for p in predictions]
        decision = select(SelectorRequest(**request, natural=states[0],
                                          natural_at_corners=tuple(states[1:])),
                          cfg.calmap, cfg.outcome, cfg.params)
        action, record = decision.action, dict(decision.record)
    record["baseline_reason"] = failed[0] if failed else "ok"
    record["baseline_angle_deg"] = predictions[0].angle_deg
    return action, _json_safe({k: record[k] for k in selector_columns(cfg.params.candidates)})


def realized_record(cfg: SelectorConfig, record: Mapping,
                    takeoff: MeasuredTakeoff | None) -> dict:
    """``realized_*`` audit columns (selector.audit_columns) of the measured takeoff state,
    with the T and θ_surf of the decision record (T is the baseline flight-time estimate of
    the local condition, as in the reachability audit); NaN before liftoff or when the
    record has no baseline prediction."""
    t_flight, theta_surf = record["flight_time_s"], record["theta_surf_rad"]
    values = () if takeoff is None else (takeoff.pitch_rad, takeoff.pitch_rate_radps,
                                         *takeoff.wheel_speed_radps, t_flight, theta_surf)
    if not values or not all(math.isfinite(v) for v in values):
        return dict.fromkeys(audit_columns("realized"), math.nan)
    state = TakeoffState(takeoff.pitch_rad, takeoff.pitch_rate_radps,
                         takeoff.wheel_speed_radps, t_flight, theta_surf)
    return _json_safe(realized_audit(state, cfg.params).record("realized"))


def _choose_selector(latch: LatchState, params: Mapping) -> GroundAction:
    action, record = decide(params["selector"], latch)
    chosen = GROUND_ACTIONS[action].choose(latch, params)
    return replace(chosen, record=record)


def _selector_liftoff(params: Mapping, chosen: GroundAction,
                      takeoff: MeasuredTakeoff | None) -> dict:
    return realized_record(params["selector"], chosen.record, takeoff)


@dataclass(frozen=True)
class GroundActionDef:
    """A ground action: ``choose`` maps the latch state and controller params to the
    executed ``GroundAction``; ``param_keys`` are its own controller.params keys;
    ``record_prefix`` prefixes its record in the events; ``liftoff`` (optional) gives more
    record items from the measured takeoff (called with None at the latch for the
    placeholders)."""

    choose: Callable[[LatchState, Mapping], GroundAction]
    param_keys: frozenset[str] = frozenset()
    record_prefix: str = "action_"
    liftoff: Callable[[Mapping, GroundAction, MeasuredTakeoff | None], dict] | None = None


GROUND_ACTIONS: dict[str, GroundActionDef] = {
    "neutral": GroundActionDef(lambda latch, params: presets.neutral(params)),
    "static": GroundActionDef(lambda latch, params: presets.static(params)),
    "timed": GroundActionDef(lambda latch, params: presets.timed(params)),
    "torque_bias": GroundActionDef(lambda latch, params: presets.torque_bias(params)),
    "nose_down": GroundActionDef(lambda latch, params: presets.nose_down(params)),
    "selector": GroundActionDef(_choose_selector, frozenset({"selector"}), "selector_",
                                _selector_liftoff),
}
SELECTOR_ACTIONS = ("static", "timed")
"""Preset ids the selector may choose or force (besides neutral)."""


def choose_ground_action(action: str, latch: LatchState, params: Mapping) -> GroundAction:
    """The ground action for controller ``action`` at this latch."""
    return GROUND_ACTIONS[action].choose(latch, params)


def latch_events(action: str, params: Mapping, chosen: GroundAction) -> dict:
    """Events written at the latch: the record under the action's prefix, and the liftoff
    items as placeholders."""
    d = GROUND_ACTIONS[action]
    events = {f"{d.record_prefix}{k}": v for k, v in chosen.record.items()}
    events.update(liftoff_events(action, params, chosen, None))
    return events


def liftoff_events(action: str, params: Mapping, chosen: GroundAction,
                   takeoff: MeasuredTakeoff | None) -> dict:
    """Events from the measured takeoff (none for the fixed actions)."""
    d = GROUND_ACTIONS[action]
    if d.liftoff is None:
        return {}
    return {f"{d.record_prefix}{k}": v for k, v in d.liftoff(params, chosen, takeoff).items()}
