"""Physics-option ablation at the paper's conditions (docs/platform.md, physics options;
docs/findings.md, the platform: ablation): what each declared physics option (an effect a
plain rigid-body car lacks) changes.

For each option set (all off = the rigid-body car; each option of protocol/vehicle.yaml
``physics:`` alone; all on but one option; all on = the protocol default) and each
condition (35°/13, 40°/13 m/s tabletop, 3 m rise, 10 m fillet): the natural takeoff state
(θ₀, ω₀, v₀, mean front / rear wheel spin Ω_f, Ω_r) and first-contact pitch (neutral, no
airborne control), the DART landing pitch (neutral + DART), and the nose-up preset's
shifts against neutral (Δθ₀, Δω₀, Δ_land; paper Table I / Fig. 3).

    .venv/bin/python benchmarks/ablation_physics.py        # prints a markdown table
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import sim

OPTIONS = ("aero", "wheel_drag", "motor", "tyre")
CONDITIONS = ((35.0, 13.0), (40.0, 13.0))
TERRAIN = {"profile": "tabletop", "rise_m": 3.0, "fillet_radius_m": 10.0,
           "lip_radius_m": None, "lip_arc_m": None, "gap_m": 15.0,
           "washboard": None}


def option_sets() -> dict[str, dict[str, bool]]:
    """Named on/off assignments: all off, each option alone, all on but one, all on."""
    sets = {"all off": dict.fromkeys(OPTIONS, False)}
    for opt in OPTIONS:
        sets[f"{opt} only"] = {o: o == opt for o in OPTIONS}
    for opt in OPTIONS:
        sets[f"all but {opt}"] = {o: o != opt for o in OPTIONS}
    sets["all on"] = dict.fromkeys(OPTIONS, True)
    return sets


def _run(flags: dict[str, bool], angle: float, speed: float, action: str, airborne: str):
    spec = {"run_id": f"abl_{angle}_{speed}_{action}_{airborne}",
            "terrain": {**TERRAIN, "angle_deg": angle}, "entry_speed_mps": speed,
            "controller": {"action": action, "airborne": airborne}, "timeout_s": 12.0,
            "vehicle": {"physics": {o: {"enabled": on} for o, on in flags.items()}}}
    ev = sim.simulate(spec).events
    if not ev["complete"]:
        raise RuntimeError(f"{spec['run_id']} {flags}: {ev['reason']}")
    return ev


def ablation_table() -> pd.DataFrame:
    """One row per (option set, condition); angles in degrees, rates in rad/s."""
    rows = []
    for name, flags in option_sets().items():
        for angle, speed in CONDITIONS:
            nat = _run(flags, angle, speed, "neutral", "none")
            pre = _run(flags, angle, speed, "static", "none")
            dart = _run(flags, angle, speed, "neutral", "dart")
            flight = nat["first_contact_t_s"] - nat["takeoff_t_s"]
            d_theta0 = math.degrees(pre["takeoff_pitch_rad"] - nat["takeoff_pitch_rad"])
            d_omega0 = pre["takeoff_pitch_rate_radps"] - nat["takeoff_pitch_rate_radps"]
            rows.append({
                "options": name, "condition": f"{angle:.0f}°/{speed:g}",
                "theta0_deg": math.degrees(nat["takeoff_pitch_rad"]),
                "omega0_radps": nat["takeoff_pitch_rate_radps"],
                "v0_mps": nat["takeoff_v_mps"],
                "spin_front_radps": (nat["takeoff_wheel_speed_radps_fl"]
                                     + nat["takeoff_wheel_speed_radps_fr"]) / 2.0,
                "spin_rear_radps": (nat["takeoff_wheel_speed_radps_rl"]
                                    + nat["takeoff_wheel_speed_radps_rr"]) / 2.0,
                "flight_s": flight,
                "first_contact_deg": math.degrees(nat["first_contact_pitch_rad"]),
                "dart_landing_deg": math.degrees(dart["first_contact_pitch_rad"]),
                "preset_dtheta0_deg": d_theta0, "preset_domega0_radps": d_omega0,
                "preset_dland_deg": math.degrees(pre["first_contact_pitch_rad"]
                                                 - nat["first_contact_pitch_rad"]),
                "ballistic_dland_deg": d_theta0 + math.degrees(d_omega0) * flight,
            })
    return pd.DataFrame(rows)


def main() -> None:
    print(ablation_table().to_markdown(index=False, floatfmt=".2f"))


if __name__ == "__main__":
    main()
