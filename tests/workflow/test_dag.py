"""The job graph of every protocol profile, from a dry run through ``snakemake.api``
(tests/workflow/dag_jobs.py, in a subprocess); no job runs, a few seconds per graph.

Two states per profile (docs/protocol.md, located conditions):

- the checkout as it is: on a fresh checkout every located stage-2 condition's pick is
  pending, and the ``all`` target asks for stage 1 only -- the sessions, run table and
  ``boundary_select`` of each boundary study a located condition waits for
  (workflow/rules/common.smk::pending_sources). Expectations follow the lock the checkout
  holds, so a checkout with its picks locked is tested as the next state;
- a copy of the repository with a stage-2 lock resolving every pending pick (to the first
  condition of its boundary study): the whole DAG, report included.

In each: every session of every study to build is one ``session`` job (which writes
its spec too), each study has one ``run_table`` job, and the set of rules is the
profile's expected one.
"""

import json
import os
import subprocess
import sys
from collections import Counter
from pathlib import Path

import pytest

from pipeline import layout
from pipeline import protocol as protocol_loader
from pipeline.protocol import located

from .conftest import REPO, make_workdir

PROTOCOL_DIRS = {"default": "protocol", "full": "protocol", "ci": "tests/protocol",
                 "identify": "protocol", "identify_ci": "tests/protocol"}
"""Profile -> its protocol directory, relative to the working directory."""
STAGE2_LOCK = layout.STAGE2_LOCK
"""The stage-2 lock, relative to the working directory."""

HELPER = Path(__file__).with_name("dag_jobs.py")
STAGE1_RULES = {"all", "session", "run_table", "boundary_select"}
COMMON_RULES = STAGE1_RULES | {"effects", "calibration_tables", "decisions",
                               "perturbation_audit", "branch_fidelity", "report"}
FULL_DAG_RULES = {
    "ci": COMMON_RULES | {"cross_study_effects", "gate_table", "replay"},
    "default": COMMON_RULES | {"replay"},
    "full": COMMON_RULES | {"cross_study_effects", "gate_table"},
}
"""Rules of each profile's DAG when no stage-2 pick is pending."""
PROFILES = sorted(FULL_DAG_RULES)


def dag_jobs(workdir: Path, profile: str, snakefile: str = "Snakefile") -> list[dict]:
    """The dry run's jobs (rule, wildcards) of ``profile`` in ``workdir``."""
    config = [f"protocol_profile={profile}", f"protocol_dir={PROTOCOL_DIRS[profile]}"]
    env = {**os.environ, "PYTHONDONTWRITEBYTECODE": "1"}
    done = subprocess.run([sys.executable, str(HELPER), str(workdir), "--snakefile", snakefile,
                           *config], cwd=workdir,
                          capture_output=True, text=True, timeout=120, env=env)
    assert done.returncode == 0, f"the DAG of '{profile}' does not build:\n{done.stderr}"
    return json.loads(done.stdout.strip().splitlines()[-1])["jobs"]


def load(workdir: Path, profile: str):
    return protocol_loader.load(profile, root=workdir / PROTOCOL_DIRS[profile],
                                stage2_lock=workdir / STAGE2_LOCK)


def pending(proto) -> list[str]:
    """The boundary studies whose stage-1 pick a located condition waits for."""
    return sorted({s.source for s in proto.located.values() if s.status == located.PENDING})


def check_dag(jobs: list[dict], proto, profile: str) -> None:
    """The assertions of the module docstring, for the state ``proto`` is in."""
    sources = pending(proto)
    studies = sources or sorted(proto.studies)
    rules = {j["rule"] for j in jobs}
    expected_rules = STAGE1_RULES if sources else FULL_DAG_RULES[profile]
    assert rules == expected_rules, (
        f"{profile}: rules missing {sorted(expected_rules - rules)}, "
        f"unexpected {sorted(rules - expected_rules)}")

    expected = Counter((study, condition, str(session)) for study in studies
                       for condition, session in layout.sessions_of(proto.studies[study]))
    for rule in ("session",):
        got = Counter((j["wildcards"]["study"], j["wildcards"]["condition"],
                       j["wildcards"]["session"]) for j in jobs if j["rule"] == rule)
        assert got == expected, (
            f"{profile}: {rule} jobs missing {sorted(expected - got)[:10]}, extra or "
            f"repeated {sorted(got - expected)[:10]}")

    run_tables = Counter(j["wildcards"]["study"] for j in jobs if j["rule"] == "run_table")
    assert run_tables == Counter(studies), f"{profile}: run_table jobs {dict(run_tables)}"
    if sources:
        selects = sorted(j["wildcards"]["study"] for j in jobs if j["rule"] == "boundary_select")
        assert selects == sources
    else:
        assert Counter(j["rule"] for j in jobs)["report"] == 1


