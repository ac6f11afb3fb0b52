"""The quantities the identification's targets read (docs/identification.md, targets).

Per run (``run_quantities``), from its trace, record and endpoints
(``analysis.endpoints.run_endpoints``; paper Sec. IV definitions):

- ``post_window_max_abs_pitch_deg``: max |pitch| over the post-touchdown window (2 s from
  first contact): the quantity of the post-touchdown criterion's pitch bound, so that a
  target on an outcome count has a continuous surrogate (|pitch| ≤ 35° passes);
- ``takeoff_com_past_lip_m``: chassis COM x at the takeoff step (the last step with a
  wheel in contact before lift-off) minus the lip's x. On a ramp left at its lip the rear
  wheels leave last and the COM is about half a wheelbase past the lip; a car that hops off
  the face before the lip leaves with the COM short of it;
- ``max_abs_wheel_speed_radps``, ``liftoff_window_s``, ``peak_decel_cfc10_g``: the
  endpoints of the same names (hard-limit audit, front-to-rear lift-off window, CFC-10
  landing peak);
- ``nose_up_budget_degps`` B↑ = Σᵢ I_w [Ω_max − Ωᵢ]₊ / I_yy and
  ``braking_to_nose_up_budget`` B↓ / B↑ with B↓ = Σᵢ I_w [Ωᵢ + Ω_max]₊ / I_yy (the
  reverse-inclusive braking direction, Ω_min = −Ω_max), from the takeoff wheel spins, at
  the certification envelope Ω_max = 125.7 rad/s (paper Sec. III-B);
- ``settled_z_m``, ``settled_pitch_rad``: the settled state of a static run
  (``analysis.endpoints.settled_state``);
- ``success``: the post-touchdown criterion (``post_touchdown_ok``).

Every quantity of an incomplete run is NaN (``success`` False): a run that tunnelled or
failed is never evidence for a target. Per candidate (``target_value``):
``static_pitch_change_deg`` and ``static_height_change_cm`` are a static condition's
settled pitch (deg) and COM height (cm) minus its reference condition's, as in Table I;
a target on every jump condition (``all_jumps``) takes the worst run (max for an upper
bound, min for a lower bound), NaN if any is NaN.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd

from analysis.endpoints import EndpointParams, find_events, run_endpoints, settled_state

RUN_QUANTITIES = ("post_window_max_abs_pitch_deg", "takeoff_com_past_lip_m",
                  "max_abs_wheel_speed_radps", "liftoff_window_s", "peak_decel_cfc10_g",
                  "nose_up_budget_degps", "braking_to_nose_up_budget", "settled_z_m",
                  "settled_pitch_rad")
"""Per-run quantities, the columns of the identification's run tables."""

PAIRED_QUANTITIES = {"static_pitch_change_deg": ("settled_pitch_rad", math.degrees(1.0)),
                     "static_height_change_cm": ("settled_z_m", 100.0)}
"""Static changes versus the target's reference condition: (run quantity, unit factor)."""

QUANTITIES = (*(q for q in RUN_QUANTITIES if not q.startswith("settled_")),
              *PAIRED_QUANTITIES)
"""Every quantity a target may name: the per-run ones but the settled state, which a
target reads only as a static change (``PAIRED_QUANTITIES``)."""


def budgets_degps(spins: Sequence[float], envelope_radps: float, wheel_inertia: float,
                  pitch_inertia: float) -> tuple[float, float]:
    """(B↑, B↓) in deg/s from the four takeoff wheel spins (paper Sec. III-B)."""
    up = sum(max(0.0, envelope_radps - w) for w in spins)
    down = sum(max(0.0, w + envelope_radps) for w in spins)
    scale = math.degrees(wheel_inertia / pitch_inertia)
    return up * scale, down * scale


def run_quantities(trace: pd.DataFrame, record: Mapping, endpoint_params: Mapping,
                   wheel_inertia: float, pitch_inertia: float) -> dict[str, float]:
    """The per-run quantities (``RUN_QUANTITIES``) and ``success`` of one run."""
    out = dict.fromkeys(RUN_QUANTITIES, math.nan)
    if not record["complete"] or trace is None or trace.empty:
        return {**out, "success": False}
    params = EndpointParams.from_mapping(endpoint_params)
    ends = run_endpoints(trace, record, params)
    out["success"] = bool(ends["post_touchdown_ok"])
    for key in ("max_abs_wheel_speed_radps", "liftoff_window_s", "peak_decel_cfc10_g"):
        out[key] = float(ends[key])
    lip_x = record.get("lip_x_m")
    if lip_x is None or not math.isfinite(lip_x):     # flat ground: a static run
        settled = settled_state(trace)
        out["settled_z_m"], out["settled_pitch_rad"] = settled["z_m"], settled["pitch_rad"]
        return out
    events = find_events(trace, float(record["face_start_x_m"]), params)
    if events.takeoff is not None:
        out["takeoff_com_past_lip_m"] = float(trace["x_m"].iat[events.takeoff]) - lip_x
        spins = [ends[f"takeoff_wheel_speed_radps_{c}"] for c in ("fl", "fr", "rl", "rr")]
        up, down = budgets_degps(spins, params.envelope_radps, wheel_inertia, pitch_inertia)
        out["nose_up_budget_degps"] = up
        out["braking_to_nose_up_budget"] = down / up if up > 0.0 else math.nan
    if events.first_contact is not None:
        t = trace["t_s"].to_numpy(dtype=float)
        k = events.first_contact
        window = slice(k, k + params.window_steps)
        pitch = np.abs(trace["pitch_rad"].to_numpy(dtype=float)[window])
        if len(t[window]) == params.window_steps:
            out["post_window_max_abs_pitch_deg"] = math.degrees(float(pitch.max()))
    return out


def target_value(target, runs: Mapping[str, Mapping[str, float]], conditions) -> float:
    """A target's quantity for one candidate: ``runs`` maps condition id to its run's
    quantities; ``conditions`` are the target's conditions (``Identification
    .target_conditions``)."""
    if target.quantity in PAIRED_QUANTITIES:
        column, factor = PAIRED_QUANTITIES[target.quantity]
        return float((runs[target.condition][column] - runs[target.reference][column])
                     * factor)
    values = [float(runs[c.id][target.quantity]) for c in conditions]
    if any(math.isnan(v) for v in values):
        return math.nan
    return max(values) if target.upper is not None else min(values)
