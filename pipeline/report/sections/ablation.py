"""Physics-option ablation summary (docs/platform.md, physics options;
docs/findings.md, the platform: ablation).

The ablation is a set of small studies whose ids start with ``ablation_``; each runs the
same conditions and arms (the natural jump and the static nose-up preset) with one
``vehicle.yaml`` ``physics:`` option switched off by its ``vehicle_overrides``, and
``ablation_all_on`` (no override) is the reference. Per option set and condition the report
prints the median natural takeoff speed, pitch, pitch rate and mean wheel spin, the median
natural first-contact pitch, the median paired preset-minus-natural first-contact pitch
(Delta_land), and each one's difference to the all-on row of the same condition. Medians
are over the study's runs of the arm (every session and pair); a run's endpoints are the
run-table columns of ``analysis.endpoints``. Angles in degrees.
"""

import math

import pandas as pd

from pipeline.protocol.model import Study
from pipeline.report.render.document import Heading, Text

PREFIX = "ablation_"
REFERENCE = "ablation_all_on"
PAIR = ["condition", "session", "pair"]

#: output column -> (run-table column, scale to the printed unit)
QUANTITIES = {
    "takeoff_v_mps": ("takeoff_v_mps", 1.0),
    "takeoff_pitch_deg": ("takeoff_pitch_rad", 180.0 / math.pi),
    "takeoff_pitch_rate_degps": ("takeoff_pitch_rate_radps", 180.0 / math.pi),
    "wheel_spin_mean_radps": ("takeoff_wheel_speed_mean_radps", 1.0),
    "first_contact_pitch_deg": ("first_contact_pitch_rad", 180.0 / math.pi),
}
SOURCE = ("Physics-option ablation (studies `ablation_*`, docs/platform.md): per option set "
          "and condition the median over the natural arm's runs of takeoff speed, pitch, "
          "pitch rate, mean takeoff wheel spin and first-contact pitch, the median paired "
          "preset-minus-natural first-contact pitch (`preset_d_land_deg`), and `d_<column>` "
          "= that value minus the `all_on` row of the same condition "
          "(`pipeline/report/sections/ablation.py`). Each study draws its own nuisance (study "
          "seeds differ), so a difference mixes the option's effect with nuisance: the "
          "motor envelope does not bind on these jumps (docs/platform.md), so the "
          "`no_motor` rows show the nuisance floor.")


def ablation_studies(protocol) -> list[str]:
    """Ids of the profile's ablation studies (reference first), or [] without the reference."""
    ids = [s for s in protocol.studies if s.startswith(PREFIX)]
    if REFERENCE not in ids:
        return []
    return [REFERENCE] + [s for s in ids if s != REFERENCE]


def options_off(spec: Study) -> str:
    """The physics options a study's ``vehicle_overrides`` switch off ("none" if none)."""
    physics = (spec.vehicle_overrides or {}).get("physics", {})
    off = sorted(k for k, v in physics.items() if isinstance(v, dict) and
                 v.get("enabled") is False)
    return ", ".join(off) if off else "none"


def ablation_summary(runs: dict[str, pd.DataFrame], natural_arm: str, preset_arm: str | None,
                     options: dict[str, str], reference: str = REFERENCE) -> pd.DataFrame:
    """One row per (option set, condition): medians of the natural arm and their
    difference to ``reference``'s row of the condition.

    ``runs`` maps study id to its run table (columns ``condition, session, pair, arm`` and
    the endpoints of ``QUANTITIES``); ``options`` maps study id to its options-off label.
    """
    rows = []
    for study, table in runs.items():
        for condition, group in table.groupby("condition", sort=False):
            natural = group[group["arm"] == natural_arm]
            row = {"option_set": study.removeprefix(PREFIX), "options_off": options[study],
                   "condition": condition, "natural_runs": len(natural)}
            for name, (column, scale) in QUANTITIES.items():
                row[name] = float(natural[column].median()) * scale
            if preset_arm is not None:
                pre = group[group["arm"] == preset_arm].set_index(PAIR)
                nat = natural.set_index(PAIR)
                d = (pre["first_contact_pitch_rad"]
                     - nat["first_contact_pitch_rad"].reindex(pre.index)).dropna()
                row["preset_d_land_deg"] = float(d.median()) * 180.0 / math.pi
            rows.append(row)
    frame = pd.DataFrame(rows)
    if frame.empty:
        return frame
    values = [*QUANTITIES, *(["preset_d_land_deg"] if preset_arm is not None else [])]
    ref = frame[frame["option_set"] == reference.removeprefix(PREFIX)].set_index("condition")
    for name in values:
        frame[f"d_{name}"] = frame[name] - frame["condition"].map(ref[name])
    return frame


def section(protocol, studies, table) -> list:
    """Report blocks of the ablation section (``table(frame, name, caption)`` writes one
    table); empty when the profile has no ablation studies."""
    ids = [s for s in ablation_studies(protocol) if s in studies]
    if not ids:
        return []
    arms = {a.id: protocol.controllers[a.controller] for a in protocol.studies[ids[0]].arms}
    natural = [a for a, c in arms.items() if c.action == "neutral" and c.airborne == "none"]
    preset = [a for a, c in arms.items() if c.action == "static" and c.airborne == "none"]
    if not natural:
        return [Heading(2, "Physics-option ablation"),
                Text("Skipped: the ablation studies have no natural (neutral) arm.")]
    frame = ablation_summary({s: studies[s].runs for s in ids}, natural[0],
                             preset[0] if preset else None,
                             {s: options_off(protocol.studies[s]) for s in ids})
    return [Heading(2, "Physics-option ablation"), Text(SOURCE),
            table(frame, "ablation", "Natural takeoff state and first-contact pitch per "
                  "physics option set, and the difference to all options on")]
