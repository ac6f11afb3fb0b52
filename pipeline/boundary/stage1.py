"""The job of stage 1 of boundary location (results/<study>/boundary.parquet): a boundary
study's scan summary (grid) or per-speed effects (ladder), the point its preregistered
selection rule picks, and that pick fixed in the stage-2 lock before any stage-2 session
is specified (paper Sec. V; docs/protocol.md, located conditions)."""

import json
from pathlib import Path

import provenance
from pipeline.boundary import stage2
from pipeline.boundary.selection import Selection, select
from pipeline.protocol.errors import ProtocolError
from pipeline.tables.runs import inherited_provenance, input_hashes, read_input


def write_stage1(protocol, study_id: str, runs_path: Path, out: Path,
                 lock_path: Path) -> Selection:
    """The job of rule ``boundary_select``; returns the selection."""
    if study_id not in protocol.boundary_studies:
        raise ProtocolError(protocol.path(f"studies/{study_id}.yaml"), "boundary",
                            "not a boundary study", f"'{study_id}' has no boundary block")
    block = protocol.studies[study_id].boundary
    runs, prov = read_input(Path(runs_path), protocol)
    selection = select(protocol, study_id, runs)
    table = selection.table.copy()
    chosen = selection.chosen["condition"] if selection.found else None
    table["chosen"] = table["condition"] == chosen
    stage1_sha256 = stage2.records_sha256({study_id: runs})
    stage2.lock_selection(lock_path, f"{protocol.profile}/{study_id}", protocol.sha256,
                          stage1_sha256, selection)
    provenance.write_table(table, out, provenance.make(
        protocol, study=study_id, **inherited_provenance(prov), stage1_sha256=stage1_sha256,
        inputs=input_hashes([(runs_path, prov)]),
        baseline_arm=block.baseline_arm, treatment_arm=block.treatment_arm,
        endpoint=block.endpoint, selection=json.loads(
            json.dumps(selection.as_record(), default=stage2.json_safe))))
    return selection
