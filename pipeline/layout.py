"""Relative paths of every pipeline output, shared by the Snakefile and the CLI."""

RESULTS = "results"
CHECK = f"{RESULTS}/protocol/{{profile}}.check.json"
CODE_STAMP = f"{RESULTS}/code/{{name}}.json"
"""A code stamp (``provenance.code``): the content hash of the source packages a rule runs."""
SESSION_SPEC = f"{RESULTS}/specs/study={{study}}/condition={{condition}}/session={{session}}.json"
SESSION_RUNS = (f"{RESULTS}/sessions/study={{study}}/condition={{condition}}/"
                f"session={{session}}/runs.parquet")
SESSION_TRACE = (f"{RESULTS}/traces/study={{study}}/condition={{condition}}/"
                 f"session={{session}}/part-0.parquet")
STUDY_RUNS = f"{RESULTS}/{{study}}/runs.parquet"
STUDY_EFFECTS = f"{RESULTS}/{{study}}/effects.parquet"
CROSS_STUDY_DIR = "cross_study"
"""results/ folder of the cross-study families' effects (a reserved study id)."""
FAMILY_EFFECTS = f"{RESULTS}/{CROSS_STUDY_DIR}/{{family}}/effects.parquet"
STUDY_DECISIONS = f"{RESULTS}/{{study}}/decisions.parquet"
STUDY_BOUNDARY = f"{RESULTS}/{{study}}/boundary.parquet"
STUDY_PERTURBATION = f"{RESULTS}/{{study}}/perturbation.parquet"
STUDY_BRANCH_FIDELITY = f"{RESULTS}/{{study}}/branch_fidelity.parquet"
CALIBRATION_TABLE = f"{RESULTS}/{{study}}/{{table}}.parquet"
SELECTOR_TABLES = ("calmap", "outcome", "baseline")
"""The selector's calibration tables, by ``{table}`` of ``CALIBRATION_TABLE``."""
GATE_TABLE = "gate"
"""The DART speed gate's calibration table, by ``{table}`` of ``CALIBRATION_TABLE``."""
REPLAY = f"{RESULTS}/replays/{{study}}/{{condition}}_s{{session}}_p{{pair}}.png"
STAGE2_LOCK = f"{RESULTS}/stage2.lock"
"""The stage-2 lock (``pipeline.boundary.stage2``): published with the results it governs."""
REPORT_DIR = f"{RESULTS}/report"
REPORT = f"{REPORT_DIR}/report.md"
REPORT_HTML = f"{REPORT_DIR}/report.html"
REPORT_RECORDS = f"{REPORT_DIR}/records.json"
"""The verified result set of the report: content hash by path and the root hash."""
REPORT_TABLES = f"{REPORT_DIR}/tables"
REPORT_FIGURES = f"{REPORT_DIR}/figures"
LOGS = f"{RESULTS}/logs"


def sessions_of(study) -> list[tuple[str, int]]:
    """(condition, session index) of every session of a study
    (``pipeline.protocol.model.Study``), sessions 1-based."""
    return [(c.id, s) for c in study.conditions for s in range(1, study.sessions + 1)]


def session_paths(template: str, study_id: str, study) -> list[str]:
    """``template`` filled for every session of a study."""
    return [template.format(study=study_id, condition=c, session=s)
            for c, s in sessions_of(study)]
