"""`make identify` end to end on the ci test method (tests/protocol/identification/
ci_identify.yaml): every job of workflow/identify.smk in a fresh, committed copy; the
records chained and verified; a second invocation builds nothing; the same protocol and
code give the same records in another copy; a record changed afterwards is refused by
name; each workflow refuses the other's profiles."""

import json
import re
import shutil
import subprocess
from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from pipeline import layout, protocol
from pipeline.records import chain
from provenance import ProvenanceError

from .conftest import SNAKEMAKE, commit_all, make_workdir, mtimes, snakemake

IDENTIFY = ["-s", "workflow/identify.smk", "--workflow-profile", "workflow/profiles/default",
            "--cores", "2", "--config", "protocol_profile=identify_ci",
            "protocol_dir=tests/protocol"]


def identify(workdir: Path, *args: str, check: bool = True) -> subprocess.CompletedProcess:
    """`make identify` on the ci test method in ``workdir``."""
    return snakemake(workdir, *args, check=check, base=IDENTIFY)


def _protocol(workdir: Path):
    return protocol.load("identify_ci", workdir / "tests/protocol")


@pytest.fixture(scope="module")
def identify_run(tmp_path_factory) -> Path:
    workdir = make_workdir(tmp_path_factory.mktemp("identify_run"))
    commit_all(workdir)
    done = identify(workdir)
    workdir.joinpath("first_run.log").write_text(done.stdout + done.stderr)
    return workdir


def test_every_record_is_built_chained_and_verified(identify_run):
    proto = _protocol(identify_run)
    expected = chain.expected_records(proto)
    assert all((identify_run / p).is_file() for p in expected)
    verified = chain.verify(proto, identify_run)
    assert set(verified.files) == set(expected)
    records = json.loads((identify_run / layout.IDENTIFY_RECORDS).read_text())
    assert records["root_sha256"] == verified.root_sha256
    log = (identify_run / "first_run.log").read_text()
    assert f"root hash {verified.root_sha256}" in log
    result = pq.read_table(identify_run / layout.IDENTIFY_RESULT).to_pylist()[0]
    report = (identify_run / layout.IDENTIFY_REPORT).read_text()
    assert ("**Identified: " in report) == (result["chosen"] is not None)
    assert (identify_run / layout.IDENTIFY_FIGURE).stat().st_size > 10_000
    candidates = pq.read_table(identify_run / layout.IDENTIFY_SOBOL.format(
        part=1, table="candidates")).to_pandas()
    assert {"loss", "term_dart_lands_35_13", "u_damper_rebound_ratio"} <= set(candidates)
    checks = pq.read_table(identify_run / layout.IDENTIFY_CHECKS).to_pandas()
    assert set(checks["target"]) == {"static_pitch_nose_up", "dart_lands_35_13",
                                     "wheel_hard_limit"}


def test_a_second_invocation_builds_nothing(identify_run, tmp_path):
    workdir = tmp_path / "again"
    shutil.copytree(identify_run, workdir, symlinks=True)
    before = mtimes(workdir)
    done = identify(workdir)
    assert "identify_sobol" not in done.stdout + done.stderr
    assert mtimes(workdir) == before


def test_the_same_protocol_and_code_give_the_same_records(identify_run, tmp_path):
    """A second copy, committed the same way, run from scratch: every record's content
    hash and the root hash are equal (no time, order or machine state in a record)."""
    workdir = make_workdir(tmp_path / "twin")
    commit_all(workdir)
    identify(workdir)
    ours = json.loads((identify_run / layout.IDENTIFY_RECORDS).read_text())
    theirs = json.loads((workdir / layout.IDENTIFY_RECORDS).read_text())
    assert theirs == ours


@pytest.mark.case("tampered records")
def test_a_changed_search_record_is_refused_by_name(identify_run, tmp_path):
    workdir = tmp_path / "tampered"
    shutil.copytree(identify_run, workdir, symlinks=True)
    path = layout.IDENTIFY_SOBOL.format(part=2, table="runs")
    table = pq.read_table(workdir / path)
    frame = table.to_pandas()
    frame.loc[0, "max_abs_wheel_speed_radps"] += 1.0
    edited = pa.Table.from_pandas(frame, preserve_index=False)
    pq.write_table(edited.replace_schema_metadata(table.schema.metadata), workdir / path)
    with pytest.raises(ProvenanceError, match=re.escape(f"{path}: content hash differs")):
        chain.verify(_protocol(workdir), workdir)
    done = identify(workdir, check=False)
    assert done.returncode != 0
    assert f"{path}: content hash differs" in done.stdout + done.stderr


def test_each_workflow_refuses_the_other_kind_of_profile(identify_run):
    study = subprocess.run([*SNAKEMAKE, "-n", "--cores", "1", "--config",
                            "protocol_profile=identify_ci", "protocol_dir=tests/protocol"],
                           cwd=identify_run, capture_output=True, text=True)
    assert study.returncode != 0
    assert ("profile 'identify_ci' is an identification: use make identify"
            in study.stdout + study.stderr)
    ident = subprocess.run([*SNAKEMAKE, "-n", "-s", "workflow/identify.smk", "--cores", "1",
                            "--config", "protocol_profile=ci", "protocol_dir=tests/protocol"],
                           cwd=identify_run, capture_output=True, text=True)
    assert ident.returncode != 0
    assert "profile 'ci' runs studies, not an identification" in ident.stdout + ident.stderr


def test_the_study_report_states_the_identification_it_finds(identify_run, tmp_path):
    """The study report's section (pipeline.report.sections.platform): not run, the
    verified result with its root hash, or, for a changed record, that it does not verify,
    naming the record."""
    from pipeline.report.render import markdown
    from pipeline.report.sections.platform import identification_summary

    ci = protocol.load("ci", identify_run / "tests/protocol")
    line, _ = identification_summary(ci, tmp_path)
    assert line.startswith("Platform: nominal. Identification: not run")
    verified = chain.verify(_protocol(identify_run), identify_run)
    line, blocks = identification_summary(ci, identify_run)
    text = markdown.render(blocks)
    assert f"root `{verified.root_sha256[:12]}`" in text and "profile `identify_ci`" in text
    chosen = pq.read_table(identify_run / layout.IDENTIFY_RESULT).to_pylist()[0]["chosen"]
    assert ("identified (not yet a platform" in line) == (chosen is not None)
    workdir = tmp_path / "changed"
    shutil.copytree(identify_run, workdir, symlinks=True)
    path = layout.IDENTIFY_CHECK.format(rank=1, session=2)
    table = pq.read_table(workdir / path)
    frame = table.to_pandas()
    frame.loc[0, "max_abs_wheel_speed_radps"] += 1.0
    pq.write_table(pa.Table.from_pandas(frame, preserve_index=False)
                   .replace_schema_metadata(table.schema.metadata), workdir / path)
    line, blocks = identification_summary(ci, workdir)
    assert line.endswith("its records do not verify. ([section](#identification))")
    assert f"{path}: content hash differs" in markdown.render(blocks)
