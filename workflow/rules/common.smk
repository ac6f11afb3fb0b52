"""Helpers shared by the rules: interpreter, profile, paths, logs, input functions."""

import compileall
import math
import re
import shlex
import sys
from pathlib import Path

from snakemake.exceptions import WorkflowError

import provenance
from pipeline import calibration, layout, replays
from pipeline.calibration import gatetable
from pipeline.protocol import located
from pipeline.records.chain import expected_records
from pipeline.sessions import embedding

# Jobs run with the Python of the environment running Snakemake (the venv of `make run`),
# named by its prefix so that `snakemake`, `python -m snakemake` and `.venv/bin/python3`
# give the same params (and no spurious params-triggered rerun).
_PREFIX_PYTHON = Path(sys.prefix) / "bin" / "python"
PYTHON = shlex.quote(str(_PREFIX_PYTHON if _PREFIX_PYTHON.exists() else sys.executable))
PROFILE = config["protocol_profile"]
PROTOCOL_DIR = config["protocol_dir"]
CHECK = layout.CHECK.format(profile=PROFILE)
ID_PATTERN = "[a-z][a-z0-9_]*"


CODE_SETS = {
    "pipeline": (("pipeline", "provenance"), ("pipeline/report",)),
    "sim_pipeline": (("sim", "pipeline", "provenance"), ("pipeline/report",)),
    "analysis_pipeline": (("analysis", "pipeline", "provenance"), ("pipeline/report",)),
    "report": (("analysis", "pipeline", "provenance"), ()),
}
"""The source packages each code stamp covers, and the directories it leaves out: every
stamp but ``report`` leaves out ``pipeline/report/``, so editing the report code redraws
the report only."""


def code_stamp(name):
    """The code stamp ``name`` (results/code/<name>.json), refreshed now: the one code input
    of a rule. It is rewritten only when the content of its packages changes, which reruns
    the rules that depend on it (by modification time), so results never lag behind the
    code that made them (provenance.code). Refreshed in protocol.smk, after the protocol
    passed its checks, so that a refused protocol writes nothing."""
    path = layout.CODE_STAMP.format(name=name)
    packages, exclude = CODE_SETS[name]
    provenance.refresh_code_stamp(Path(path), Path("."), packages, exclude)
    return path


def compile_packages():
    """Compile the bytecode of every package a job imports (``CODE_SETS``), once per
    invocation, before any job starts: each of the profile's hundreds of job processes then
    reads it instead of compiling some 130 modules itself (0.2 CPU s a process), which is
    what happens where ``PYTHONDONTWRITEBYTECODE`` is set. An up-to-date file is left as it
    is; ``__pycache__/`` is ignored by git and by the code stamps (``*.py`` and ``*.c``)."""
    for package in sorted({p for packages, _ in CODE_SETS.values() for p in packages}):
        compileall.compile_dir(package, quiet=1)


def log_file(stage, name):
    """Log path of one job: results/logs/<stage>/<name>.log."""
    return f"{layout.LOGS}/{stage}/{name}.log"


def session_log(stage):
    """Log path template of a per-session job."""
    return log_file(stage, "study={study}/condition={condition}/session={session}")


def study_inputs(template):
    """Input function: ``template`` filled for every session of the wildcard's study."""

    def inputs(wildcards):
        study = PROTOCOL.studies[wildcards.study]
        return layout.session_paths(template, wildcards.study, study)

    return inputs


def family_runs(wildcards):
    """Input function: the run tables of a cross-study family's studies."""
    return expand(layout.STUDY_RUNS, study=PROTOCOL.families[wildcards.family].studies)


def pending_sources():
    """The boundary studies whose stage-1 pick a located condition still waits for (no
    entry in the stage-2 lock, results/stage2.lock). While there are any, this invocation builds stage 1
    only (``rule all``); the next one, reading the lock, builds stage 2 and the rest. A
    stage-1 table of the current freeze without its lock entry is refused: rebuilding it
    would not re-lock it, since it is up to date."""
    sources = sorted({s.source for s in PROTOCOL.located.values()
                      if s.status == located.PENDING})
    for source in sources:
        table = Path(layout.STUDY_BOUNDARY.format(study=source))
        if table.is_file() and \
                provenance.read_provenance(table).get("protocol_sha256") == PROTOCOL.sha256:
            raise WorkflowError(
                f"{layout.STAGE2_LOCK} has no entry '{located.lock_key(PROFILE, source)}', "
                f"but {table} of this freeze exists; delete it to redo the selection and "
                "lock (or restore the lock)")
    return sources


