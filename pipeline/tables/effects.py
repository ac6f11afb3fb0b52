"""The effects table of a study (results/<study>/effects.parquet) and of a cross-study
family (results/cross_study/<family>/effects.parquet): every preregistered contrast over
the run tables, with its interval, tests and gates (docs/statistics.md).

``analysis.contrasts`` loads scipy, so it is imported inside the functions that use it:
the other pipeline jobs do not pay for the statistics stack.
"""

from pathlib import Path
from typing import Any

import pandas as pd

import provenance
from pipeline.protocol import located
from pipeline.protocol.errors import ProtocolError
from pipeline.tables.runs import (
    inherited_provenance,
    input_hashes,
    located_provenance,
    read_input,
)

EMPTY_EFFECTS_COLUMNS = ("id", "family", "status", "condition", "arm_a", "arm_b", "endpoint",
                         "alternative")


def effects_table(protocol, study_id: str, runs: pd.DataFrame) -> pd.DataFrame:
    """``analysis.contrasts.contrast_table`` over the study's preregistered contrasts.

    A study without contrasts (e.g. the descriptive static-authority study) gets an
    effects table with the contrast-spec columns and no rows.
    """
    # deferred: analysis.contrasts loads scipy (~1.3 s); only the effects jobs need it
    from analysis.contrasts import contrast_table

    specs = protocol.contrasts(study_id)
    if not specs:
        return pd.DataFrame(columns=list(EMPTY_EFFECTS_COLUMNS))
    boot = protocol.analysis["bootstrap"]
    return contrast_table(runs, specs, alpha=protocol.analysis["alpha"],
                          n_resamples=boot["n_resamples"], seed=boot["seed"],
                          not_run=not_run_contrasts(protocol, study_id, specs))


def cross_study_effects_table(protocol, family_id: str,
                              runs: dict[str, pd.DataFrame]) -> pd.DataFrame:
    """``analysis.contrasts.cross_study_table`` over one cross-study family's contrasts,
    from the run tables of its studies (``runs``: study -> run table)."""
    from analysis.contrasts import cross_study_table  # deferred: scipy, as above

    boot = protocol.analysis["bootstrap"]
    return cross_study_table(runs, protocol.cross_study_contrasts(family_id),
                             alpha=protocol.analysis["alpha"],
                             n_resamples=boot["n_resamples"], seed=boot["seed"])


def not_run_contrasts(protocol, study_id: str, specs: list[dict]) -> dict[str, str]:
    """Contrast id -> reason, for the contrasts at (or, condition-weighted, over) a located
    condition whose stage 1 chose no point (``pipeline.located``). A pending located
    condition is refused: its stage 1 must be locked before the study is analysed."""
    states = located.of_study(protocol.located, study_id)
    out = {}
    for spec in specs:
        for condition in spec.get("conditions") or [spec["condition"]]:
            state = states.get(condition)
            if state is None or state.status == located.RESOLVED:
                continue
            if state.status == located.PENDING:
                raise ProtocolError(protocol.path(f"studies/{study_id}.yaml"),
                                    f"conditions.{condition}", "located condition pending",
                                    f"{state.reason}; run the boundary step of "
                                    f"'{state.source}' first")
            out.setdefault(spec["id"], f"located from '{state.source}': {state.reason}")
    return out


def write_effects(protocol, study_id: str, runs_path: Path, out: Path) -> None:
    """The job of rule ``effects``: a study's effects table from its run table."""
    runs, prov = read_input(Path(runs_path), protocol)
    effects = effects_table(protocol, study_id, runs)
    provenance.write_table(effects, out, provenance.make(
        protocol, study=study_id, **inherited_provenance(prov),
        inputs=input_hashes([(runs_path, prov)]),
        **located_provenance(protocol, study_id),
        bootstrap=protocol.analysis["bootstrap"], alpha=protocol.analysis["alpha"]))


def write_cross_study_effects(protocol, family_id: str, runs_paths: list[Path],
                              out: Path) -> None:
    """The job of rule ``cross_study_effects``: a cross-study family's effects table from
    the run tables of its studies, each named by its provenance ``study`` (one per study
    of the family)."""
    file = protocol.path(f"claims/{family_id}.yaml")
    if family_id not in protocol.cross_study_families:
        raise ProtocolError(file, "studies", "not a cross-study family",
                            f"'{family_id}' is not a cross-study family of profile "
                            f"'{protocol.profile}'")
    studies = protocol.families[family_id].studies
    runs, seeds, calibrations, read = {}, {}, {}, []
    for path in map(Path, runs_paths):
        frame, prov = read_input(path, protocol)
        read.append((path, prov))
        study = prov.get("study")
        if study not in studies or study in runs:
            raise ProtocolError(str(path), "dart_s.provenance.study",
                                "not one run table per study of the family",
                                f"study {study!r}; family '{family_id}' needs one run "
                                f"table of each of {', '.join(studies)}")
        runs[study] = frame
        seeds |= {f"{study}/{key}": seed for key, seed in prov["session_seeds"].items()}
        if "calibration" in prov:
            calibrations[study] = prov["calibration"]
    missing = [s for s in studies if s not in runs]
    if missing:
        raise ProtocolError(file, "studies", "run table missing",
                            f"no --runs table of {', '.join(missing)}")
    effects = cross_study_effects_table(protocol, family_id, runs)
    extra: dict[str, Any] = {"calibration": calibrations} if calibrations else {}
    provenance.write_table(effects, out, provenance.make(
        protocol, family=family_id, studies=list(studies), session_seeds=seeds, **extra,
        inputs=input_hashes(read),
        bootstrap=protocol.analysis["bootstrap"], alpha=protocol.analysis["alpha"]))
