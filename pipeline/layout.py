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


IDENTIFY_DIR = f"{RESULTS}/identify"
"""Outputs of ``make identify`` (docs/identification.md)."""
IDENTIFY_SOBOL = f"{IDENTIFY_DIR}/search/sobol/part={{part}}/{{table}}.parquet"
IDENTIFY_REFINE = (f"{IDENTIFY_DIR}/search/refine/round={{round}}/centre={{centre}}/"
                   f"{{table}}.parquet")
IDENTIFY_TABLES = ("candidates", "runs")
"""The two tables of a search job, by ``{table}``: one row per candidate, one per run."""
IDENTIFY_CHECK = f"{IDENTIFY_DIR}/check/rank={{rank}}/session={{session}}.parquet"
IDENTIFY_CHECKS = f"{IDENTIFY_DIR}/checks.parquet"
IDENTIFY_CONFLICTS = f"{IDENTIFY_DIR}/conflicts.parquet"
IDENTIFY_RESULT = f"{IDENTIFY_DIR}/identified.parquet"
IDENTIFY_REPORT = f"{IDENTIFY_DIR}/report.md"
IDENTIFY_FIGURE = f"{IDENTIFY_DIR}/search.png"
IDENTIFY_RECORDS = f"{IDENTIFY_DIR}/records.json"


def identify_search_paths(design, table: str, before_round: int | None = None) -> list[str]:
    """The search tables ``table`` of every Sobol part and of every refinement round before
    ``before_round`` (all rounds if None), in a fixed order (``design``: the method's
    ``pipeline.protocol.identification.Design``)."""
    last = design.refine_rounds if before_round is None else before_round - 1
    paths = [IDENTIFY_SOBOL.format(part=p, table=table)
             for p in range(1, design.sobol_batches + 1)]
    paths += [IDENTIFY_REFINE.format(round=r, centre=c, table=table)
              for r in range(1, last + 1) for c in range(1, design.refine_centres + 1)]
    return paths


def identify_check_paths(design) -> list[str]:
    """Every check session's table, by rank then session."""
    return [IDENTIFY_CHECK.format(rank=k, session=s)
            for k in range(1, design.check_candidates + 1)
            for s in range(1, design.check_sessions + 1)]
