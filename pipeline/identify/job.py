"""The jobs of ``make identify`` (workflow/identify.smk; docs/identification.md): each reads
its input tables verified (``pipeline.tables.runs.read_input``), writes its tables with
provenance naming exactly the records it was made from (the hash chain), and refuses a
profile that is not an identification.

- ``write_sobol``: one part of the Sobol batch (candidates and runs tables);
- ``write_refine``: one centre of one refinement round, from every candidate before it;
- ``write_check``: one check session of one of the best candidates;
- ``write_selection``: the checks, the conflicts and the identified platform.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path

import pandas as pd

import provenance
from pipeline.identify import check, evaluate, search, select
from pipeline.identify.parameters import platform_overrides
from pipeline.protocol.errors import ProtocolError
from pipeline.protocol.identification import Identification
from pipeline.tables.runs import input_hashes, read_input


def method_of(protocol) -> Identification:
    """The profile's identification method; refused for a profile that runs studies."""
    if protocol.identification is None:
        raise ProtocolError(protocol.path(f"profiles/{protocol.profile}.yaml"),
                            "identification", "not an identification profile",
                            "make identify runs a profile with an identification method")
    return protocol.identification


def read_tables(protocol, paths: Sequence[Path | str]) -> tuple[pd.DataFrame, dict[str, str]]:
    """The tables at ``paths`` verified and stacked (empty ones left out), and their
    ``inputs`` provenance entry."""
    frames, provs = [], []
    for path in paths:
        frame, prov = read_input(Path(path), protocol)
        provs.append((path, prov))
        if len(frame):
            frames.append(frame)
    stacked = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()
    return stacked, input_hashes(provs)


def _write(protocol, frame: pd.DataFrame, out: Path | str, inputs: dict[str, str],
           **extra) -> None:
    provenance.write_table(frame.reset_index(drop=True), Path(out),
                           provenance.make(protocol, inputs=inputs, **extra))


def _write_search(protocol, method: Identification, candidates, out_candidates,
                  out_runs, inputs: dict[str, str], **extra) -> None:
    cand_rows, run_rows = evaluate.evaluate(protocol, method, candidates)
    cand = pd.DataFrame(cand_rows)
    if cand.empty:
        cand = pd.DataFrame(columns=["candidate_id", "stage", "round", "centre", "loss"])
    runs = pd.DataFrame(run_rows)
    if runs.empty:
        runs = pd.DataFrame(columns=["run_id", "candidate_id", "condition"])
    _write(protocol, cand, out_candidates, inputs, identification=method.id, **extra)
    _write(protocol, runs, out_runs, inputs, identification=method.id, **extra)


def write_sobol(protocol, part: int, out_candidates: Path, out_runs: Path) -> None:
    """Sobol part ``part``: its candidates, each on every condition once, nuisance-free."""
    method = method_of(protocol)
    _write_search(protocol, method, search.sobol_part(method, part), out_candidates,
                  out_runs, {}, stage="sobol", part=part)


def write_refine(protocol, round_: int, centre: int, history: Sequence[Path],
                 out_candidates: Path, out_runs: Path) -> None:
    """Refinement round ``round_`` around centre ``centre``, from the candidates tables of
    everything evaluated before it (``history``)."""
    method = method_of(protocol)
    before, inputs = read_tables(protocol, history)
    candidates, stopped = search.refine_round(method, before, round_, centre)
    _write_search(protocol, method, candidates, out_candidates, out_runs, inputs,
                  stage="refine", round=round_, centre=centre, stopped=stopped)


def write_check(protocol, rank: int, session: int, history: Sequence[Path],
                out: Path) -> None:
    """Check session ``session`` of the rank-``rank`` candidate of the whole search."""
    method = method_of(protocol)
    candidates, inputs = read_tables(protocol, history)
    best = search.check_candidates(method, candidates)
    if rank > len(best):
        raise ValueError(f"rank {rank}: the search has only {len(best)} distinct candidates")
    row = best.iloc[rank - 1]
    values = {p: float(row[p]) for p in method.parameter_ids}
    rows = check.check_session(protocol, method, str(row["candidate_id"]), rank, values,
                               session)
    _write(protocol, pd.DataFrame(rows), out, inputs, identification=method.id,
           rank=rank, session=session, candidate_id=str(row["candidate_id"]))


def write_selection(protocol, history: Sequence[Path], checks: Sequence[Path],
                    out_checks: Path, out_conflicts: Path, out_result: Path) -> None:
    """The identification's result (``pipeline.identify.select.decide``)."""
    method = method_of(protocol)
    candidates, search_inputs = read_tables(protocol, history)
    check_runs, check_inputs = read_tables(protocol, checks)
    checked = search.check_candidates(method, candidates)
    result = select.decide(method, candidates, checked, check_runs)
    inputs = {**search_inputs, **check_inputs}
    _write(protocol, result.checks, out_checks, inputs, identification=method.id)
    _write(protocol, result.conflicts, out_conflicts, inputs, identification=method.id)
    row = {"chosen": result.chosen, "reason": result.reason}
    if result.chosen is not None:
        cand = candidates[candidates["candidate_id"] == result.chosen].iloc[0]
        values = {p: float(cand[p]) for p in method.parameter_ids}
        overrides = platform_overrides(values, protocol.vehicle)
        row.update(values)
        row.update(loss=float(cand["loss"]),
                   vehicle_overrides=json.dumps(overrides.vehicle, sort_keys=True),
                   fillet_radius_m=overrides.fillet_radius_m)
    _write(protocol, pd.DataFrame([row]), out_result, inputs, identification=method.id)
