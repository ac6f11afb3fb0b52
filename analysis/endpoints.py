"""Per-run endpoints from a trace (paper Sec. IV "first-contact
criterion", "post-touchdown criterion", time-base check, peak deceleration, hard-limit
audit; Sec. V lift-off window).

Input: one run's trace (docs/interfaces.md, run output columns, one row per 10 ms control
step) and its run record (docs/interfaces.md, session spec; a mapping or a pandas Series).
Output of :func:`run_endpoints`: a dict with the run-table endpoint columns of
docs/interfaces.md, run table.

Event indices (control steps, 0-based; definitions in docs/statistics.md):

- ramp face reached: first step with COM ``x_m >= record["face_start_x_m"]``
  (the whole trace when the record gives NaN, e.g. a flat profile);
- liftoff k_lo: first step at or after the face with no wheel in contact for
  ``liftoff_steps`` (3) consecutive steps, k_lo being the first of them;
- takeoff k_to: the last step before k_lo with any wheel in contact (the takeoff state
  x₀ is read there: speed in the plane of the ground under the wheels -- on the ramp face
  the COM velocity lies in that plane, so this is the COM speed √(vx² + vy² + vz²), as in
  sim's ``takeoff_v_mps`` event -- pitch, pitch rate, wheel spins);
- apex k_ap: first step at or after k_lo with whole-vehicle vertical velocity
  ``vz_massavg_mps <= 0`` (the sign change from rising to falling);
- first contact k_fc: first step after k_ap with any wheel or the chassis in contact;
- post-touchdown window: the ``round(window_s / control_period_s)`` steps starting at
  k_fc (t in [t_fc, t_fc + 2 s)); complete when the trace holds all of them.

Wheel contact flags are used as recorded (sim applies the "distance <= 0 or normal
force > 0" rule; docs/platform.md, physics settings).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, fields

import numpy as np
import pandas as pd

from .cfc import cfc_filter

CORNERS = ("fl", "fr", "rl", "rr")
FRONT = ("fl", "fr")
REAR = ("rl", "rr")

REQUIRED_TRACE_COLUMNS = (
    "t_s", "x_m", "vx_mps", "vy_mps", "vz_mps", "vz_massavg_mps", "pitch_rad",
    "pitch_rate_radps", "roll_rad", "contact_body",
    *(f"wheel_speed_radps_{c}" for c in CORNERS),
    *(f"contact_{c}" for c in CORNERS),
)
REQUIRED_RECORD_KEYS = ("complete", "face_start_x_m")

#: Endpoint columns returned by :func:`run_endpoints` (docs/interfaces.md, run table), in order.
ENDPOINT_COLUMNS = (
    "liftoff", "first_contact_ok", "post_touchdown_ok", "window_complete", "tumble",
    "first_contact_pitch_rad", "first_contact_roll_rad", "first_contact_t_s",
    "flight_time_s", "takeoff_v_mps", "takeoff_pitch_rad", "takeoff_pitch_rate_radps",
    *(f"takeoff_wheel_speed_radps_{c}" for c in CORNERS),
    "takeoff_wheel_speed_mean_radps", "timebase_ok", "dt_eff_s", "peak_decel_g",
    "peak_decel_cfc10_g", "max_abs_wheel_speed_radps", "wheel_over_125_7",
    "wheel_over_200", "wheel_over_221_2", "liftoff_window_s", "max_abs_roll_post_rad",
)


@dataclass(frozen=True)
class EndpointParams:
    """Endpoint thresholds (protocol values; defaults are paper Sec. IV's
    bounds and docs/statistics.md, endpoints).

    Attributes
    ----------
    pitch_bound_deg, roll_bound_deg
        Attitude bounds of both criteria, inclusive: |pitch| <= 35°, |roll| <= 30°.
    tumble_pitch_deg, tumble_roll_deg
        Tumble: |pitch| > 85° or |roll| > 80° in the post-touchdown window.
    window_s
        Post-touchdown window length, 2 s.
    control_period_s
        Control period, 0.01 s (100 Hz); also the CFC filter's sampling period.
    liftoff_steps
        Consecutive wheel-free steps that make a liftoff, 3.
    timebase_rtol
        Time-base tolerance: |Δt_eff − control_period| <= rtol · control_period, 0.01.
    min_ballistic_steps
        Shortest ballistic phase (steps) on which the time base is checked, 10; below
        it the check is not applicable (``timebase_ok`` True, ``dt_eff_s`` NaN).
    g_mps2
        Gravity used by the simulator, 9.81 m/s².
    cfc
        Filter class of ``peak_decel_cfc10_g``, 10.
    envelope_radps, guard_radps, hard_limit_radps
        Wheel-speed audit levels 125.7 / 200 / 221.2 rad/s ("beyond" is strict >);
        they fill ``wheel_over_125_7`` / ``_200`` / ``_221_2``.
    """

    pitch_bound_deg: float = 35.0
    roll_bound_deg: float = 30.0
    tumble_pitch_deg: float = 85.0
    tumble_roll_deg: float = 80.0
    window_s: float = 2.0
    control_period_s: float = 0.01
    liftoff_steps: int = 3
    timebase_rtol: float = 0.01
    min_ballistic_steps: int = 10
    g_mps2: float = 9.81
    cfc: float = 10.0
    envelope_radps: float = 125.7
    guard_radps: float = 200.0
    hard_limit_radps: float = 221.2

    def __post_init__(self):
        for f in fields(self):
            v = getattr(self, f.name)
            if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
                raise ValueError(f"endpoint parameter {f.name} must be a finite number, got {v!r}")
            if v <= 0:
                raise ValueError(f"endpoint parameter {f.name} must be positive, got {v!r}")
        for name in ("liftoff_steps", "min_ballistic_steps"):
            if not float(getattr(self, name)).is_integer():
                raise ValueError(f"endpoint parameter {name} must be an integer")

    @classmethod
    def from_mapping(cls, params: Mapping | None) -> EndpointParams:
        """Build from a protocol mapping; unknown keys are an error (typo guard)."""
        if params is None:
            return cls()
        if isinstance(params, cls):
            return params
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(params) - known)
        if unknown:
            raise ValueError(f"unknown endpoint parameter(s) {unknown}; known: {sorted(known)}")
        return cls(**dict(params))

    @property
    def window_steps(self) -> int:
        """Number of control steps in the post-touchdown window."""
        return round(self.window_s / self.control_period_s)


@dataclass(frozen=True)
class RunEvents:
    """Event step indices of one run (None when the event did not happen)."""

    face: int
    liftoff: int | None
    takeoff: int | None
    apex: int | None
    first_contact: int | None
    ballistic_end: int | None


# ------------------------------------------------------------------ input handling
def _check_trace(trace: pd.DataFrame) -> None:
    if not isinstance(trace, pd.DataFrame):
        raise ValueError(f"trace must be a pandas DataFrame, got {type(trace).__name__}")
    missing = [c for c in REQUIRED_TRACE_COLUMNS if c not in trace.columns]
    if missing:
        raise ValueError(f"trace is missing column(s) {missing} (docs/interfaces.md §2)")
    if len(trace) == 0:
        raise ValueError("trace is empty")
    t = trace["t_s"].to_numpy(dtype=float)
    if not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0):
        raise ValueError("trace t_s must be finite and strictly increasing")


def _record_get(record, key):
    try:
        return record[key]
    except (KeyError, IndexError):
        raise ValueError(
            f"run record is missing {key!r} (docs/interfaces.md §2 events)"
        ) from None


def _bool_col(trace: pd.DataFrame, name: str) -> np.ndarray:
    col = trace[name]
    if col.isna().any():
        col = col.astype(object).where(col.notna(), False)
    return col.astype(bool).to_numpy()


def _first(mask: np.ndarray, start: int = 0) -> int | None:
    hits = np.flatnonzero(mask[start:])
    return int(hits[0] + start) if hits.size else None


def _last_before(mask: np.ndarray, stop: int) -> int | None:
    hits = np.flatnonzero(mask[:stop])
    return int(hits[-1]) if hits.size else None


# ------------------------------------------------------------------ events
def find_events(trace: pd.DataFrame, face_start_x_m: float,
                params: EndpointParams) -> RunEvents:
    """Locate ramp face, liftoff, takeoff, apex, first contact and ballistic end."""
    n = len(trace)
    wheel = np.zeros(n, dtype=bool)
    for c in CORNERS:
        wheel |= _bool_col(trace, f"contact_{c}")
    anyc = wheel | _bool_col(trace, "contact_body")
    x = trace["x_m"].to_numpy(dtype=float)
    vz = trace["vz_massavg_mps"].to_numpy(dtype=float)

    face = 0
    if face_start_x_m is not None and np.isfinite(face_start_x_m):
        k = _first(x >= face_start_x_m)
        face = n if k is None else k

    steps = int(params.liftoff_steps)
    airborne = ~wheel
    liftoff = None
    if n >= steps:
        runs = np.convolve(airborne.astype(int), np.ones(steps, dtype=int), "valid") == steps
        liftoff = _first(runs, face) if face < runs.size else None
    if liftoff is None:
        return RunEvents(face, None, None, None, None, None)

    takeoff = _last_before(wheel, liftoff)
    apex = _first(vz <= 0.0, liftoff)
    first_contact = None if apex is None else _first(anyc, apex + 1)
    k_any = _first(anyc, liftoff)
    ballistic_end = (n - 1 if k_any is None else k_any - 1)
    return RunEvents(face, liftoff, takeoff, apex, first_contact, ballistic_end)


# ------------------------------------------------------------------ pieces
def timebase_check(vz_massavg: np.ndarray, start: int, end: int,
                   params: EndpointParams, aero_dvz: np.ndarray | None = None
                   ) -> tuple[bool, float]:
    """Ballistic time-base check: Δt_eff = Δv_z / (g N_steps).

    Over steps start..end (free flight), N_steps = end − start and
    Δt_eff = (v_z[start] − v_z[end] + A[end] − A[start]) / (g N_steps) must equal the
    control period within ``timebase_rtol`` (relative). A is the trace's
    ``aero_dvz_mps``: the platform's modelled aerodynamic impulse per unit mass
    (physics.aero, docs/platform.md), so that a flight slowed by drag is not mistaken for
    a broken time base; without it (A = 0) this is the drag-free formula above. Returns
    ``(ok, dt_eff)``; when N_steps is below ``min_ballistic_steps`` or the velocities are
    not finite the check is not applicable and ``(True, nan)`` is returned.
    """
    n_steps = end - start
    if n_steps < params.min_ballistic_steps:
        return True, math.nan
    v0, v1 = float(vz_massavg[start]), float(vz_massavg[end])
    drag = 0.0 if aero_dvz is None else float(aero_dvz[end] - aero_dvz[start])
    if not (math.isfinite(v0) and math.isfinite(v1) and math.isfinite(drag)):
        return True, math.nan
    dt_eff = (v0 - v1 + drag) / (params.g_mps2 * n_steps)
    ok = abs(dt_eff - params.control_period_s) <= params.timebase_rtol * params.control_period_s
    return bool(ok), dt_eff


def vertical_accel_g(t_s: np.ndarray, vz_massavg: np.ndarray) -> np.ndarray:
    """Single-step derivative (v[k] − v[k−1]) / (t[k] − t[k−1]) / g0 in g, k >= 1.

    g0 = 9.80665 m/s² (standard gravity, the unit "g"). Element k−1 of the result belongs
    to step k. Positive = upward acceleration, i.e. deceleration of a falling vehicle.
    """
    return np.diff(vz_massavg) / np.diff(t_s) / 9.80665


def peak_deceleration(t_s: np.ndarray, vz_massavg: np.ndarray, k0: int, k1: int,
                      params: EndpointParams) -> tuple[float, float]:
    """Peak upward acceleration over steps k0..k1 (inclusive), raw and CFC-filtered, in g.

    The derivative series of :func:`vertical_accel_g` over the whole trace (truncated at
    the first non-finite value) is filtered with :func:`analysis.cfc.cfc_filter` at
    f_s = 1 / control_period; both maxima are taken over the derivative samples of steps
    k0..k1 (the step-k0 sample is v[k0] − v[k0−1], i.e. it spans the first contact).
    """
    acc = vertical_accel_g(t_s, vz_massavg)
    bad = _first(~np.isfinite(acc))
    if bad is not None:
        acc = acc[:bad]
    lo, hi = max(k0 - 1, 0), min(k1 - 1, acc.size - 1)
    if acc.size == 0 or hi < lo:
        return math.nan, math.nan
    filt = cfc_filter(acc, 1.0 / params.control_period_s, params.cfc)
    return float(np.max(acc[lo:hi + 1])), float(np.max(filt[lo:hi + 1]))


# ------------------------------------------------------------------ public
def empty_trace_endpoints() -> dict:
    """Endpoints of a run that left no trace row (e.g. it failed before the first step).

    Every success endpoint False, every measured quantity NaN, ``timebase_ok`` True
    (nothing to check: the run counts as an endpoint failure, it is not excluded) and no
    wheel beyond any audit level (no wheel speed was recorded).
    """
    out: dict = dict.fromkeys(ENDPOINT_COLUMNS, math.nan)
    out |= {"liftoff": False, "first_contact_ok": False, "post_touchdown_ok": False,
            "window_complete": False, "tumble": False, "timebase_ok": True,
            "wheel_over_125_7": False, "wheel_over_200": False, "wheel_over_221_2": False}
    return out


SETTLE_WINDOW_S = 0.5
"""Trailing part of a settle trace averaged as the settled state (s): the elements reach
a full command in 0.5 s at slew rate 2/s (paper Sec. IV); settle runs last seconds."""


def settled_state(trace: pd.DataFrame, window_s: float = SETTLE_WINDOW_S) -> dict[str, float]:
    """The settled state of a flat-ground, zero-speed run (paper Table I, static
    authority): mean COM height ``z_m`` and ``pitch_rad`` over the samples with
    t_s >= t_end - window_s (NaN for an empty trace)."""
    if trace.empty:
        return {"z_m": math.nan, "pitch_rad": math.nan}
    t = trace["t_s"].to_numpy(dtype=float)
    tail = trace[t >= t[-1] - window_s - 1e-9]
    return {"z_m": float(tail["z_m"].mean()), "pitch_rad": float(tail["pitch_rad"].mean())}


def run_endpoints(trace: pd.DataFrame, record, params=None) -> dict:
    """Endpoints of one run (docs/interfaces.md, run-table columns;
    docs/statistics.md, endpoints).

    Parameters
    ----------
    trace
        The run's trace (docs/interfaces.md, run output), rows in time order. None or an empty
        frame (a run that left no trace row) gives :func:`empty_trace_endpoints`.
    record
        The run record (mapping or Series) with at least ``complete`` and
        ``face_start_x_m``.
    params
        :class:`EndpointParams` or a mapping of its fields (protocol values);
        None = defaults.

    Returns
    -------
    dict
        Keys :data:`ENDPOINT_COLUMNS`. Success endpoints (``first_contact_ok``,
        ``post_touchdown_ok``, ``window_complete``) are False for an incomplete run
        (``complete`` False); the measured quantities are still reported from the
        partial trace. Quantities of events that did not happen are NaN.
    """
    p = EndpointParams.from_mapping(params)
    complete = _record_get(record, "complete")
    if pd.isna(complete):
        raise ValueError("run record 'complete' is missing (NaN)")
    complete = bool(complete)
    if trace is None or (isinstance(trace, pd.DataFrame) and len(trace) == 0):
        return empty_trace_endpoints()
    _check_trace(trace)
    face_x = _record_get(record, "face_start_x_m")
    face_x = math.nan if face_x is None or pd.isna(face_x) else float(face_x)

    n = len(trace)
    t = trace["t_s"].to_numpy(dtype=float)
    vz = trace["vz_massavg_mps"].to_numpy(dtype=float)
    pitch = trace["pitch_rad"].to_numpy(dtype=float)
    roll = trace["roll_rad"].to_numpy(dtype=float)
    omega = np.column_stack([trace[f"wheel_speed_radps_{c}"].to_numpy(dtype=float)
                             for c in CORNERS])
    ev = find_events(trace, face_x, p)
    nan = math.nan
    out: dict = dict.fromkeys(ENDPOINT_COLUMNS, nan)

    # takeoff state x0 at the last ground contact
    if ev.takeoff is not None:
        k = ev.takeoff
        out["takeoff_v_mps"] = float(math.sqrt(trace["vx_mps"].iat[k] ** 2
                                               + trace["vy_mps"].iat[k] ** 2
                                               + trace["vz_mps"].iat[k] ** 2))
        out["takeoff_pitch_rad"] = float(pitch[k])
        out["takeoff_pitch_rate_radps"] = float(trace["pitch_rate_radps"].iat[k])
        for j, c in enumerate(CORNERS):
            out[f"takeoff_wheel_speed_radps_{c}"] = float(omega[k, j])
        out["takeoff_wheel_speed_mean_radps"] = float(np.mean(omega[k]))

    liftoff = ev.liftoff is not None
    out["liftoff"] = liftoff

    # first contact and the post-touchdown window
    fc_ok = False
    window_complete = False
    post_ok = False
    tumble = False
    if ev.first_contact is not None:
        k = ev.first_contact
        out["first_contact_t_s"] = float(t[k])
        out["first_contact_pitch_rad"] = float(pitch[k])
        out["first_contact_roll_rad"] = float(roll[k])
        out["flight_time_s"] = float(t[k] - t[ev.liftoff])
        pb, rb = math.radians(p.pitch_bound_deg), math.radians(p.roll_bound_deg)
        fc_ok = bool(abs(pitch[k]) <= pb and abs(roll[k]) <= rb)
        w_end = k + p.window_steps - 1
        window_complete = w_end <= n - 1
        sl = slice(k, min(w_end, n - 1) + 1)
        pw, rw = np.abs(pitch[sl]), np.abs(roll[sl])
        tumble = bool(np.any(pw > math.radians(p.tumble_pitch_deg))
                      or np.any(rw > math.radians(p.tumble_roll_deg)))
        in_bounds = bool(np.all(pw <= pb) and np.all(rw <= rb))
        post_ok = fc_ok and window_complete and in_bounds and not tumble
        out["max_abs_roll_post_rad"] = float(np.max(rw))
        out["peak_decel_g"], out["peak_decel_cfc10_g"] = peak_deceleration(
            t, vz, k, min(w_end, n - 1), p)
    out["first_contact_ok"] = bool(fc_ok and liftoff and complete)
    out["window_complete"] = bool(window_complete and complete)
    out["post_touchdown_ok"] = bool(post_ok and liftoff and complete)
    out["tumble"] = tumble

    # time base over the ballistic phase
    if liftoff:
        aero = (trace["aero_dvz_mps"].to_numpy(dtype=float)
                if "aero_dvz_mps" in trace.columns else None)
        ok, dt_eff = timebase_check(vz, ev.liftoff, ev.ballistic_end, p, aero)
    else:
        ok, dt_eff = True, nan
    out["timebase_ok"] = ok
    out["dt_eff_s"] = dt_eff

    # hard-limit audit over the whole trace
    finite = np.abs(omega[np.isfinite(omega)])
    wmax = float(finite.max()) if finite.size else nan
    out["max_abs_wheel_speed_radps"] = wmax
    out["wheel_over_125_7"] = bool(wmax > p.envelope_radps)
    out["wheel_over_200"] = bool(wmax > p.guard_radps)
    out["wheel_over_221_2"] = bool(wmax > p.hard_limit_radps)

    # front-to-rear axle lift-off window: t(rear axle leaves) − t(front axle leaves)
    if liftoff:
        leave = {}
        for name, axle in (("front", FRONT), ("rear", REAR)):
            c = _bool_col(trace, f"contact_{axle[0]}") | _bool_col(trace, f"contact_{axle[1]}")
            last = _last_before(c, ev.liftoff)
            leave[name] = None if last is None else last + 1
        if leave["front"] is not None and leave["rear"] is not None:
            out["liftoff_window_s"] = float(t[leave["rear"]] - t[leave["front"]])
    return out
