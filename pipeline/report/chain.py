"""The result set a report stands on, verified as a hash chain, and its root hash.

Every table records its own content hash and the content hashes of exactly the tables it
read (``inputs``; ``pipeline.tables.input_hashes``). Starting from the tables the report
reads (every study's run and effects tables and, where the profile has them, calibration,
gate, decisions, boundary, audit and cross-study tables), the chain follows ``inputs`` down
to the sessions' records and traces. Each table is read and its records verified against
its own hash (``provenance.read_table``), and each recorded input hash must equal the
input's current one: a changed, truncated or replaced file anywhere is refused by name.

The root hash is the SHA-256 of the canonical JSON of {path: content hash} over the whole
set (``pipeline.protocol.canonical``), so two reviewers compare one line.
"""

from dataclasses import dataclass
from pathlib import Path

import provenance
from pipeline import layout
from pipeline.calibration import gatetable
from pipeline.calibration import selector_tables as calibration
from pipeline.protocol.canonical import sha256_of


@dataclass(frozen=True)
class ResultChain:
    """The verified result set: content hash by path (relative to the work dir), and
    its root hash."""

    files: dict[str, str]
    root_sha256: str


def report_inputs(protocol) -> list[str]:
    """The tables the report reads, the roots of the chain, in a fixed order."""
    paths = []
    for study in protocol.studies:
        paths += [layout.STUDY_RUNS.format(study=study), layout.STUDY_EFFECTS.format(study=study)]
    for study in protocol.calibration_studies:
        paths += [layout.CALIBRATION_TABLE.format(study=study, table=t) for t in calibration.TABLES]
    paths += [layout.CALIBRATION_TABLE.format(study=s, table=gatetable.TABLE)
              for s in protocol.gate_studies]
    paths += [layout.STUDY_DECISIONS.format(study=s) for s in protocol.selector_studies]
    paths += [layout.STUDY_BOUNDARY.format(study=s) for s in protocol.boundary_studies]
    paths += [layout.STUDY_PERTURBATION.format(study=s) for s in protocol.perturbation_studies]
    paths += [layout.STUDY_BRANCH_FIDELITY.format(study=s)
              for s in protocol.branch_fidelity_studies]
    paths += [layout.FAMILY_EFFECTS.format(family=f) for f in protocol.cross_study_families]
    return paths


def verify(protocol, workdir: Path = Path(".")) -> ResultChain:
    """Read every table of the result set, verify each against its own content hash and
    each recorded input against the input's; ``provenance.ProvenanceError`` naming the
    file otherwise."""
    files: dict[str, str] = {}
    recorded: dict[str, tuple[str, str]] = {}   # input path -> (hash, recorded by)
    pending = list(report_inputs(protocol))
    while pending:
        path = pending.pop()
        if path in files:
            continue
        full = Path(workdir) / path
        if not full.is_file():
            by = recorded.get(path, (None, "the report"))[1]
            raise provenance.ProvenanceError(f"{path}: missing (an input of {by})")
        _, prov = provenance.read_table(full)
        files[path] = prov[provenance.CONTENT_KEY]
        for name, digest in sorted((prov.get("inputs") or {}).items()):
            recorded.setdefault(name, (digest, path))
            if recorded[name][0] != digest:
                raise provenance.ProvenanceError(
                    f"{name}: recorded with content hash {recorded[name][0]} by "
                    f"{recorded[name][1]} but {digest} by {path}")
            pending.append(name)
    for name, (digest, by) in recorded.items():
        if files[name] != digest:
            raise provenance.ProvenanceError(
                f"{name}: content hash {files[name]} differs from the one recorded by {by} "
                f"({digest}): the file was replaced after {by} was made from it")
    ordered = dict(sorted(files.items()))
    return ResultChain(ordered, sha256_of(ordered))
