"""Selector execution: what the DART speed gate and the ground action did at the latch
(paper Table I "selector execution: pass-through/refuse/prepare: 30/30 decisions; 30/30
stopped, median margin 7.3 m; prepare 28/30 vs independent reference 0/115"; Sec. III-C).

From the run table of every study with a speed-gated arm (``controller_speed_gate``), per
condition and gated arm (:func:`execution_summary`):

- ``decisions``: runs in which the gate decided at the latch (``gate_decision`` pass,
  reshape or refuse; ``off`` or a run that never latched made none), k/n;
- ``pass``, ``reshape``, ``refuse``: the gate's decisions;
- ``stopped``: refused runs that braked to a standstill before the lip (``reason``
  ``refused``, the run's STOP phase), k/n, and the median, min and max of their
  ``stop_margin_m`` (lip x minus COM x at standstill, m);
- ``prepared``: runs whose executed ground action is a preset (``action_executed`` not
  neutral, refuse or none) and whose preset was complete before the first wheel reached
  the fillet (``preset_done_before_fillet``), k of the preset runs.

The paper counts "prepare" against an "independent reference" (0/115) it does not define
further; the summary gives our counts only. Beside it, the gate table each study embedded
(:func:`gate_table_rows`: its calibration's gate.parquet).
"""

import math
from collections.abc import Mapping

import pandas as pd

from pipeline.report.render.document import Heading, Text

GATE_DECISIONS = ("pass", "reshape", "refuse")
"""``gate_decision`` values of a latch at which the gate decided (``off``: no gate)."""
NOT_PRESET = ("neutral", "refuse", "none")
"""``action_executed`` values that are not a preset (none: never latched)."""
PAPER = ("paper (Table I, selector execution): 30/30 decisions; 30/30 stopped, median "
         "margin 7.3 m; prepare 28/30 vs independent reference 0/115")
SOURCE = ("Per condition and speed-gated arm, from the run table: `decisions` = runs in "
          "which the gate decided at the latch (`gate_decision` pass, reshape or refuse) "
          "of all runs; the gate's decisions; `stopped` = refused runs braked to a "
          "standstill before the lip (`reason` refused) of the refused runs, with the "
          "median and range of `stop_margin_m` (lip minus COM position at standstill); "
          "`prepared` = preset runs (`action_executed` a preset) whose preset was complete "
          "before the fillet (`preset_done_before_fillet`) of the preset runs. A refused "
          "run makes no selector request.")


def _ratio(k: int, n: int) -> str:
    return f"{k}/{n}"


def execution_summary(runs: pd.DataFrame) -> pd.DataFrame:
    """One row per (condition, arm) of the speed-gated arms of a run table (empty if none):
    ``condition, arm, runs, decisions, pass, reshape, refuse, stopped,
    stop_margin_median_m, stop_margin_min_m, stop_margin_max_m, preset_runs, prepared``
    (module docstring); the margins are NaN without a stopped run."""
    gated = runs[runs["controller_speed_gate"].fillna(False).astype(bool)]
    rows = []
    for (condition, arm), group in gated.groupby(["condition", "arm"], sort=False):
        decision = group["gate_decision"].astype(str)
        refused = group[decision == "refuse"]
        stopped = refused[refused["reason"] == "refused"]
        margins = pd.to_numeric(stopped["stop_margin_m"], errors="coerce").dropna()
        presets = group[~group["action_executed"].astype(str).isin(NOT_PRESET)]
        prepared = presets["preset_done_before_fillet"].eq(True)
        rows.append({
            "condition": condition, "arm": arm, "runs": len(group),
            "decisions": _ratio(int(decision.isin(GATE_DECISIONS).sum()), len(group)),
            **{d: int((decision == d).sum()) for d in GATE_DECISIONS},
            "stopped": _ratio(len(stopped), len(refused)),
            "stop_margin_median_m": float(margins.median()) if len(margins) else math.nan,
            "stop_margin_min_m": float(margins.min()) if len(margins) else math.nan,
            "stop_margin_max_m": float(margins.max()) if len(margins) else math.nan,
            "preset_runs": len(presets),
            "prepared": _ratio(int(prepared.sum()), len(presets)),
        })
    return pd.DataFrame(rows)


def gate_table_rows(gate: pd.DataFrame, conditions: pd.DataFrame) -> pd.DataFrame:
    """The rows of a calibration's gate.parquet at the (class, ramp angle) of the study's
    conditions (``conditions``: ``profile_class``, ``angle_deg``), by class, angle, speed."""
    keys = conditions[["profile_class", "angle_deg"]].drop_duplicates()
    used = gate.merge(keys, on=["profile_class", "angle_deg"], how="inner")
    return used.sort_values(["profile_class", "angle_deg", "entry_speed_mps"]).reset_index(
        drop=True)


def ours(runs: Mapping[str, pd.DataFrame]) -> str | None:
    """The claims-table text: per study, condition and gated arm the decisions, refusals
    stopped (median margin) and presets prepared; None if no run is speed-gated."""
    parts = []
    for study_id, frame in runs.items():
        for r in execution_summary(frame).to_dict("records"):
            margin = ("" if math.isnan(r["stop_margin_median_m"])
                      else f", median margin {r['stop_margin_median_m']:.1f} m")
            parts.append(f"{study_id}/{r['condition']}/{r['arm']}: {r['decisions']} "
                         f"decisions (pass {r['pass']}, reshape {r['reshape']}, refuse "
                         f"{r['refuse']}); {r['stopped']} stopped{margin}; prepare "
                         f"{r['prepared']}")
    return "; ".join(parts) or None


def section(runs: Mapping[str, pd.DataFrame], gates: Mapping, table) -> list:
    """Report blocks of the selector-execution section: per study with a speed-gated arm
    (``runs`` maps study id to run table) the summary table and the gate table it embedded
    (``gates`` maps study id to ``inputs.GateTable``); ``table(frame, name, caption)``
    writes one table. Empty when no study of the profile has a gated arm."""
    summaries = {s: execution_summary(r) for s, r in runs.items()}
    summaries = {s: f for s, f in summaries.items() if len(f)}
    if not summaries:
        return []
    blocks: list = [Heading(2, "Selector execution"), Text(f"{SOURCE} {PAPER}.")]
    for study_id, frame in summaries.items():
        calibration_id, gate, points = (gates[study_id].calibration, gates[study_id].frame,
                                        gates[study_id].points)
        blocks += [table(frame, f"execution_{study_id}",
                         f"Speed gate and ground action at the latch per condition and arm, "
                         f"{study_id}"),
                   Text(f"The gate table of `{study_id}`: the rows of `{calibration_id}`'s "
                        f"gate.parquet at its conditions' class and ramp angle (the gate "
                        f"reads the nearest tabulated speed at the exact angle; "
                        f"`pipeline/calibration/gatetable.py`)."),
                   table(gate_table_rows(gate, points), f"execution_gate_{study_id}",
                         f"Gate table embedded by {study_id} (from {calibration_id})")]
    return blocks