def located_inputs(wildcards):
    """Input function: the stage-1 boundary table a located condition's session spec
    waits for (none for a declared condition)."""
    state = PROTOCOL.located.get((wildcards.study, wildcards.condition))
    return [] if state is None else [layout.STUDY_BOUNDARY.format(study=state.source)]


def session_runtime_min(wildcards):
    """Slurm runtime bound of a session: 0.2 s wall per simulated second, plus 2 min."""
    study = PROTOCOL.studies[wildcards.study]
    runs = study.pairs_per_session * len(study.arms)
    return 2 + math.ceil(runs * study.timeout_s * 0.2 / 60)


def one_of(ids):
    """Wildcard regex matching exactly ``ids`` (matching nothing if there are none)."""
    return "|".join(re.escape(i) for i in ids) or "(?!)"


def calibration_inputs(wildcards):
    """Input function: the calibration tables a calibrated study's session specs embed
    (calmap, outcome, baseline for selector arms, gate for speed-gated arms; none for a
    study without either)."""
    calibration_id = PROTOCOL.studies[wildcards.study].calibrated_by
    if calibration_id is None:
        return []
    return expand(layout.CALIBRATION_TABLE, study=calibration_id,
                  table=embedding.embedded_tables(PROTOCOL, wildcards.study))


def identification_records(wildcards):
    """Input function: the identification's verified records, when `make identify` has
    written them into this results directory (the report's section on it,
    pipeline.report.sections.platform), so that a later identification redraws the
    report; none otherwise."""
    return [layout.IDENTIFY_RECORDS] if Path(layout.IDENTIFY_RECORDS).is_file() else []


def replay_spec(wildcards):
    """Input function: the session spec a replay (replay.smk) re-simulates."""
    return layout.SESSION_SPEC.format(study=wildcards.study, condition=wildcards.condition,
                              session=wildcards.session)


# `snakemake --report` (report.smk, replay.smk): subcategories and labels of the results.
# Evaluated only when the report is built, not when the workflow runs.

# Subcategory and paper counterpart ("-": none) of each LaTeX table of
# results/report/tables/, by name or name prefix (first match). workflow/report/tables.rst
# captions each and names the same paper counterpart (tests/workflow/test_report.py).
REPORT_TABLE_KINDS = (
    ("claims", "Claims and contrasts", "headline claims (protocol/paper.yaml)"),
    ("contrasts", "Claims and contrasts", "Sec. IV-V"),
    ("design", "Claims and contrasts", "-"),
    ("runs", "Records and provenance", "-"),
    ("exclusions", "Records and provenance", "-"),
    ("deviations", "Records and provenance", "-"),
    ("static_authority_", "Static authority", "Table I"),
    ("ablation", "Physics-option ablation", "-"),
    ("ballistic", "Ballistic estimate", "Sec. V"),
    ("boundary_", "Boundary location", "Sec. V"),
    ("stage2", "Boundary location", "Sec. V"),
    ("selector_calibration_", "Selector decisions", "-"),
    ("selector_", "Selector decisions", "-"),
    ("perturbation_", "Selector perturbation audit", "Sec. V"),
    ("execution_", "Selector execution", "Table I"),
    ("branch_fidelity_", "Selector branch fidelity", "Sec. V"),
)


def _report_table_kind(name):
    """(subcategory, paper counterpart) of table ``name``.tex."""
    for key, subcategory, paper in REPORT_TABLE_KINDS:
        if name == key or (key.endswith("_") and name.startswith(key)):
            return subcategory, paper
    return "Other tables", "-"


def report_table_subcategory(wildcards):
    """Report subcategory of one table of results/report/tables/ (pattern {name}.tex)."""
    return _report_table_kind(wildcards.name)[0]


def report_table_labels(wildcards):
    """Report labels of one table: its file and its paper counterpart."""
    return {"table": f"{wildcards.name}.tex", "paper": _report_table_kind(wildcards.name)[1]}


def report_figure_labels(wildcards):
    """Report labels of one figure: its name and the paper figure it reproduces
    (pipeline/report/render/figures.py)."""
    from pipeline.report.render.figures import FIGURES  # matplotlib: only --report pays

    paper = next((s.paper for s in FIGURES if s.name == wildcards.name), "-")
    return {"figure": wildcards.name, "paper": paper}


def replay_labels(wildcards):
    """Report labels of one replay strip: which pair of which session, which arms."""
    entry = replays.find(PROTOCOL, wildcards.study, wildcards.condition,
                         int(wildcards.session), int(wildcards.pair))
    return {"condition": wildcards.condition, "session": int(wildcards.session),
            "pair": int(wildcards.pair), "arms": ", ".join(entry.arms)}
