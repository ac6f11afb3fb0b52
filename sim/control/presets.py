"""Ground actions: suspension presets and torque bias (paper Sec. III-A, III-B;
docs/platform.md, controllers).

A ground action a_s = (u, τ) is chosen once at the decision latch.  ``u`` is the
four-corner element command (fl fr rl rr, each in [−1, 1]) commanded at the latch and
held through takeoff; ``pulse`` is the lip-relative release schedule
(t_lead, T_pulse, γ_release) of the timed preset; ``torque_split_front`` is the declared
fore/aft drive split on the ramp (torque bias).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field


@dataclass(frozen=True)
class GroundAction:
    name: str                                   # recorded as ``action_executed``
    u: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
    pulse: tuple[float, float, float] | None = None   # t_lead (s), T_pulse (s), γ_release
    torque_split_front: float | None = None
    record: Mapping[str, object] = field(default_factory=dict)   # flat scalars → events


def _scaled(params: Mapping, sign: float) -> tuple[float, float, float, float]:
    scale = params["preset_scale"]
    return tuple(sign * scale * float(c) for c in params["preset_u"])


def neutral(params: Mapping) -> GroundAction:
    """u = 0, stock coilover (paper: identical at zero command)."""
    return GroundAction("neutral")


def static(params: Mapping) -> GroundAction:
    """Nose-up preset u = scale · (+1, +1, −1, −1): front lift, rear drop."""
    return GroundAction("static", u=_scaled(params, 1.0))


def nose_down(params: Mapping) -> GroundAction:
    """Mirrored preset (diagnostic only)."""
    return GroundAction("nose_down", u=_scaled(params, -1.0))


def timed(params: Mapping) -> GroundAction:
    """Static preset plus the release pulse (t_lead, T_pulse, γ_release)."""
    return GroundAction("timed", u=_scaled(params, 1.0),
                        pulse=(params["t_lead_s"], params["t_pulse_s"],
                               params["gamma_release"]))


def torque_bias(params: Mapping) -> GroundAction:
    """No preset; drive torque split fore/aft on the ramp (same-hardware baseline)."""
    return GroundAction("torque_bias", torque_split_front=params["torque_split_front"])


class ElementSchedule:
    """Element command over time for a ground action (paper III-B).

    With t_lip = d_lip / v: once t_lip ≤ t_lead, command (1 − γ_release) u for T_pulse,
    then restore u (once per run).
    """

    def __init__(self, action: GroundAction):
        self.action = action
        self.pulse_start: float | None = None
        self.pulse_end: float | None = None

    def command(self, t: float, t_lip: float) -> tuple[float, float, float, float]:
        a = self.action
        if a.pulse is None:
            return a.u
        t_lead, t_pulse, gamma = a.pulse
        if self.pulse_start is None and t_lip <= t_lead:
            self.pulse_start = t
            self.pulse_end = t + t_pulse
        if self.pulse_start is not None and t < self.pulse_end:
            return tuple((1.0 - gamma) * c for c in a.u)
        return a.u
