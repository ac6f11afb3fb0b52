"""Ballistic estimate of the preset's landing-pitch shift (the cross-geometry
study's ballistic estimate Δ_land ≈ Δθ₀ + Δω_θ0 T; paper Sec. V-B, Fig. 3).

For every jump study with a natural arm (controller action neutral, airborne none) and a
static-preset arm (action static, airborne none), the runs of the two arms are paired by
(condition, session, pair) as the contrasts pair them (``analysis.contrasts.pair_runs``:
a pair with a run failing the time-base check is excluded and counted). Per pair, preset
minus natural:

- Δθ₀ = Δ ``takeoff_pitch_rad``, Δω = Δ ``takeoff_pitch_rate_radps``;
- T = ``flight_time_s`` of the natural run (first contact minus liftoff,
  ``analysis.endpoints``). The paper names T only "flight time" and reports it unchanged
  between the arms to within 1 %; the reachability audit takes T from the baseline (natural)
  state, so the natural run's T is used;
- predicted Δ̂_land = Δθ₀ + Δω T, observed Δ_land = Δ ``first_contact_pitch_rad``,
  residual = observed − predicted.

A pair with any of these values missing (no liftoff, no first contact) is excluded and
counted. Per condition each quantity is the session-equal mean (mean over sessions of the
per-session pair means, ``analysis.stats.session_equal_effect``); NaN with fewer than two
sessions left. Angles in degrees, rates in deg/s.
"""

import math

import numpy as np
import pandas as pd

from analysis.contrasts import pair_runs
from analysis.stats import session_equal_effect
from pipeline.protocol import platform
from pipeline.report.inputs import is_static_study
from pipeline.report.render.document import Heading, Text

DEG = 180.0 / math.pi
#: per-pair quantity -> scale to the printed unit
QUANTITIES = {"d_theta0": DEG, "d_omega": DEG, "T": 1.0, "predicted": DEG,
              "observed": DEG, "residual": DEG}
#: per-pair quantity -> printed column
COLUMNS = {"d_theta0": "d_theta0_deg", "d_omega": "d_omega_degps", "T": "T_s",
           "predicted": "predicted_d_land_deg", "observed": "observed_d_land_deg",
           "residual": "residual_deg"}
PAPER = ("Paper Sec. V: across the five 13 m/s geometries the estimate \"captures the sign "
         "and ordering of the landing gains but overpredicts their magnitude by a "
         "near-constant 1.5-3.3 deg\" (an upper bound: in-flight relaxation from wheel "
         "spin-down and the aerodynamic pitching moment), and on the 35 deg speed ladder "
         "\"a ballistic overlay matches 12/16 exploratory points but misses the valley\". "
         "The paper states neither which 16 points nor its criterion of a match, so no "
         "match verdict is given here: the table reports the residuals only (an "
         "overprediction is a negative residual).")
SOURCE = ("Per study, condition and static-preset arm (preset minus the natural arm, pairs "
          "by condition, session and pair): `d_theta0_deg` = takeoff pitch shift, "
          "`d_omega_degps` = takeoff pitch-rate shift, `T_s` = flight time of the natural "
          "run (first contact minus liftoff; the paper names T only \"flight time\", "
          "unchanged between the arms to within 1 %, and the reachability audit takes T from the "
          "baseline state), `predicted_d_land_deg` = d_theta0 + d_omega T per pair, "
          "`observed_d_land_deg` = first-contact pitch shift, `residual_deg` = observed - "
          "predicted; each the session-equal mean over the `pairs` used (mean over "
          "sessions of the per-session pair means). `excluded_missing`: pairs without "
          "liftoff or first contact in an arm; `excluded_timebase`: pairs with a run "
          "failing the time-base check (`pipeline/report/sections/ballistic.py`).")


def pair_estimates(natural: pd.DataFrame, preset: pd.DataFrame) -> pd.DataFrame:
    """Per pair (the shared index of the two arms' run rows), in radians and seconds:
    Δθ₀, Δω, T (natural flight time), predicted Δ̂_land = Δθ₀ + Δω T, observed Δ_land
    and residual = observed − predicted (preset minus natural). NaN where an endpoint
    is missing."""
    def diff(column):
        return preset[column].astype(float) - natural[column].astype(float)

    out = pd.DataFrame({"d_theta0": diff("takeoff_pitch_rad"),
                        "d_omega": diff("takeoff_pitch_rate_radps"),
                        "T": natural["flight_time_s"].astype(float),
                        "observed": diff("first_contact_pitch_rad")})
    out["predicted"] = out["d_theta0"] + out["d_omega"] * out["T"]
    out["residual"] = out["observed"] - out["predicted"]
    return out