@pytest.mark.parametrize("profile", PROFILES)
def test_dag_of_the_checkout(profile):
    proto = load(REPO, profile)
    check_dag(dag_jobs(REPO, profile), proto, profile)


def write_lock(workdir: Path) -> None:
    """A stage-2 lock resolving every pending pick of every profile to the first
    condition of its boundary study (the format of pipeline/boundary/stage2.py)."""
    path = workdir / STAGE2_LOCK
    lock = json.loads(path.read_text()) if path.is_file() else {"format": 1, "selections": {}}
    for profile in PROFILES:
        proto = load(workdir, profile)
        for source in pending(proto):
            chosen = proto.declared_studies[source].conditions[0].id
            lock["selections"][located.lock_key(profile, source)] = {
                "protocol_sha256": proto.sha256, "stage1_sha256": "0" * 64,
                "rule": {}, "chosen": {"condition": chosen},
                "reason": "written by tests/workflow/test_dag.py", "code_version": {}}
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(lock, indent=2, sort_keys=True) + "\n")


@pytest.fixture(scope="module")
def locked_workdir(tmp_path_factory) -> Path:
    workdir = make_workdir(tmp_path_factory.mktemp("dag_locked"))
    write_lock(workdir)
    return workdir


@pytest.mark.parametrize("profile", PROFILES)
def test_dag_with_stage2_locked(locked_workdir, profile):
    proto = load(locked_workdir, profile)
    assert not pending(proto)
    check_dag(dag_jobs(locked_workdir, profile), proto, profile)


def test_check_dag_can_fail():
    """check_dag refuses a stage-1 DAG with a session job missing, one repeated, or a
    run table missing (synthetic jobs of the checkout's ci protocol, no Snakemake)."""
    proto = load(REPO, "ci")
    sources = pending(proto) or pytest.skip("the checkout's ci picks are locked")
    sessions = [{"study": s, "condition": c, "session": str(n)}
                for s in sources for c, n in layout.sessions_of(proto.studies[s])]
    good = ([{"rule": "all", "wildcards": {}}]
            + [{"rule": r, "wildcards": w} for r in ("session",) for w in sessions]
            + [{"rule": r, "wildcards": {"study": s}}
               for r in ("run_table", "boundary_select") for s in sources])
    check_dag(good, proto, "ci")
    session_jobs = [i for i, j in enumerate(good) if j["rule"] == "session"]
    for bad in (
            [j for i, j in enumerate(good) if i != session_jobs[0]],
            [*good, good[session_jobs[0]]],
            [j for j in good
             if j["rule"] != "run_table" or j["wildcards"] != {"study": sources[0]}],
    ):
        with pytest.raises(AssertionError):
            check_dag(bad, proto, "ci")


def test_every_rule_has_a_docstring():
    """Thin rules with docstrings: the first line of every rule body states what it makes."""
    missing = []
    for path in [REPO / "Snakefile", *sorted((REPO / "workflow" / "rules").glob("*.smk"))]:
        lines = path.read_text(encoding="utf-8").splitlines()
        for index, line in enumerate(lines):
            if line.startswith("rule ") and line.rstrip().endswith(":"):
                body = next((x.strip() for x in lines[index + 1:] if x.strip()), "")
                if not body.startswith('"""'):
                    missing.append(f"{path.relative_to(REPO)}:{index + 1}: {line.strip()}")
    assert not missing, "rules without a docstring:\n  " + "\n  ".join(missing)


@pytest.mark.parametrize("profile", ["identify", "identify_ci"])
def test_dag_of_the_identification(profile):
    """make identify's graph: one job per Sobol part, per refinement round and centre, per
    check candidate and session; one selection, one report, one verification."""
    design = load(REPO, profile).identification.design
    jobs = dag_jobs(REPO, profile, "workflow/identify.smk")
    counts = Counter(j["rule"] for j in jobs)
    assert counts == {"identify_sobol": design.sobol_batches,
                      "identify_refine": design.refine_rounds * design.refine_centres,
                      "identify_check": design.check_candidates * design.check_sessions,
                      "identify_select": 1, "identify_report": 1, "all": 1}
    parts = sorted(int(j["wildcards"]["part"]) for j in jobs if j["rule"] == "identify_sobol")
    assert parts == list(range(1, design.sobol_batches + 1))
