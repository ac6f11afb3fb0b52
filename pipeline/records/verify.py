"""The check that ends every workflow invocation (rule ``all``, always run).

Snakemake decides what to rebuild from files and modification times: an intermediate
deleted after its downstream outputs were made is rebuilt only because ``rule all``
requests every record (``chain.expected_records``), and a record changed in place, with
its old modification time, is rebuilt by nothing. So the invocation ends by verifying the
whole result set (``chain.verify``): it exits 0 only if every expected record is present,
reads back, hashes to what its writer recorded and to what every record made from it
recorded, and the report's ``records.json`` names this same set by its root hash.
Otherwise the refusal names the file.

While stage 1 of boundary location is pending (the first of `make run`'s two
invocations), the set is the chain below the stage-1 boundary tables of this invocation.
"""

import json
from pathlib import Path

import provenance
from pipeline import layout
from pipeline.records import chain


def check_result_set(protocol, stage1: list[str] | None = None,
                     workdir: Path = Path(".")) -> chain.ResultChain:
    """The job of rule ``all``: the verified result set of the profile, or of the stage-1
    tables of the boundary studies ``stage1`` while their stage 2 waits;
    ``provenance.ProvenanceError`` naming the file otherwise."""
    workdir = Path(workdir)
    if stage1:
        return chain.verify(protocol, workdir,
                            [layout.STUDY_BOUNDARY.format(study=s) for s in stage1])
    result = chain.verify(protocol, workdir)
    unreached = [p for p in chain.expected_records(protocol) if p not in result.files]
    if unreached:
        raise provenance.ProvenanceError(
            f"{unreached[0]}: not recorded as an input by any table of the result set "
            f"({len(unreached)} such records): the tables were made from other records")
    name = (layout.REPORT_RECORDS if protocol.identification is None
            else layout.IDENTIFY_RECORDS)
    try:
        reported = json.loads((workdir / name).read_text(encoding="utf-8"))["root_sha256"]
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise provenance.ProvenanceError(f"{name}: unreadable ({exc})") from exc
    if reported != result.root_sha256:
        raise provenance.ProvenanceError(
            f"{name}: root hash {reported} differs from the result set's "
            f"{result.root_sha256}: the report was made from other records")
    return result

