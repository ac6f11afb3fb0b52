"""Fixtures: a copy of the repository in a temp dir, and the Snakemake CLI on it."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pyarrow.parquet as pq
import pytest

from pipeline import layout, protocol

REPO = Path(__file__).resolve().parents[2]
COPIED = ("Snakefile", "workflow", "pipeline", "protocol", "sim", "analysis", "provenance",
          "tests/protocol", ".gitignore")
SNAKEMAKE = [sys.executable, "-m", "snakemake"]
CI = ["--workflow-profile", "workflow/profiles/default", "--cores", "2",
      "--config", "protocol_profile=ci", "protocol_dir=tests/protocol"]
CI_PROTOCOL = "tests/protocol"
"""The ci test protocol's directory, relative to a work dir."""


def ci_protocol(workdir: Path) -> protocol.Protocol:
    """The ci profile of ``workdir`` with the located conditions its stage-2 lock fixed."""
    return protocol.load("ci", workdir / CI_PROTOCOL, stage2_lock=workdir / layout.STAGE2_LOCK)


def make_workdir(target: Path) -> Path:
    """Copy the workflow, packages and protocols (with their locks) into ``target``; the
    test protocol's links to the shared files of protocol/ stay links."""
    target.mkdir(parents=True, exist_ok=True)
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc")
    for name in COPIED:
        source = REPO / name
        if source.is_dir():
            shutil.copytree(source, target / name, ignore=ignore, symlinks=True)
        else:
            shutil.copy2(source, target / name)
    return target


STAGE2_PENDING = "run again to build stage 2"
"""What the Snakefile's onsuccess prints when it built stage 1 only (docs/pipeline.md, make
run: two invocations)."""


def snakemake(workdir: Path, *args: str, check: bool = True,
              base: tuple[str, ...] | list[str] = tuple(CI)) -> subprocess.CompletedProcess:
    """Run the Snakemake CLI with ``base`` (default: the ci profile) and ``args`` in
    ``workdir``, and once more if it built stage 1 of boundary location only, as `make run`
    does."""
    env = {**os.environ, "PYTHONDONTWRITEBYTECODE": "1"}
    done = subprocess.run([*SNAKEMAKE, *base, *args], cwd=workdir, capture_output=True,
                          text=True, timeout=600, env=env)
    if done.returncode == 0 and STAGE2_PENDING in done.stdout + done.stderr:
        done = subprocess.run([*SNAKEMAKE, *base, *args], cwd=workdir, capture_output=True,
                              text=True, timeout=600, env=env)
    if check and done.returncode != 0:
        raise AssertionError(f"snakemake failed ({done.returncode}):\n{done.stdout}\n"
                             f"{done.stderr}")
    return done


def parquet_files(workdir: Path) -> list[Path]:
    """Every Parquet output under results/, sorted, relative to ``workdir``."""
    return sorted(p.relative_to(workdir) for p in (workdir / "results").rglob("*.parquet"))


def mtimes(workdir: Path) -> dict[Path, int]:
    """Modification time (ns) of every file under results/ except logs."""
    return {p.relative_to(workdir): p.stat().st_mtime_ns
            for p in (workdir / "results").rglob("*")
            if p.is_file() and "logs" not in p.parts}


def read_tables(workdir: Path) -> dict[Path, object]:
    """Every results/ Parquet file as a pyarrow Table (with its schema metadata)."""
    return {p: pq.read_table(workdir / p) for p in parquet_files(workdir)}


def commit_all(workdir: Path) -> None:
    """Make ``workdir`` a git checkout with everything committed, as a fresh clone is. The
    commit's author, date and message are fixed, so two work dirs of the same files get
    the same commit hash (and so the same provenance)."""
    git = ["git", "-C", str(workdir), "-c", "user.name=test", "-c", "user.email=test@localhost"]
    env = {**os.environ, "GIT_AUTHOR_DATE": "2026-01-01T00:00:00Z",
           "GIT_COMMITTER_DATE": "2026-01-01T00:00:00Z"}
    for args in (["init", "-q"], ["add", "-A"], ["commit", "-q", "-m", "fresh clone"]):
        subprocess.run([*git, *args], check=True, capture_output=True, env=env)


@pytest.fixture(scope="module")
def ci_run(tmp_path_factory) -> Path:
    """One complete `snakemake` run of the ci profile in a fresh copy, committed to git
    first like a fresh clone (shared per module)."""
    workdir = make_workdir(tmp_path_factory.mktemp("ci_run"))
    commit_all(workdir)
    snakemake(workdir)
    return workdir
