"""The result set as evidence, on the ci protocol end to end (docs/pipeline.md,
verification): a record of every kind edited, replaced, truncated or deleted is refused by
name or rebuilt to the same records, a failed run is not masked by the next, and a run
killed with SIGKILL at seeded points resumes to byte-identical records. Each is a
robustness case counted at the end of `make test` (tests/conftest.py).

A module of its own so that pytest-xdist runs it beside test_workflow.py (each builds its
own ci run)."""

import contextlib
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from pipeline import layout
from pipeline.records import chain
from provenance import ProvenanceError, read_provenance, write_table

from .conftest import (
    CI,
    CI_PROTOCOL,
    SNAKEMAKE,
    STAGE2_PENDING,
    ci_protocol,
    commit_all,
    make_workdir,
    parquet_files,
    read_tables,
    snakemake,
)

TAMPERED_KINDS = {
    "session records": "results/sessions/study=ci_jump/condition=a20_r1_v8/session=1/runs.parquet",
    "session trace": "results/traces/study=ci_jump/condition=a20_r1_v8/session=2/part-0.parquet",
    "run table": "results/ci_jump/runs.parquet",
    "effects table": "results/ci_jump/effects.parquet",
    "calibration table": "results/ci_calibration/calmap.parquet",
    "gate table": "results/ci_calibration/gate.parquet",
    "decisions table": "results/ci_selector/decisions.parquet",
    "boundary table": "results/ci_boundary/boundary.parquet",
    "perturbation audit": "results/ci_calibration/perturbation.parquet",
    "cross-study effects": "results/cross_study/ci_cross_study/effects.parquet",
    "session spec": "results/specs/study=ci_jump/condition=a20_r1_v8/session=1.json",
}
"""One record of every kind the report's result set holds (pipeline.report.chain)."""


def _edit_keeping_metadata(path: Path) -> None:
    """Change one value of the table at ``path`` and write it back with its schema metadata
    (provenance and recorded content hash) untouched, as a hand edit with pyarrow would; of
    a session spec, change its seed and leave its provenance as it was."""
    if path.suffix == ".json":
        spec = json.loads(path.read_text())
        spec["session"]["seed"] += 1
        path.write_text(json.dumps(spec, indent=2, sort_keys=True) + "\n")
        return
    table = pq.read_table(path)
    frame = table.to_pandas()
    column = next(c for c in frame.columns if frame[c].dtype.kind in "fi")
    frame.loc[0, column] = frame.loc[0, column] + 1
    edited = pa.Table.from_pandas(frame, preserve_index=False)
    pq.write_table(edited.replace_schema_metadata(table.schema.metadata), path)


@pytest.mark.case("tampered records")
@pytest.mark.parametrize("kind", sorted(TAMPERED_KINDS))
def test_an_edited_record_of_any_kind_is_refused_by_name(ci_run, tmp_path, kind):
    """The hash chain: a record edited in place (metadata kept) no longer hashes to the
    content hash its writer recorded, and the report's verification names the file."""
    workdir = make_workdir(tmp_path / "tampered")
    shutil.copytree(ci_run / "results", workdir / "results")
    path = TAMPERED_KINDS[kind]
    _edit_keeping_metadata(workdir / path)
    with pytest.raises(ProvenanceError, match=re.escape(f"{path}: content hash differs")):
        chain.verify(ci_protocol(workdir), workdir)


@pytest.mark.case("tampered records")
def test_a_replaced_record_is_refused_by_the_table_made_from_it(ci_run, tmp_path):
    """A session file rewritten with a consistent hash of its own (a replacement, not an
    edit) no longer matches the hash the run table recorded when it was made from it."""
    workdir = make_workdir(tmp_path / "replaced")
    shutil.copytree(ci_run / "results", workdir / "results")
    path = TAMPERED_KINDS["session records"]
    frame = pq.read_table(workdir / path).to_pandas()
    column = next(c for c in frame.columns if frame[c].dtype.kind == "f")
    frame.loc[0, column] = frame.loc[0, column] + 1
    write_table(frame, workdir / path, read_provenance(workdir / path))   # hashes itself anew
    with pytest.raises(ProvenanceError, match=re.escape(
            f"{path}: content hash") + ".*recorded by results/ci_jump/runs.parquet"):
        chain.verify(ci_protocol(workdir), workdir)


