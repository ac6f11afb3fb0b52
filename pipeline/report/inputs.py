"""Inputs of the report: run, effects (per study and per cross-study family), boundary,
decisions, gate, perturbation-audit and branch-fidelity tables, traces, and the
condition table.

Every Parquet file is refused unless it carries the frozen protocol hash
(``pipeline.tables.runs.check_same_protocol``).
"""

from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from pipeline import layout, tables
from pipeline.calibration import gatetable
from pipeline.protocol.model import Study
from pipeline.protocol.points import calibration_point
from pipeline.sessions import embedding


@dataclass(frozen=True)
class StudyData:
    """One study of the profile: its protocol entry, run table and effects table."""

    id: str
    spec: dict
    runs: pd.DataFrame
    effects: pd.DataFrame


def read_checked(path: Path, protocol) -> pd.DataFrame:
    """A Parquet file as a DataFrame, its records verified against its content hash and
    refused if made under another protocol hash (``pipeline.tables.read_input``)."""
    return tables.read_input(Path(path), protocol)[0]


def load_studies(protocol) -> dict[str, StudyData]:
    """Run and effects tables of every study of the profile, in profile order."""
    out = {}
    for study_id, spec in protocol.studies.items():
        runs = read_checked(Path(layout.STUDY_RUNS.format(study=study_id)), protocol)
        effects = read_checked(Path(layout.STUDY_EFFECTS.format(study=study_id)), protocol)
        out[study_id] = StudyData(study_id, spec, runs, effects.assign(study=study_id))
    return out


def load_boundary(protocol) -> dict[str, pd.DataFrame]:
    """boundary.parquet of every boundary-scan study, with its selection record
    (provenance ``selection``) in ``frame.attrs["selection"]``."""
    out = {}
    for study_id in protocol.boundary_studies:
        path = Path(layout.STUDY_BOUNDARY.format(study=study_id))
        frame, prov = tables.read_input(path, protocol)
        frame.attrs["selection"] = prov["selection"]
        frame.attrs["arms"] = (prov["baseline_arm"], prov["treatment_arm"])
        frame.attrs["endpoint"] = prov["endpoint"]
        out[study_id] = frame
    return out


@dataclass(frozen=True)
class SelectorDecisions:
    """decisions.parquet of one selector study, and the provenance of it and of the
    study's run table by path."""

    frame: pd.DataFrame
    provenance: dict[str, dict]


def load_decisions(protocol) -> dict[str, SelectorDecisions]:
    """decisions.parquet of every selector study of the profile, in profile order."""
    out = {}
    for study_id in protocol.selector_studies:
        paths = [layout.STUDY_RUNS.format(study=study_id),
                 layout.STUDY_DECISIONS.format(study=study_id)]
        read = {p: tables.read_input(Path(p), protocol) for p in paths}
        out[study_id] = SelectorDecisions(read[paths[1]][0],
                                          {p: prov for p, (_, prov) in read.items()})
    return out


@dataclass(frozen=True)
class GateTable:
    """The gate.parquet a study with a speed-gated arm embedded: its calibration study, the
    table, and the study's condition points (``profile_class``, ``angle_deg``)."""

    calibration: str
    frame: pd.DataFrame
    points: pd.DataFrame


def load_gates(protocol) -> dict[str, GateTable]:
    """The gate table of every study with a speed-gated arm, in profile order."""
    out = {}
    for study_id in protocol.calibrated_studies:
        if gatetable.TABLE not in embedding.embedded_tables(protocol, study_id):
            continue
        calibration_id = protocol.studies[study_id].calibrated_by
        classes = protocol.studies[calibration_id].calibration.profile_classes
        path = Path(layout.CALIBRATION_TABLE.format(study=calibration_id,
                                                    table=gatetable.TABLE))
        points = pd.DataFrame([calibration_point(protocol, classes, c)
                               for c in protocol.studies[study_id].conditions])
        out[study_id] = GateTable(calibration_id, read_checked(path, protocol), points)
    return out


@dataclass(frozen=True)
class QueryAudit:
    """The table of one query-only selector audit of a calibration study
    (perturbation.parquet, branch_fidelity.parquet) and its provenance (the audit block,
    the calibration tables' hashes; for branch fidelity also the count of eligible outcome
    rows)."""

    frame: pd.DataFrame
    provenance: dict


def _load_audits(protocol, study_ids: list[str], template: str) -> dict[str, QueryAudit]:
    """The audit table ``template`` of every listed calibration study, in that order."""
    out = {}
    for study_id in study_ids:
        path = Path(template.format(study=study_id))
        frame, prov = tables.read_input(path, protocol)
        out[study_id] = QueryAudit(frame, prov)
    return out


def load_perturbation(protocol) -> dict[str, QueryAudit]:
    """perturbation.parquet of every calibration study with an audit, in profile order."""
    return _load_audits(protocol, protocol.perturbation_studies, layout.STUDY_PERTURBATION)


def load_branch_fidelity(protocol) -> dict[str, QueryAudit]:
    """branch_fidelity.parquet of every calibration study with the audit, in profile
    order."""
    return _load_audits(protocol, protocol.branch_fidelity_studies,
                        layout.STUDY_BRANCH_FIDELITY)


def load_cross_study(protocol) -> dict[str, pd.DataFrame]:
    """The effects table of every cross-study family, in profile order, with column
    ``study`` the family's studies joined by ", "."""
    out = {}
    for family_id in protocol.cross_study_families:
        path = Path(layout.FAMILY_EFFECTS.format(family=family_id))
        studies = ", ".join(protocol.families[family_id].studies)
        out[family_id] = read_checked(path, protocol).assign(study=studies)
    return out


def all_effects(studies: dict[str, StudyData],
                cross_study: dict[str, pd.DataFrame]) -> pd.DataFrame:
    """Every effects row of the profile (column ``study`` added): the studies' in profile
    order, then the cross-study families'."""
    frames = [s.effects for s in studies.values() if not s.effects.empty]
    frames += [f for f in cross_study.values() if not f.empty]
    return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(
        columns=["study", "id"])


def traces(protocol, study_id: str, condition: str, session: int,
           run_ids: list[str]) -> dict[str, pd.DataFrame]:
    """The traces of ``run_ids`` from one session's trace Parquet, by run id."""
    path = Path(layout.SESSION_TRACE.format(study=study_id, condition=condition,
                                            session=session))
    frame, _ = tables.read_input(path, protocol)
    frame = frame[frame["run_id"].isin(list(run_ids))]
    return {rid: t.drop(columns="run_id").reset_index(drop=True)
            for rid, t in frame.groupby("run_id", sort=False)}


def condition_table(protocol) -> pd.DataFrame:
    """One row per (study, condition): terrain name, profile kind, ramp angle, lip radius
    (terrain.yaml with the condition's overrides) and entry speed."""
    rows = []
    for study_id, study in protocol.studies.items():
        for c in study.conditions:
            terrain = {**protocol.terrain["profiles"][c.terrain], **(c.terrain_overrides or {})}
            rows.append({"study": study_id, "condition": c.id, "terrain": c.terrain,
                         "profile": terrain["profile"], "angle_deg": terrain["angle_deg"],
                         "lip_radius_m": terrain["lip_radius_m"],
                         "entry_speed_mps": float(c.entry_speed_mps)})
    return pd.DataFrame(rows)


def is_static_study(protocol, study: Study) -> bool:
    """A settle study: every condition on flat ground at entry speed 0 (paper Table I)."""
    return all(protocol.terrain["profiles"][c.terrain]["profile"] == "flat"
               and c.entry_speed_mps == 0 for c in study.conditions)
