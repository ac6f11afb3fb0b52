"""The DART speed gate's table: gate.parquet of a calibration study with a ``gate_rule``
(paper Sec. III-C, "DART back-propagates the landing constraint into a feasible-takeoff
set and can refuse a jump or reshape"; docs/platform.md, controllers: pass, reshape or refuse).

One row per calibration point (ramp-profile class, designed ramp angle in degrees,
commanded entry speed in m/s, as ``pipeline.calibration.selector_tables.point``) from the
study's DART arm
(neutral ground action + DART airborne, ``action`` neutral): ``k_dart`` of ``n_dart`` runs
land, and the point is ``feasible`` iff k_dart / n_dart >= ``min_success_rate`` (the
natural DART jump lands there often enough). A run lands iff ``post_touchdown_ok`` (the
attitude criterion of the outcome table, docs/selector.md, outcome table) and, when the rule gives
``max_landing_pitch_error_deg``, |first-contact pitch - landing-surface pitch| is within it
(the terrain-matched landing pitch DART tracks, paper Sec. III-C). The paper states
neither threshold: both are ours, declared in the study's ``calibration.gate_rule``, and
they travel in every row. The runs are those of ``calibration.calibration_runs`` (time-base
failures excluded); DART runs are counted singly, not in pairs, since the gate judges the
DART jump alone.

A gated arm's run spec embeds the rows of its condition's class and exact designed angle
as ``controller.params.gate_table`` (:func:`gate_rows`; ``sim.control.gate``): the gate
interpolates in speed only (nearest row), never across angles.
"""

import math
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

import provenance
from pipeline import layout
from pipeline.calibration import selector_tables
from pipeline.protocol.errors import ProtocolError
from pipeline.tables.runs import inherited_provenance, input_hashes, read_input

TABLE = layout.GATE_TABLE
"""Name of the table (``results/<calibration study>/gate.parquet``)."""
DART_ACTION = "neutral"
"""The calibration action of the DART arm."""
POINT = ["profile_class", "angle_deg", "speed_mps"]
COLUMNS = ("profile_class", "angle_deg", "entry_speed_mps", "k_dart", "n_dart",
           "success_rate", "feasible", "rule_min_success_rate",
           "rule_max_landing_pitch_error_deg")
RATE_TOL = 1e-12
"""A rate within this of ``min_success_rate`` counts as at the threshold (k/n in floats)."""


@dataclass(frozen=True)
class GateRule:
    """When a calibration point is feasible for the DART speed gate (ours: the paper gives
    no threshold). ``max_landing_pitch_error_deg`` None: the post-touchdown criterion only."""

    min_success_rate: float
    max_landing_pitch_error_deg: float | None = None

    @classmethod
    def from_protocol(cls, block: dict) -> "GateRule":
        """The rule of a study's ``calibration.gate_rule`` block."""
        return cls(float(block["min_success_rate"]),
                   (None if block.get("max_landing_pitch_error_deg") is None
                    else float(block["max_landing_pitch_error_deg"])))

    def lands(self, runs: pd.DataFrame) -> pd.Series:
        """Per run: landed under the rule (``post_touchdown_ok``, and the pitch bound)."""
        ok = runs["post_touchdown_ok"]
        if ok.isna().any():
            raise ValueError("post_touchdown_ok missing in a DART calibration run "
                             "(an incomplete run must already be a failure)")
        landed = ok.astype(bool)
        if self.max_landing_pitch_error_deg is not None:
            error_deg = (runs["first_contact_pitch_rad"] - runs["theta_surf_rad"]).abs()
            landed &= (error_deg * 180.0 / math.pi <= self.max_landing_pitch_error_deg)
        return landed

    def feasible(self, k: int, n: int) -> bool:
        """k of n DART runs landed: feasible iff n > 0 and k / n >= min_success_rate."""
        return n > 0 and k / n >= self.min_success_rate - RATE_TOL


def build(runs: pd.DataFrame, rule: GateRule) -> pd.DataFrame:
    """gate.parquet from calibration runs (``calibration.calibration_runs``: ``action``,
    the point columns, ``post_touchdown_ok`` and, for the pitch bound,
    ``first_contact_pitch_rad`` and ``theta_surf_rad``); one row per point of the DART arm,
    sorted by class, angle and speed. A NaN first-contact pitch (no first contact) fails
    the pitch bound; ``rule_max_landing_pitch_error_deg`` is null without a bound (the
    content hash is of canonical JSON, which has no NaN)."""
    dart = runs[runs["action"] == DART_ACTION]
    landed = rule.lands(dart) if len(dart) else pd.Series(dtype=bool)
    rows = []
    for (cls, angle, speed), group in dart.assign(landed=landed).groupby(POINT, sort=True):
        k, n = int(group["landed"].sum()), len(group)
        rows.append({"profile_class": cls, "angle_deg": float(angle),
                     "entry_speed_mps": float(speed), "k_dart": k, "n_dart": n,
                     "success_rate": k / n, "feasible": rule.feasible(k, n),
                     "rule_min_success_rate": rule.min_success_rate,
                     "rule_max_landing_pitch_error_deg": rule.max_landing_pitch_error_deg})
    return pd.DataFrame(rows, columns=list(COLUMNS))


def gate_rows(rows: list[dict], cls: str, angle_deg: float) -> list[dict]:
    """``controller.params.gate_table`` of a condition: the rows of class ``cls`` at
    exactly the designed angle ``angle_deg``, as ``{entry_speed_mps, feasible}`` by speed
    (empty if the table has none there)."""
    return [{"entry_speed_mps": float(r["entry_speed_mps"]), "feasible": bool(r["feasible"])}
            for r in sorted(rows, key=lambda r: r["entry_speed_mps"])
            if r["profile_class"] == cls and float(r["angle_deg"]) == float(angle_deg)]


def write_gate_table(protocol, study_id: str, runs_path: Path, out: Path) -> None:
    """The job of rule ``gate_table``: gate.parquet of a calibration study with a
    ``calibration.gate_rule``."""
    if study_id not in protocol.gate_studies:
        raise ProtocolError(protocol.path(f"studies/{study_id}.yaml"), "calibration.gate_rule",
                            "no gate rule", f"'{study_id}' is not a calibration study with "
                            "a gate_rule block")
    records, prov = read_input(Path(runs_path), protocol)
    runs, excluded = selector_tables.calibration_runs(protocol, study_id, records)
    block = protocol.studies[study_id].calibration
    frame = build(runs, GateRule.from_protocol(block.gate_rule))
    provenance.write_table(frame, out, provenance.make(
        protocol, study=study_id, **inherited_provenance(prov), table=TABLE,
        inputs=input_hashes([(runs_path, prov)]),
        table_sha256=selector_tables.digest(frame), runs_used=len(runs),
        runs_excluded_timebase=excluded, gate_rule=block.gate_rule,
        profile_classes=block.profile_classes))