@pytest.mark.case("tampered records")
def test_corrupt_and_edited_inputs_stop_the_job_that_reads_them(ci_run, tmp_path):
    """A job refuses a truncated input, or one edited in place, naming the file, exit 2."""
    workdir = make_workdir(tmp_path / "corrupt")
    shutil.copytree(ci_run / "results", workdir / "results")
    cli = [sys.executable, "-m", "pipeline", "--protocol-dir", CI_PROTOCOL]
    session = workdir / TAMPERED_KINDS["session records"]
    session.write_bytes(session.read_bytes()[: session.stat().st_size // 2])
    done = subprocess.run([*cli, "runs", "--profile", "ci", "--study", "ci_jump", "--out",
                           str(tmp_path / "runs.parquet")], cwd=workdir, capture_output=True,
                          text=True)
    assert done.returncode == 2
    assert f"{TAMPERED_KINDS['session records']}: not a readable Parquet file" in done.stderr
    assert "(read by rule run_table, `python -m pipeline runs`)" in done.stderr
    _edit_keeping_metadata(workdir / TAMPERED_KINDS["run table"])
    done = subprocess.run([*cli, "effects", "--profile", "ci", "--study", "ci_jump", "--runs",
                           TAMPERED_KINDS["run table"], "--out", str(tmp_path / "e.parquet")],
                          cwd=workdir, capture_output=True, text=True)
    assert done.returncode == 2
    assert f"{TAMPERED_KINDS['run table']}: content hash differs" in done.stderr
    assert not (tmp_path / "e.parquet").exists()


def test_the_report_prints_the_root_hash_of_the_verified_result_set(ci_run):
    records = json.loads((ci_run / layout.REPORT_RECORDS).read_text())
    verified = chain.verify(ci_protocol(ci_run), ci_run)   # the untouched set verifies
    assert records == {"root_sha256": verified.root_sha256, "files": verified.files}
    assert set(TAMPERED_KINDS.values()) <= set(records["files"])
    assert records["root_sha256"] in (ci_run / layout.REPORT).read_text()


# No silent finish: a rerun rebuilds what is missing, or refuses by name; it never exits 0
# while a record the report stands on is absent, unreadable or changed.

def _finished_copy(ci_run: Path, target: Path) -> Path:
    """A committed work dir like ``ci_run`` holding a copy of its finished results (with
    their modification times), so that Snakemake sees them as up to date."""
    workdir = make_workdir(target)
    commit_all(workdir)
    shutil.copytree(ci_run / "results", workdir / "results")
    return workdir


def _truncate(path: Path) -> None:
    path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])


def _same_results(workdir: Path, ci_run: Path) -> None:
    assert read_tables(workdir) == read_tables(ci_run)
    assert (workdir / layout.REPORT_RECORDS).read_bytes() == \
        (ci_run / layout.REPORT_RECORDS).read_bytes()


DELETED_KINDS = {
    "run table": TAMPERED_KINDS["run table"],
    "session spec": TAMPERED_KINDS["session spec"],
    "session trace": TAMPERED_KINDS["session trace"],
    "calibration table": TAMPERED_KINDS["calibration table"],
}
"""Intermediates whose downstream outputs stay up to date when they are deleted."""


@pytest.mark.case("tampered records")
@pytest.mark.parametrize("kind", sorted(DELETED_KINDS))
def test_a_deleted_intermediate_is_rebuilt_with_everything_made_from_it(ci_run, tmp_path,
                                                                       kind):
    workdir = _finished_copy(ci_run, tmp_path / "deleted")
    (workdir / DELETED_KINDS[kind]).unlink()
    done = snakemake(workdir)
    assert "result set verified: " in done.stdout
    assert (workdir / DELETED_KINDS[kind]).is_file()
    _same_results(workdir, ci_run)


CORRUPTED_KINDS = {
    "truncated session records": (TAMPERED_KINDS["session records"], _truncate,
                                  "not a readable Parquet file"),
    "truncated session spec": (TAMPERED_KINDS["session spec"], _truncate, "not valid JSON"),
    "edited run table": (TAMPERED_KINDS["run table"], _edit_keeping_metadata,
                         "content hash differs"),
}
READERS = {"truncated session records": {"run_table"},
           "truncated session spec": {"all"},
           "edited run table": {"effects", "cross_study_effects"}}
"""The rules whose jobs read each changed record first once its newer modification time
reruns the jobs made from it (two of them may run at once on two cores). The spec is an
output of its session job, read by no job but a replay (none of this session) and the
verification."""


