"""The ci protocol through a real slurmctld gives the same records as a local run.

Run by `make test-slurm` (tools/test_slurm.sh), which starts a one-node cluster, sets
SLURM_CONF and stops every daemon afterwards; skipped when no cluster is reachable, so
a plain `pytest` never hangs on a missing controller.
"""

import math
import os
import re
import shutil
import subprocess
import sys
from collections import Counter
from pathlib import Path

import pyarrow.parquet as pq
import pytest

from tests.workflow.conftest import SNAKEMAKE, make_workdir, parquet_files

pytestmark = pytest.mark.slurm

# The test cluster has no accounting database: the plugin must poll squeue (it honours
# that only while MinJobAge >= 3 x the initial status delay: 300 s vs 3 x 5 s here), and
# there is no account to charge. A hung run ignores SIGTERM, hence the hard timeout.
# Sessions per slurm job for the test: fewer than the largest ci study's sessions, so
# batching shows as several submissions of one study (the profile's own 16 would give one).
PER_JOB = 3
SLURM_ARGS = ["--executor", "slurm", "--workflow-profile", "workflow/profiles/slurm",
              "--slurm-status-command", "squeue",
              "--slurm-init-seconds-before-status-checks", "5",
              "--slurm-no-account", "--slurm-keep-successful-logs",
              "--group-components", f"sessions_{{study}}={PER_JOB}",
              "--latency-wait", "5", "--jobs", "4", "--cores", "2",
              "--config", "protocol_profile=ci", "protocol_dir=tests/protocol"]
LOCAL_ARGS = ["--workflow-profile", "workflow/profiles/default", "--cores", "2",
              "--config", "protocol_profile=ci", "protocol_dir=tests/protocol"]
TIMEOUT_S = 600


def _cluster_up() -> bool:
    if not os.environ.get("SLURM_CONF") or shutil.which("sinfo") is None:
        return False
    done = subprocess.run(["sinfo", "-h", "-o", "%T"], capture_output=True, text=True)
    return done.returncode == 0 and any(s in done.stdout for s in ("idle", "mixed"))


def _edit_site_fields(config: Path) -> None:
    """What a cluster user does (README, "Running on a cluster"): set the partition and
    the account; this cluster has no accounting, so the account line goes."""
    lines = config.read_text().splitlines(keepends=True)
    partition = [i for i, line in enumerate(lines) if "slurm_partition:" in line]
    account = [i for i, line in enumerate(lines) if "slurm_account:" in line]
    assert len(partition) == 1 and len(account) == 1, "the profile's two EDIT fields moved"
    lines[partition[0]] = '  slurm_partition: "local"\n'
    del lines[account[0]]
    config.write_text("".join(lines))


def _snakemake(workdir: Path, args: list[str]) -> None:
    """Two invocations, as `make run`: stage 1 of boundary location, then the rest."""
    env = {**os.environ, "PYTHONDONTWRITEBYTECODE": "1",
           "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}
    for _ in range(2):
        done = subprocess.run(["timeout", "-k", "15", str(TIMEOUT_S), *SNAKEMAKE, *args],
                              cwd=workdir, capture_output=True, text=True, env=env)
        assert done.returncode == 0, \
            f"snakemake failed ({done.returncode}):\n{done.stdout}\n{done.stderr}"


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    if not _cluster_up():
        pytest.skip("no SLURM cluster reachable (run `make test-slurm`)")
    # compute nodes read the work dir: keep it on a path every node sees (here: one node)
    local = make_workdir(tmp_path_factory.mktemp("local"))
    slurm = make_workdir(tmp_path_factory.mktemp("slurm"))
    _edit_site_fields(slurm / "workflow" / "profiles" / "slurm" / "config.yaml")
    _snakemake(local, LOCAL_ARGS)
    _snakemake(slurm, SLURM_ARGS)
    return local, slurm


def test_slurm_records_equal_local_records(runs):
    local, slurm = runs
    files = parquet_files(local)
    assert files, "the local run wrote no Parquet output"
    assert parquet_files(slurm) == files
    for path in files:
        a, b = pq.read_table(local / path), pq.read_table(slurm / path)
        assert a.schema.equals(b.schema, check_metadata=True), path
        assert a.equals(b), path


def test_sessions_ran_as_grouped_slurm_jobs(runs):
    """Every session went through sbatch, batched per study: each study's group went out in
    at least ceil(sessions / PER_JOB) and at most one submission per session (Snakemake
    fills a group job from the sessions ready at that moment), some study was batched,
    every submission has its slurm log, and besides the session groups only the replay
    jobs (a re-simulation each) were submitted: aggregation and report are local rules."""
    _, slurm = runs
    log = "".join(p.read_text()
                  for p in sorted((slurm / ".snakemake" / "log").glob("*.snakemake.log")))
    submitted = re.findall(r"submitted with SLURM jobid (\d+) \(log: (\S+)\)", log)
    sessions = Counter(p.parent.parent.parent.name.removeprefix("study=")
                       for p in (slurm / "results" / "sessions").rglob("runs.parquet"))
    jobs = Counter()
    for _, path in submitted:
        assert Path(path).is_file(), path
        if "/rule_replay/" in path:
            continue
        group = re.search(r"/group_sessions_([a-z0-9_]+?)_session/", path)
        assert group, f"submitted but neither a session group nor a replay: {path}"
        jobs[group[1]] += 1
    assert set(jobs) == set(sessions), (jobs, sessions)
    for study, n in sessions.items():
        assert math.ceil(n / PER_JOB) <= jobs[study] <= n, (study, jobs[study], n)
    assert any(jobs[study] < n for study, n in sessions.items()), (jobs, sessions)
