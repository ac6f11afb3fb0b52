"""The decision latch: the single seam where the ground action is chosen (SPEC §3, §4).

``choose_ground_action`` is called exactly once per run, at d_latch before the lip, with
the latch state.  The built-in actions ignore the state; the DART-S selector
(sim/control/selector.py, another module) plugs in by adding one ``GROUND_ACTIONS`` entry
whose ``choose`` returns a ``GroundAction`` named after the action it executes
(neutral / static / timed), with its decision record in ``GroundAction.record`` and its
own parameter keys in ``param_keys`` (accepted under controller.params by sim.spec).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

from sim.control import presets
from sim.control.presets import GroundAction


@dataclass(frozen=True)
class LatchState:
    """What the vehicle knows at the latch (paper Sec. III-C coarse inputs)."""

    t_s: float
    x_m: float
    speed_mps: float                 # forward speed at the latch (the entry speed)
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
class GroundActionDef:
    choose: Callable[[LatchState, Mapping], GroundAction]
    param_keys: frozenset[str] = frozenset()


GROUND_ACTIONS: dict[str, GroundActionDef] = {
    "neutral": GroundActionDef(lambda latch, params: presets.neutral(params)),
    "static": GroundActionDef(lambda latch, params: presets.static(params)),
    "timed": GroundActionDef(lambda latch, params: presets.timed(params)),
    "torque_bias": GroundActionDef(lambda latch, params: presets.torque_bias(params)),
    "nose_down": GroundActionDef(lambda latch, params: presets.nose_down(params)),
}


def choose_ground_action(action: str, latch: LatchState, params: Mapping) -> GroundAction:
    """The ground action for controller ``action`` at this latch."""
    return GROUND_ACTIONS[action].choose(latch, params)
