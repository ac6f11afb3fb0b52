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
    """Accumulates rows as column lists (``cols``, in ``COLUMNS`` order once a row is in);
    ``frame`` builds the DataFrame."""

    def __init__(self):
        self.cols: dict[str, list] = {}

    def __len__(self) -> int:
        return len(self.cols.get("t_s", ()))

    def append(self, t: float, phase: str, s: State, torque, u_cmd, element_u) -> None:
        row = {
            "t_s": t, "phase": phase,
            "x_m": s.pos[0], "y_m": s.pos[1], "z_m": s.pos[2],
            "vx_mps": s.vel[0], "vy_mps": s.vel[1], "vz_mps": s.vel[2],
            "vz_massavg_mps": s.vz_massavg, "aero_dvz_mps": s.aero_dvz,
            "pitch_rad": s.pitch, "pitch_rate_radps": s.pitch_rate,
            "roll_rad": s.roll, "roll_rate_radps": s.roll_rate,
            "yaw_rad": s.yaw, "yaw_rate_radps": s.yaw_rate,
            "contact_body": s.contact_body,
        }
        for i, c in enumerate(CORNERS):
            row[f"wheel_speed_radps_{c}"] = s.wheel_speed[i]
            row[f"wheel_torque_nm_{c}"] = torque[i]
            row[f"stroke_m_{c}"] = s.stroke[i]
            row[f"stroke_cmd_{c}"] = u_cmd[i]
            row[f"element_u_{c}"] = element_u[i]
            row[f"contact_{c}"] = s.contact[i]
        for key, value in row.items():
            self.cols.setdefault(key, []).append(value)

    def set_phase(self, index: int, phase: str) -> None:
        self.cols["phase"][index] = phase

    def frame(self) -> pd.DataFrame:
        import pandas as pd  # deferred: 0.6 s of a session process's start, which writes Arrow

        if not self.cols:
            return pd.DataFrame(columns=list(COLUMNS))
        return pd.DataFrame(self.cols, columns=list(COLUMNS))