@pytest.mark.case("tampered records")
@pytest.mark.parametrize("kind", sorted(CORRUPTED_KINDS))
@pytest.mark.parametrize("mtime", ["kept", "new"])
def test_a_record_changed_after_the_run_is_refused_by_name(ci_run, tmp_path, kind, mtime):
    """Changed in place after the run. With its modification time kept (a copy that keeps
    times, bit rot), Snakemake sees every output as up to date and would rebuild nothing:
    the verification that ends the run refuses the record by name. With a new one, the
    first job that reads it refuses it by name and rule (for a spec, which only a replay
    reads, the verification)."""
    workdir = _finished_copy(ci_run, tmp_path / "changed")
    path, change, says = CORRUPTED_KINDS[kind]
    times = (workdir / path).stat()
    change(workdir / path)
    if mtime == "kept":
        os.utime(workdir / path, ns=(times.st_atime_ns, times.st_mtime_ns))
    done = snakemake(workdir, check=False)
    output = done.stdout + done.stderr
    assert done.returncode != 0
    assert f"{path}: {says}" in output, output
    if mtime == "kept":
        assert ("(read by rule all, `python -m pipeline verify`); delete it and run again"
                in output), output
    else:
        readers = set(re.findall(r"\(read by rule (\w+), `python -m ", output))
        assert readers and readers <= READERS[kind], output


@pytest.mark.case("tampered records")
def test_a_corrupt_record_deleted_as_told_is_rebuilt(ci_run, tmp_path):
    workdir = _finished_copy(ci_run, tmp_path / "told")
    path = workdir / TAMPERED_KINDS["session records"]
    _truncate(path)
    assert snakemake(workdir, check=False).returncode != 0
    path.unlink()
    snakemake(workdir)
    _same_results(workdir, ci_run)


@pytest.mark.case("tampered records")
def test_a_failed_run_is_not_masked_by_the_next(ci_run, tmp_path):
    """A truncated session file stops the run table that reads it, naming the file and the
    rule; Snakemake removes the failed job's output, and the next run, which then has the
    run table to build, fails the same way instead of finishing over it."""
    workdir = _finished_copy(ci_run, tmp_path / "masked")
    session = TAMPERED_KINDS["session records"]
    _truncate(workdir / session)
    (workdir / TAMPERED_KINDS["run table"]).unlink()
    for _ in range(2):
        done = snakemake(workdir, check=False)
        output = done.stdout + done.stderr
        assert done.returncode != 0
        assert f"{session}: not a readable Parquet file" in output
        assert "(read by rule run_table, `python -m pipeline runs`)" in output
        assert not (workdir / TAMPERED_KINDS["run table"]).exists()


KILL_SEED = 20261217
KILLS = 3
"""kill -9 trials: after a seeded number of finished jobs plus a seeded delay, so that the
kill lands inside a session, an aggregation job or between jobs."""


def _kill_points(seed: int = KILL_SEED, count: int = KILLS) -> list[tuple[int, float]]:
    """(finished jobs before the kill, delay after the last of them in s), ``count`` times.
    The ci profile has 93 jobs over `make run`'s two invocations, so the kills land before
    the end, and some in the second invocation."""
    rng = np.random.default_rng(seed)
    return [(int(rng.integers(1, 21)), float(rng.uniform(0.0, 3.0))) for _ in range(count)]


@pytest.mark.case("kill -9 trials")
@pytest.mark.parametrize("trial", range(KILLS), ids=lambda t: f"kill{t + 1}")
def test_kill_9_at_a_seeded_point_resumes_to_byte_identical_records(ci_run, tmp_path, trial):
    """Killed (SIGKILL to the whole process group) at seeded points, unlocked and rerun
    each time, as `make run` is: every record, spec and lock, and the report's result set,
    equal the clean run's byte for byte."""
    workdir = make_workdir(tmp_path / "killed")
    commit_all(workdir)
    points, killed = _kill_points(KILL_SEED + trial), 0
    while killed < len(points):
        after, delay = points[killed]
        process = subprocess.Popen([*SNAKEMAKE, *CI], cwd=workdir, stdout=subprocess.PIPE,
                                   stderr=subprocess.STDOUT, text=True,
                                   start_new_session=True)
        finished, reached, output = 0, False, []
        for line in process.stdout:
            output.append(line)
            finished += line.startswith("Finished jobid")
            if finished == after:
                reached = True
                break
        if not reached:   # the invocation ended first: it must have been stage 1 only
            assert process.wait() == 0 and STAGE2_PENDING in "".join(output), output[-20:]
            continue
        time.sleep(delay)
        with contextlib.suppress(ProcessLookupError):
            os.killpg(process.pid, signal.SIGKILL)
        process.communicate(timeout=120)
        snakemake(workdir, "--unlock")
        killed += 1
    snakemake(workdir)
    compared = [p for p in sorted((ci_run / "results").rglob("*"))
                if p.is_file() and "logs" not in p.relative_to(ci_run).parts
                and p.suffix in (".parquet", ".json", ".lock")]
    assert len(compared) > 100
    for path in compared:
        twin = workdir / path.relative_to(ci_run)
        assert twin.read_bytes() == path.read_bytes(), path.relative_to(ci_run)
    assert sorted(p.relative_to(workdir) for p in (workdir / "results").rglob("*.parquet")) \
        == parquet_files(ci_run)