def session_equal_mean(values: pd.Series, session) -> float:
    """Mean over sessions of the per-session means of ``values``
    (``session_equal_effect`` against zero); NaN with fewer than two sessions."""
    if len(set(session)) < 2:
        return math.nan
    return session_equal_effect(values.to_numpy(), np.zeros(len(values)), session).effect


def condition_row(estimates: pd.DataFrame) -> dict:
    """Pairs used, pairs excluded for a missing value, sessions, and the session-equal
    mean of every quantity in printed units, from one condition's ``pair_estimates``
    (index (session, pair))."""
    complete = estimates.dropna()
    session = complete.index.get_level_values("session")
    row = {"pairs": len(complete), "excluded_missing": len(estimates) - len(complete),
           "sessions": len(set(session))}
    for name, scale in QUANTITIES.items():
        row[COLUMNS[name]] = session_equal_mean(complete[name], session) * scale
    return row


def ballistic_summary(runs: pd.DataFrame, natural_arm: str, preset_arms: list[str],
                      points: dict[str, tuple[str, float | None, float]]) -> pd.DataFrame:
    """One row per (condition, preset arm) of one study's run table: terrain, ramp angle
    and entry speed of the condition (``points``: condition -> (terrain, angle_deg,
    speed_mps)), the pair counts and the session-equal ballistic quantities."""
    rows = []
    for condition, (terrain, angle, speed) in points.items():
        for arm in preset_arms:
            paired = pair_runs(runs, f"ballistic {arm}", condition, [natural_arm, arm])
            estimates = pair_estimates(paired.arms[natural_arm], paired.arms[arm])
            rows.append({"condition": condition, "preset_arm": arm, "terrain": terrain,
                         "angle_deg": angle, "entry_speed_mps": speed,
                         "excluded_timebase": paired.n_timebase_excluded_pairs,
                         **condition_row(estimates)})
    return pd.DataFrame(rows)


def condition_points(protocol, spec: dict) -> dict[str, tuple[str, float | None, float]]:
    """Condition id -> (terrain name, resolved ramp ``angle_deg``, ``entry_speed_mps``),
    the terrain resolved with the condition's overrides as ``boundary.design_points``."""
    out = {}
    for c in spec.conditions:
        terrain = platform.resolve_terrain(protocol.terrain, c.terrain, c.terrain_overrides)
        out[c.id] = (c.terrain, terrain["angle_deg"], float(c.entry_speed_mps))
    return out


def ballistic_arms(protocol, spec: dict) -> tuple[str, list[str]] | None:
    """(natural arm, static-preset arms) of a jump study, or None if it lacks either or
    is a flat-ground settle study (no flight)."""
    if is_static_study(protocol, spec):
        return None
    arms = {a.id: protocol.controllers[a.controller] for a in spec.arms}
    natural = [a for a, c in arms.items() if c.action == "neutral" and c.airborne == "none"]
    preset = [a for a, c in arms.items() if c.action == "static" and c.airborne == "none"]
    return (natural[0], preset) if natural and preset else None


def section(protocol, studies, table) -> list:
    """Report blocks of the ballistic-estimate section (``table(frame, name, caption)``
    writes one table); empty when no study has both a natural and a static-preset arm."""
    frames = []
    for study_id, study in studies.items():
        arms = ballistic_arms(protocol, study.spec)
        if arms is None:
            continue
        frame = ballistic_summary(study.runs, *arms, condition_points(protocol, study.spec))
        frames.append(frame.assign(study=study_id))
    if not frames:
        return []
    frame = pd.concat(frames, ignore_index=True)
    frame = frame[["study", *[c for c in frame.columns if c != "study"]]]
    return [Heading(2, "Ballistic estimate (paper Sec. V)"), Text(SOURCE), Text(PAPER),
            table(frame, "ballistic", "Ballistic estimate of the preset's landing-pitch "
                  "shift (takeoff pitch shift plus pitch-rate shift times flight time) "
                  "versus the observed shift, per condition")]
