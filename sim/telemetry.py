"""Trace rows and the run-event record (docs/interfaces.md, `sim.simulate`; docs/platform.md,
run phases).

One trace row per 10 ms control step: the state at ``t_s`` and the commands computed at
``t_s`` and held over the following step.  Positions and velocities are the chassis COM's
(the URDF base); ``vz_massavg_mps`` aggregates all links; ``aero_dvz_mps`` is the
vertical aerodynamic impulse per unit of total mass since the start (sim.physics.aero).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from sim.vehicle import CORNERS
from sim.world import State

if TYPE_CHECKING:
    import pandas as pd

COLUMNS = ("t_s", "phase", "x_m", "y_m", "z_m", "vx_mps", "vy_mps", "vz_mps", "vz_massavg_mps",
           "aero_dvz_mps", "pitch_rad", "pitch_rate_radps", "roll_rad", "roll_rate_radps",
           "yaw_rad", "yaw_rate_radps", "contact_body",
           *(f"{name}_{c}" for c in CORNERS for name in (
               "wheel_speed_radps", "wheel_torque_nm", "stroke_m", "stroke_cmd", "element_u",
               "contact")))

EVENT_DEFAULTS: dict[str, object] = {
    "complete": False, "reason": "error:not run",
    "latch_t_s": math.nan, "latch_x_m": math.nan, "d_latch_m": math.nan,
    "lip_x_m": math.nan, "face_start_x_m": math.nan, "fillet_start_x_m": math.nan,
    "landing_zone_x_m": math.nan,
    "liftoff_t_s": math.nan, "apex_t_s": math.nan, "landing_cmd_t_s": math.nan,
    "first_contact_t_s": math.nan,
    "takeoff_t_s": math.nan, "takeoff_v_mps": math.nan, "takeoff_pitch_rad": math.nan,
    "takeoff_pitch_rate_radps": math.nan,
    **{f"takeoff_wheel_speed_radps_{c}": math.nan for c in CORNERS},
    "first_contact_pitch_rad": math.nan, "first_contact_roll_rad": math.nan,
    "entry_speed_mps": math.nan, "action_executed": "none", "gate_decision": "off",
    "gate_target_mps": math.nan, "stop_margin_m": math.nan, "theta_surf_rad": math.nan,
    "preset_done_t_s": math.nan, "preset_done_before_fillet": False,
    "pulse_start_t_s": math.nan, "pulse_end_t_s": math.nan,
    "max_abs_wheel_speed_radps": math.nan, "n_steps": 0,
}


def new_events() -> dict:
    return dict(EVENT_DEFAULTS)


class Trace:
    """Accumulates rows as column lists (``cols``: name -> list, in ``COLUMNS`` order);
    ``frame`` builds the DataFrame."""

    def __init__(self):
        self.cols: dict[str, list] = {}
        self._lists: tuple[list, ...] = ()

    def __len__(self) -> int:
        return len(self.cols.get("t_s", ()))

    def append(self, t: float, phase: str, s: State, torque, u_cmd, element_u) -> None:
        if not self.cols:
            self.cols = {name: [] for name in COLUMNS}
            self._lists = tuple(self.cols.values())
        corners = []
        for i in range(len(CORNERS)):          # COLUMNS: corner by corner
            corners += (s.wheel_speed[i], torque[i], s.stroke[i], u_cmd[i], element_u[i],
                        s.contact[i])
        row = (t, phase, s.pos[0], s.pos[1], s.pos[2], s.vel[0], s.vel[1], s.vel[2],
               s.vz_massavg, s.aero_dvz, s.pitch, s.pitch_rate, s.roll, s.roll_rate, s.yaw,
               s.yaw_rate, s.contact_body, *corners)
        for column, value in zip(self._lists, row, strict=True):
            column.append(value)

    def set_phase(self, index: int, phase: str) -> None:
        self.cols["phase"][index] = phase

    def frame(self) -> pd.DataFrame:
        import pandas as pd  # deferred: 0.6 s of a session process's start, which writes Arrow

        if not self.cols:
            return pd.DataFrame(columns=list(COLUMNS))
        return pd.DataFrame(self.cols, columns=list(COLUMNS))
