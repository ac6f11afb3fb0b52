"""The result set a report stands on, verified as a hash chain, and its root hash.

Every record names its own content hash and the content hashes of exactly the records it
was made from (provenance ``inputs``): each table of a study or a calibration the tables it
read (``pipeline.tables.input_hashes``), each session's records and trace their session
spec (``sim.records.session_provenance``), and each spec of a calibrated study the
calibration tables it embeds (``pipeline.sessions.spec``). Starting from the tables the
report reads (every study's run and effects tables and, where the profile has them,
calibration, gate, decisions, boundary, audit and cross-study tables), the chain follows
``inputs`` down to the session specs. Each record is read and verified against its own hash
(``provenance.read_table``, ``provenance.read_spec``), and each recorded input hash must
equal the input's current one: a changed, truncated, replaced or missing file anywhere is
refused by name.

The root hash is the SHA-256 of the canonical JSON of {path: content hash} over the whole
set (``pipeline.protocol.canonical``), so two reviewers compare one line.
"""

from collections import Counter
from dataclasses import dataclass
from pathlib import Path

import provenance
from pipeline import layout
from pipeline.calibration import gatetable
from pipeline.calibration import selector_tables as calibration
from pipeline.protocol.canonical import sha256_of

SPEC_SUFFIX = ".json"
"""Session specs are the JSON records of the chain; every other record is Parquet."""


@dataclass(frozen=True)
class ResultChain:
    """The verified result set: content hash by path (relative to the work dir), and
    its root hash."""

    files: dict[str, str]
    root_sha256: str

    def counts(self) -> dict[str, int]:
        """Records by kind: session specs, session records, session traces, and the
        tables made from them (run, effects, calibration, audit, ... tables)."""
        kinds = Counter(_kind(path) for path in self.files)
        return {kind: kinds[kind] for kind in ("session specs", "session records",
                                               "session traces", "tables") if kinds[kind]}

    def summary(self) -> str:
        """One line: the records verified by kind, and the root hash."""
        counts = ", ".join(f"{n} {kind}" for kind, n in self.counts().items())
        return (f"result set verified: {len(self.files)} records ({counts}); "
                f"root hash {self.root_sha256}")


def _kind(path: str) -> str:
    if path.startswith(layout.SESSION_SPEC.split("{")[0]):
        return "session specs"
    if path.startswith(layout.SESSION_RUNS.split("{")[0]):
        return "session records"
    if path.startswith(layout.SESSION_TRACE.split("{")[0]):
        return "session traces"
    return "tables"


def identification_records(design) -> list[str]:
    """Every record of an identification profile (``make identify``): its result, checks
    and conflicts, every check session's table, and every search table (candidates and
    runs), in a fixed order; ``design`` is the method's design."""
    paths = [layout.IDENTIFY_RESULT, layout.IDENTIFY_CHECKS, layout.IDENTIFY_CONFLICTS]
    paths += layout.identify_check_paths(design)
    for table in layout.IDENTIFY_TABLES:
        paths += layout.identify_search_paths(design, table)
    return paths


def report_inputs(protocol) -> list[str]:
    """The tables the report reads, the roots of the chain, in a fixed order (for an
    identification profile, every record of it: no table reads the search's run
    tables)."""
    if protocol.identification is not None:
        return identification_records(protocol.identification.design)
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


def expected_records(protocol) -> list[str]:
    """Every record of the profile's result set: the report's inputs and every session's
    spec, records and trace, in a fixed order. The workflow requests them all (``rule
    all``), so a deleted intermediate is rebuilt, with everything made from it, even when
    the outputs downstream of it still exist."""
    paths = report_inputs(protocol)
    if protocol.identification is not None:
        return paths
    for study_id, study in protocol.studies.items():
        for template in (layout.SESSION_SPEC, layout.SESSION_RUNS, layout.SESSION_TRACE):
            paths += layout.session_paths(template, study_id, study)
    return paths


def _read(full: Path) -> dict:
    """The provenance of one record, the record verified against its own content hash."""
    if full.suffix == SPEC_SUFFIX:
        spec, _ = provenance.read_spec(full)
        return spec["provenance"]
    return provenance.read_table(full)[1]


def verify(protocol, workdir: Path = Path("."), roots: list[str] | None = None
           ) -> ResultChain:
    """Read every record reachable from ``roots`` (default: the report's inputs), verify
    each against its own content hash and each recorded input against the input's;
    ``provenance.ProvenanceError`` naming the file otherwise."""
    files: dict[str, str] = {}
    recorded: dict[str, tuple[str, str]] = {}   # input path -> (hash, recorded by)
    pending = list(report_inputs(protocol) if roots is None else roots)
    while pending:
        path = pending.pop()
        if path in files:
            continue
        full = Path(workdir) / path
        if not full.is_file():
            by = recorded.get(path, (None, "the report"))[1]
            raise provenance.ProvenanceError(f"{path}: missing (an input of {by})")
        prov = _read(full)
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
