"""Minimal report: provenance, deviations, design and the effects rows (results/report.md)."""

import json
from pathlib import Path
from typing import Any

import pandas as pd
import pyarrow.parquet as pq

from pipeline import design, freeze, layout, provenance, tables

EFFECT_COLUMNS = ("id", "family", "status", "condition", "arm_a", "arm_b", "endpoint",
                  "alternative", "n_sessions", "n_pairs", "k_a", "n_a", "k_b", "n_b",
                  "mean_a", "mean_b", "effect", "ci_low", "ci_high", "p_raw", "p_holm",
                  "loso", "gates_pass", "claim_passes", "note")


def _cell(value: Any) -> str:
    """Table cell text: floats to 4 significant digits, missing values empty."""
    if isinstance(value, list | tuple | dict):
        return json.dumps(value, sort_keys=True, default=str)
    if value is None or pd.isna(value):
        return ""
    if isinstance(value, float):
        return f"{value:.4g}"
    return str(value)


def markdown_table(frame: pd.DataFrame) -> str:
    """A pipe table of ``frame`` (all rows)."""
    if frame.empty:
        return "(no rows)\n"
    lines = ["| " + " | ".join(map(str, frame.columns)) + " |",
             "|" + "---|" * len(frame.columns)]
    lines += ["| " + " | ".join(_cell(v) for v in row) + " |"
              for row in frame.itertuples(index=False)]
    return "\n".join(lines) + "\n"


def effects_view(effects: pd.DataFrame) -> pd.DataFrame:
    """The report columns of an effects table, in a fixed order (those present)."""
    preferred = [c for c in EFFECT_COLUMNS if c in effects.columns]
    return effects[preferred] if preferred else effects


def run_summary(runs: pd.DataFrame) -> pd.DataFrame:
    """Runs per condition and arm: total, complete, time-base excluded."""
    grouped = runs.groupby(["condition", "arm"], sort=True)
    return pd.DataFrame({
        "runs": grouped.size(),
        "complete": grouped["complete"].sum().astype(int),
        "timebase_excluded": grouped["gate_timebase_ok"].apply(lambda s: int((~s).sum())),
    }).reset_index()


def render(protocol) -> str:
    """The report text of a finished profile."""
    lock_entry = freeze.verify(protocol)
    frozen = next(e for e in freeze.read_lock(protocol.root)["history"]
                  if e["sequence"] == lock_entry["sequence"])
    code = provenance.code_version()
    out = [f"# DART-S pipeline report: profile `{protocol.profile}`\n",
           "## Provenance\n",
           markdown_table(pd.DataFrame([
               ("protocol sha256", protocol.sha256),
               ("frozen (lock sequence, UTC)", f"{frozen['sequence']}, "
                                               f"{frozen['frozen_at_utc']}"),
               ("code at freeze", frozen["code_version"]),
               ("code now", code),
               ("packages", provenance.package_versions()),
           ], columns=["item", "value"])),
           "## Deviations from the preregistration\n"]
    deviations = freeze.deviations(protocol.root, protocol.profile)
    if deviations:
        out.append(markdown_table(pd.DataFrame([
            {"sequence": d["sequence"], "frozen_at_utc": d["frozen_at_utc"],
             "previous_sha256": d["previous_sha256"], "protocol_sha256": d["protocol_sha256"],
             "changed": freeze.describe_changes(d["changed"]), "reason": d["reason"]}
            for d in deviations])))
    else:
        out.append("None: the protocol was frozen once and not changed.\n")
    out += ["\n## Design check (minimum attainable p, Holm first step)\n",
            markdown_table(pd.DataFrame(design.design_rows(protocol)).drop(columns="index"))]
    for study_id in protocol.studies:
        runs_path = Path(layout.STUDY_RUNS.format(study=study_id))
        tables.check_same_protocol(runs_path, protocol)
        runs = pq.read_table(runs_path).to_pandas()
        out += [f"\n## Study `{study_id}`\n", markdown_table(run_summary(runs))]
        effects_path = Path(layout.STUDY_EFFECTS.format(study=study_id))
        tables.check_same_protocol(effects_path, protocol)
        effects = pq.read_table(effects_path).to_pandas()
        out += ["\nEffects:\n\n", markdown_table(effects_view(effects))]
    return "\n".join(out)
