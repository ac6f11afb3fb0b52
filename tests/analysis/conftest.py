"""Synthetic traces and run tables with known answers for tests/analysis."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

G = 9.81
DT = 0.01
CORNERS = ("fl", "fr", "rl", "rr")


def synthetic_trace(*, n_ground=120, face_step=100, front_leaves=3, vz0=6.0,
                    fc_after_apex=40, n_post=200, theta0=0.5, omega0=-0.4,
                    theta_fc=-0.2, roll_fc=0.0, post_pitch=None, post_roll=None,
                    impact_v=None, dt_physics=DT, wheel_omega=40.0, wheel_peak=None,
                    body_contact_only=False):
    """A ballistic jump on a 10 ms grid with known event steps.

    Steps 0..n_ground-1 on the ground (all wheels in contact, except the front axle
    during the last ``front_leaves`` of them); liftoff at step L = n_ground; free flight
    with v_z[k] = vz0 − g · dt_physics · (k − L) until first contact at
    F = apex + fc_after_apex, apex = L + ceil(vz0 / (g dt_physics)); then a post-touchdown
    phase of ``n_post`` steps in which v_z is 0 (one-step stop from ``impact_v``).
    Returns (trace, info) where info holds the expected indices and values.
    """
    L = n_ground
    apex = L + math.ceil(vz0 / (G * dt_physics) - 1e-12)
    F = apex + fc_after_apex
    n = F + n_post
    k = np.arange(n)
    t = k * DT
    vx = np.full(n, 13.0)
    vy = np.full(n, 0.3)
    x = np.cumsum(vx) * DT
    vz = np.zeros(n)
    vz[face_step:L] = 2.0                      # climbing the ramp face
    vz[L:F] = vz0 - G * dt_physics * (k[L:F] - L)
    v_impact = vz0 - G * dt_physics * (F - L) if impact_v is None else impact_v
    vz[F:] = 0.0
    if impact_v is not None:
        vz[F - 1] = impact_v
    z = 0.6 + np.cumsum(vz) * DT
    pitch = np.zeros(n)
    pitch[:L] = theta0
    pitch[L:F] = np.linspace(theta0, theta_fc, F - L + 1)[1:]
    pitch[F:] = theta_fc
    if post_pitch is not None:
        pitch[F + 1:] = post_pitch
    roll = np.zeros(n)
    roll[F] = roll_fc
    roll[F + 1:] = 0.0 if post_roll is None else post_roll
    rate = np.gradient(pitch, DT)
    rate[L - 1] = omega0
    wheels = {c: np.full(n, wheel_omega + i) for i, c in enumerate(CORNERS)}
    if wheel_peak is not None:
        wheels["rr"][(L + F) // 2] = wheel_peak
    contact = {c: np.zeros(n, dtype=bool) for c in CORNERS}
    for c in CORNERS:
        contact[c][:L] = True
        if not body_contact_only:
            contact[c][F:] = True
    for c in ("fl", "fr"):
        contact[c][L - front_leaves:L] = False
    body = np.zeros(n, dtype=bool)
    if body_contact_only:
        body[F:] = True
    data = {
        "t_s": t, "phase": np.where(k < L, "P0", np.where(k < F, "P1", "P2")),
        "x_m": x, "y_m": np.zeros(n), "z_m": z, "vx_mps": vx, "vy_mps": vy, "vz_mps": vz,
        "vz_massavg_mps": vz, "pitch_rad": pitch, "pitch_rate_radps": rate,
        "roll_rad": roll, "roll_rate_radps": np.zeros(n), "yaw_rad": np.zeros(n),
        "yaw_rate_radps": np.zeros(n), "contact_body": body,
    }
    for c in CORNERS:
        data[f"wheel_speed_radps_{c}"] = wheels[c]
        data[f"wheel_torque_nm_{c}"] = np.zeros(n)
        data[f"stroke_m_{c}"] = np.zeros(n)
        data[f"stroke_cmd_{c}"] = np.zeros(n)
        data[f"contact_{c}"] = contact[c]
    trace = pd.DataFrame(data)
    info = {
        "liftoff": L, "takeoff": L - 1, "apex": apex, "first_contact": F, "n": n,
        "face_start_x_m": float(x[face_step]), "v_impact": v_impact,
        "takeoff_v": math.sqrt(13.0 ** 2 + 0.3 ** 2 + 2.0 ** 2), "theta0": theta0, "omega0": omega0,
        "front_leave": L - front_leaves, "rear_leave": L,
    }
    return trace, info


def record(complete=True, face_start_x_m=0.0, **extra):
    """A minimal run record (docs/interfaces.md, run output events)."""
    return {"complete": complete, "reason": "ok" if complete else "nan",
            "face_start_x_m": face_start_x_m, **extra}


def synthetic_runs(effects, *, condition="c40_13", arms=("darts", "dart"), n_pairs=3,
                   speed_offset=0.0, seed=0):
    """Run table with binary ``post_touchdown_ok``: per session s, arm A succeeds in
    ``round(effects[s] * n_pairs)`` pairs more than arm B (arm B always fails)."""
    rng = np.random.default_rng(seed)
    rows = []
    for s, e in enumerate(effects, start=1):
        k_a = round(e * n_pairs)
        for p in range(1, n_pairs + 1):
            v = 13.0 + rng.normal(0, 0.02)
            for arm in arms:
                is_a = arm == arms[0]
                rows.append({
                    "run_id": f"{condition}/s{s:02d}/p{p}/{arm}", "condition": condition,
                    "session": s, "pair": p, "arm": arm,
                    "post_touchdown_ok": bool(is_a and p <= k_a),
                    "first_contact_pitch_rad": (0.1 if is_a else -0.3) + 0.01 * p,
                    "entry_speed_mps": v + (speed_offset if is_a else 0.0),
                    "timebase_ok": True, "complete": True, "window_complete": True,
                    "wheel_over_125_7": False, "wheel_over_200": False,
                    "wheel_over_221_2": False,
                })
    return pd.DataFrame(rows)


@pytest.fixture
def make_trace():
    return synthetic_trace


@pytest.fixture
def make_record():
    return record


@pytest.fixture
def make_runs():
    return synthetic_runs
