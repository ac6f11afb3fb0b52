"""The Snakemake workflow end to end on the ci protocol, through the CLI in a temp dir."""

import json
import os
import re
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest

from pipeline import boundary, calibration, layout
from pipeline import replays as replays_mod
from pipeline.boundary import stage2
from pipeline.calibration import gatetable
from pipeline.protocol import located
from pipeline.protocol.points import scan_points
from provenance import read_provenance, write_table
from provenance.digest import result_fingerprints
from sim.control.latch import selector_columns
from sim.control.selector import audit_columns

from .conftest import (
    CI,
    CI_PROTOCOL,
    REPO,
    SNAKEMAKE,
    ci_protocol,
    commit_all,
    make_workdir,
    mtimes,
    parquet_files,
    read_tables,
    snakemake,
)


def _ci_hash(workdir):
    lock = json.loads((workdir / CI_PROTOCOL / "prereg.lock").read_text())
    return lock["profiles"]["ci"]["protocol_sha256"]


def _protocol(workdir):
    return ci_protocol(workdir)


def _sessions(workdir):
    """(study, condition, session) of every session of the ci profile."""
    return [(study_id, c, s) for study_id, study in _protocol(workdir).studies.items()
            for c, s in layout.sessions_of(study)]


def _session_files(study, condition, session):
    keys = {"study": study, "condition": condition, "session": session}
    return [layout.SESSION_RUNS.format(**keys), layout.SESSION_TRACE.format(**keys)]


REFERENCE_RECORDS = Path(__file__).parent / "reference" / "ci_records.json"


def test_ci_records_equal_the_reference(ci_run):
    """Every record of the ci run (Parquet data and session specs, not their provenance)
    equals the reference made by reference/make_ci_records.py: code changes that are not
    meant to move a record leave every one bit-identical."""
    reference = json.loads(REFERENCE_RECORDS.read_text(encoding="utf-8"))
    ours = result_fingerprints(ci_run / "results")
    assert sorted(ours) == sorted(reference)
    changed = sorted(k for k in reference if ours[k] != reference[k])
    assert not changed, f"records differ from the reference: {changed}"


def test_a_run_leaves_the_checkout_clean(ci_run):
    """Nothing a run writes lands in a tracked path (the stage-2 lock is in results/), so a
    fresh clone stays clean and the provenance says so."""
    status = subprocess.run(["git", "-C", str(ci_run), "status", "--porcelain",
                             "--untracked-files=normal"], capture_output=True, text=True,
                            check=True)
    assert status.stdout == ""
    assert (ci_run / layout.STAGE2_LOCK).is_file()
    for path in parquet_files(ci_run):
        assert read_provenance(ci_run / path)["code_version"]["git_dirty"] is False, path


def test_outputs_exist_and_carry_the_frozen_hash(ci_run):
    sha = _ci_hash(ci_run)
    studies = _protocol(ci_run).studies
    expected = {p for key in _sessions(ci_run) for p in _session_files(*key)}
    expected |= {template.format(study=s) for s in studies
                 for template in (layout.STUDY_RUNS, layout.STUDY_EFFECTS)}
    expected |= {layout.CALIBRATION_TABLE.format(study="ci_calibration", table=t)
                 for t in (*calibration.TABLES, gatetable.TABLE)}
    expected |= {layout.STUDY_DECISIONS.format(study=s) for s in ("ci_selector", "ci_gate")}
    expected |= {layout.STUDY_PERTURBATION.format(study="ci_calibration"),
                 layout.STUDY_BRANCH_FIDELITY.format(study="ci_calibration")}
    expected |= {layout.STUDY_BOUNDARY.format(study=s)
                 for s in _protocol(ci_run).boundary_studies}
    expected |= {layout.FAMILY_EFFECTS.format(family="ci_cross_study")}
    assert {str(p) for p in parquet_files(ci_run)} == expected
    for path in parquet_files(ci_run):
        prov = read_provenance(ci_run / path)
        assert prov["protocol_sha256"] == sha, path
        assert {"code_version", "packages", "protocol_profile"} <= set(prov), path
    for study_id, study in studies.items():
        runs = pq.read_table(ci_run / layout.STUDY_RUNS.format(study=study_id)).to_pandas()
        assert len(runs) == (len(study.conditions) * study.sessions
                             * study.pairs_per_session * len(study.arms))
        assert {"liftoff", "post_touchdown_ok", "timebase_ok", "gate_timebase_ok", "order",
                "nuisance_friction_scale"} <= set(runs.columns)
    jump = pq.read_table(ci_run / layout.STUDY_RUNS.format(study="ci_jump")).to_pandas()
    assert jump["liftoff"].all() and jump["timebase_ok"].all()
    landing = jump["arm"] == "preset_land"       # the landing command fires at the apex
    assert landing.any()
    assert (jump.loc[landing, "landing_cmd_t_s"] == jump.loc[landing, "apex_t_s"]).all()
    assert jump.loc[~landing, "landing_cmd_t_s"].isna().all()
    effects = pq.read_table(ci_run / layout.STUDY_EFFECTS.format(study="ci_jump")).to_pandas()
    assert list(effects["id"]) == ["ci_takeoff_pitch_preset_vs_natural",
                                   "ci_first_contact_ok_preset_vs_natural",
                                   "ci_peak_decel_land_vs_preset"]
    report = (ci_run / layout.REPORT).read_text()
    assert sha in report and "ci_takeoff_pitch_preset_vs_natural" in report


def test_cross_study_effects_combine_the_run_tables_of_both_studies(ci_run):
    """ci_cross_study's row: its ci_jump term is the per-study takeoff-pitch row of ci_jump
    (same arms, condition and endpoint), its tuples are ci_ladder's session effects at
    8 m/s minus ci_jump's, and it records both studies' session seeds."""
    path = ci_run / layout.FAMILY_EFFECTS.format(family="ci_cross_study")
    (row,) = pq.read_table(path).to_pandas().to_dict("records")
    jump = pq.read_table(ci_run / layout.STUDY_EFFECTS.format(study="ci_jump")).to_pandas()
    jump = jump.set_index("id").loc["ci_takeoff_pitch_preset_vs_natural"]
    assert list(row["term_studies"]) == ["ci_ladder", "ci_jump"]
    assert row["condition_effects"][1] == pytest.approx(jump["effect"], abs=1e-12)
    ladder = pq.read_table(ci_run / layout.STUDY_RUNS.format(study="ci_ladder")).to_pandas()
    ladder = ladder[ladder["condition"] == "a20_r1_v8"].pivot_table(
        index="session", columns="arm", values="takeoff_pitch_rad")
    by_session = (ladder["preset"] - ladder["natural"]).to_numpy()
    assert list(row["session_effects"]) == pytest.approx(
        list(by_session - np.array(jump["session_effects"])), abs=1e-12)
    assert row["effect"] == pytest.approx(by_session.mean() - jump["effect"], abs=1e-12)
    prov = read_provenance(path)
    assert prov["studies"] == ["ci_ladder", "ci_jump"]
    assert {k.split("/")[0] for k in prov["session_seeds"]} == {"ci_ladder", "ci_jump"}


def test_boundary_scan_has_one_row_per_grid_point_and_is_locked(ci_run):
    proto = _protocol(ci_run)
    path = ci_run / layout.STUDY_BOUNDARY.format(study="ci_boundary")
    table = pq.read_table(path).to_pandas()
    points = scan_points(proto, "ci_boundary")
    assert sorted(table["condition"]) == sorted(points)
    assert {(r.angle_deg, r.speed_mps) for r in table.itertuples()} == set(points.values())
    assert list(table.columns) == [*boundary.SUMMARY_COLUMNS, "chosen"]
    assert (table["n_a"] == 2).all() and (table["n_b"] == 2).all()
    prov = read_provenance(path)
    selection = prov["selection"]
    assert table["chosen"].sum() == (selection["chosen"] is not None)
    if selection["chosen"] is None:
        assert selection["reason"].startswith(boundary.NO_BOUNDARY)
    runs = pq.read_table(ci_run / layout.STUDY_RUNS.format(study="ci_boundary")).to_pandas()
    lock = json.loads((ci_run / layout.STAGE2_LOCK).read_text())
    entry = lock["selections"]["ci/ci_boundary"]
    assert entry["stage1_sha256"] == prov["stage1_sha256"] == stage2.records_sha256(
        {"ci_boundary": runs})
    assert entry["protocol_sha256"] == _ci_hash(ci_run)
    assert (entry["chosen"], entry["reason"]) == (selection["chosen"], selection["reason"])
    assert not (REPO / "protocol" / "stage2.lock").exists(), "stage-2 lock in the protocol"


def test_changed_stage1_record_is_refused_by_the_stage2_lock(ci_run, tmp_path):
    workdir = make_workdir(tmp_path / "relocated")
    shutil.copytree(ci_run / "results", workdir / "results")
    runs_path = workdir / layout.STUDY_RUNS.format(study="ci_boundary")
    command = [sys.executable, "-m", "pipeline", "--protocol-dir", CI_PROTOCOL, "boundary",
               "--profile", "ci",
               "--study", "ci_boundary", "--runs", str(runs_path), "--out",
               str(tmp_path / "boundary.parquet")]
    same = subprocess.run(command, cwd=workdir, capture_output=True, text=True)
    assert same.returncode == 0, same.stderr   # same records: the lock entry stands
    frame = pq.read_table(runs_path).to_pandas()
    frame.loc[0, "post_touchdown_ok"] = not frame.loc[0, "post_touchdown_ok"]
    write_table(frame, runs_path, read_provenance(runs_path))
    lock_before = (workdir / layout.STAGE2_LOCK).read_text()
    done = subprocess.run(command, cwd=workdir, capture_output=True, text=True)
    assert done.returncode == 2
    assert "field 'selections.ci/ci_boundary.stage1_sha256'" in done.stderr
    assert "stage-1 result changed after the stage-2 lock" in done.stderr
    assert (workdir / layout.STAGE2_LOCK).read_text() == lock_before


def test_ladder_stage1_holds_the_per_speed_session_equal_effect(ci_run):
    path = ci_run / layout.STUDY_BOUNDARY.format(study="ci_ladder")
    table = pq.read_table(path).to_pandas()
    assert list(table.columns) == [*boundary.LADDER_COLUMNS, "chosen"]
    runs = pq.read_table(ci_run / layout.STUDY_RUNS.format(study="ci_ladder")).to_pandas()
    wide = runs.pivot_table(index=["condition", "session", "pair"], columns="arm",
                            values="first_contact_pitch_rad")
    by_session = (wide["preset"] - wide["natural"]).groupby(["condition", "session"]).mean()
    expected = by_session.groupby("condition").mean()
    assert dict(zip(table["condition"], table["effect"], strict=True)) == pytest.approx(
        expected.to_dict())
    selection = read_provenance(path)["selection"]
    negative = table[table["effect"] < 0]
    if negative.empty:
        assert selection["chosen"] is None and selection["reason"] == boundary.NO_VALLEY
    else:
        assert selection["chosen"]["condition"] == negative.sort_values("effect")[
            "condition"].iloc[0]
    assert table["chosen"].sum() == (selection["chosen"] is not None)


def test_stage2_runs_exactly_the_located_conditions_the_lock_resolved(ci_run):
    proto = _protocol(ci_run)
    states = located.of_study(proto.located, "ci_stage2")
    assert set(states) == {"located_gap", "located_valley"}
    assert all(s.status != located.PENDING for s in states.values())
    lock = json.loads((ci_run / layout.STAGE2_LOCK).read_text())["selections"]
    runs = pq.read_table(ci_run / layout.STUDY_RUNS.format(study="ci_stage2")).to_pandas()
    sessions = {p.name for p in (ci_run / "results" / "sessions" / "study=ci_stage2").iterdir()}
    resolved = {c for c, s in states.items() if s.status == located.RESOLVED}
    assert sessions == {f"condition={c}" for c in {"a20_r1_v8", *resolved}}
    assert set(runs["condition"]) == {"a20_r1_v8", *resolved}
    for condition, state in states.items():
        chosen = lock[f"ci/{state.source}"]["chosen"]
        assert (state.status == located.RESOLVED) == (chosen is not None)
        if chosen is not None:
            assert set(runs.loc[runs["condition"] == condition, "entry_speed_target_mps"]) \
                == {chosen["speed_mps"]}
    prov = read_provenance(ci_run / layout.STUDY_RUNS.format(study="ci_stage2"))
    assert prov["located"] == {c: s.as_record() for c, s in states.items()}
    effects = pq.read_table(ci_run / layout.STUDY_EFFECTS.format(study="ci_stage2")).to_pandas()
    assert list(effects["id"]) == [c.id for c in proto.families["ci_stage2"].contrasts]
    for row in effects.itertuples():
        state = states.get(row.condition)
        not_run = state is not None and state.status == located.NO_POINT
        assert row.note.startswith("not run: ") == not_run
        assert (row.n_pairs == 0) == not_run


def test_a_stage1_result_without_its_lock_entry_is_refused(ci_run, tmp_path):
    workdir = make_workdir(tmp_path / "unlocked")
    shutil.copytree(ci_run / "results", workdir / "results")
    (workdir / layout.STAGE2_LOCK).unlink()
    done = snakemake(workdir, "--dry-run", check=False)
    assert done.returncode != 0
    assert "results/stage2.lock has no entry 'ci/ci_boundary'" in done.stderr + done.stdout
    assert "delete it to redo the selection and lock" in done.stderr + done.stdout


def _selector_outputs(workdir, study_id="ci_selector"):
    """Every output of a ci selector study: specs, session files, study tables."""
    study = _protocol(workdir).studies[study_id]
    paths = [p for template in (layout.SESSION_SPEC, layout.SESSION_RUNS, layout.SESSION_TRACE)
             for p in layout.session_paths(template, study_id, study)]
    return paths + [t.format(study=study_id) for t in
                    (layout.STUDY_RUNS, layout.STUDY_EFFECTS, layout.STUDY_DECISIONS)]


def test_calibration_tables_are_built_and_their_hashes_reach_every_selector_output(ci_run):
    hashes = {}
    for table in calibration.TABLES:
        path = ci_run / layout.CALIBRATION_TABLE.format(study="ci_calibration", table=table)
        frame = pq.read_table(path).to_pandas()
        prov = read_provenance(path)
        assert len(frame) > 0 and prov["table"] == table
        assert prov["table_sha256"] == calibration.digest(frame)
        assert prov["runs_used"] == 12 and prov["runs_excluded_timebase"] == 0
        hashes[table] = prov["table_sha256"]
    expected = {"study": "ci_calibration", "sha256": hashes}
    for path in _selector_outputs(ci_run):
        if path.endswith(".json"):
            spec = json.loads((ci_run / path).read_text())
            assert spec["provenance"]["calibration"] == expected, path
            selector = [r["controller"]["params"]["selector"] for r in spec["runs"]
                        if r["controller"]["action"] == "selector"]
            assert selector and selector[0]["calmap"] == calibration.records(
                pq.read_table(ci_run / layout.CALIBRATION_TABLE.format(
                    study="ci_calibration", table="calmap")).to_pandas())
        else:
            assert read_provenance(ci_run / path)["calibration"] == expected, path
    for template in (layout.STUDY_PERTURBATION, layout.STUDY_BRANCH_FIDELITY):
        audit = ci_run / template.format(study="ci_calibration")
        assert read_provenance(audit)["calibration"] == expected
    jump = read_provenance(ci_run / layout.STUDY_RUNS.format(study="ci_jump"))
    assert "calibration" not in jump
    # the speed gate's table: built from the DART arm, its hash and rows in ci_gate
    path = ci_run / layout.CALIBRATION_TABLE.format(study="ci_calibration",
                                                    table=gatetable.TABLE)
    gate, prov = pq.read_table(path).to_pandas(), read_provenance(path)
    assert prov["table_sha256"] == calibration.digest(gate)
    assert list(gate["entry_speed_mps"]) == [7.5, 8.5] and set(gate["n_dart"]) == {2}
    gated = {**expected, "sha256": {**hashes, gatetable.TABLE: prov["table_sha256"]}}
    for out in _selector_outputs(ci_run, "ci_gate"):
        if out.endswith(".json"):
            spec = json.loads((ci_run / out).read_text())
            assert spec["provenance"]["calibration"] == gated, out
            assert {str(r["controller"]["params"]["gate_table"]) for r in spec["runs"]} == \
                {str(gatetable.gate_rows(calibration.records(gate), "ci_tabletop_r1", 20.0))}
        else:
            assert read_provenance(ci_run / out)["calibration"] == gated, out


def test_decisions_have_one_row_per_selector_request(ci_run):
    runs = pq.read_table(ci_run / layout.STUDY_RUNS.format(study="ci_selector")).to_pandas()
    decisions = pq.read_table(
        ci_run / layout.STUDY_DECISIONS.format(study="ci_selector")).to_pandas()
    requested = runs.loc[runs["controller_action"] == "selector", "run_id"]
    assert len(requested) == 2 and list(decisions["run_id"]) == list(requested)
    candidates = tuple(_protocol(ci_run).controllers["dart_s"].params["selector"].get(
        "candidates", ["static", "timed"]))
    assert list(decisions.columns) == ["run_id", *selector_columns(candidates),
                                       *audit_columns("realized")]
    assert set(decisions["variant"]) == {"joint"}
    assert decisions["baseline_reason"].eq("ok").all()
    assert decisions["realized_theta0_rad"].notna().all()


def test_changed_calibration_table_reruns_only_the_selector_study_and_audit(ci_run, tmp_path):
    workdir = make_workdir(tmp_path / "recalibrated")
    shutil.copytree(ci_run / "results", workdir / "results")
    path = workdir / layout.CALIBRATION_TABLE.format(study="ci_calibration", table="calmap")
    frame = pq.read_table(path).to_pandas()
    frame["d_theta0_rad"] += 0.01
    write_table(frame, path, read_provenance(path))
    before = mtimes(workdir)
    snakemake(workdir)
    after = mtimes(workdir)
    changed = {p for p in before if after[p] != before[p]}
    # the report (downstream of every study) is rewritten as a whole
    assert Path(layout.REPORT) in changed
    replays = [replays_mod.path_of(e) for e in replays_mod.entries(_protocol(workdir))
               if e.study == "ci_selector"]
    assert replays
    # and the calibration's perturbation and branch-fidelity audits, query stages over its
    # tables; ci_gate's DART-S arm embeds the calmap too (its gate table is built from the
    # runs, unchanged)
    audits = [t.format(study="ci_calibration")
              for t in (layout.STUDY_PERTURBATION, layout.STUDY_BRANCH_FIDELITY)]
    assert {p for p in changed if not p.is_relative_to(layout.REPORT_DIR)} == \
        {Path(p) for p in [*_selector_outputs(workdir), *_selector_outputs(workdir, "ci_gate"),
                           *replays, *audits]}
    spec = json.loads((workdir / _selector_outputs(workdir)[0]).read_text())
    assert spec["provenance"]["calibration"]["sha256"]["calmap"] == calibration.digest(frame)


def test_traces_form_a_hive_partitioned_dataset(ci_run):
    import pyarrow.dataset as ds

    dataset = ds.dataset(ci_run / "results" / "traces", format="parquet", partitioning="hive")
    frame = dataset.to_table(columns=["run_id", "study", "condition", "session"]).to_pandas()
    assert set(frame["study"]) == set(_protocol(ci_run).studies)
    assert (frame["run_id"].str.split("/").str[0] == frame["study"]).all()
    assert frame.groupby("run_id")["session"].nunique().max() == 1


def test_second_run_does_nothing_but_verify(ci_run):
    """Up to date: the only job is rule all's verification, which rewrites nothing."""
    before = mtimes(ci_run)
    dry = snakemake(ci_run, "-n")
    assert re.search(r"^all\s+1$", dry.stdout, re.M) and re.search(r"^total\s+1$", dry.stdout,
                                                                  re.M), dry.stdout
    done = snakemake(ci_run)
    assert "result set verified: " in done.stdout
    assert mtimes(ci_run) == before


def test_removed_session_is_redone_alone(ci_run):
    tables = read_tables(ci_run)
    key = _sessions(ci_run)[0]
    # the session job writes its spec, records and trace together
    removed = [*_session_files(*key), layout.SESSION_SPEC.format(
        study=key[0], condition=key[1], session=key[2])]
    for path in [*removed, layout.STUDY_RUNS.format(study=key[0]),
                 layout.STUDY_EFFECTS.format(study=key[0]), layout.REPORT]:
        (ci_run / path).unlink()
    # the report (downstream of every session) is rewritten as a whole
    before = {p: t for p, t in mtimes(ci_run).items()
              if not p.is_relative_to(layout.REPORT_DIR)}
    assert any("session=2" in str(p) for p in before)
    snakemake(ci_run)
    after = mtimes(ci_run)
    assert {p for p in before if after[p] != before[p]} == set()
    assert all(Path(p) in after for p in removed)
    assert read_tables(ci_run) == tables


def test_a_session_run_alone_writes_the_records_it_writes_after_others(ci_run, tmp_path):
    """One session's job, the only job of a fresh checkout (its spec, records and trace as
    the targets), writes the same bytes as the same job did in the full run, after other
    sessions: each session job is a fresh process with its own physics server."""
    workdir = make_workdir(tmp_path / "alone")
    commit_all(workdir)
    keys = {"study": "ci_jump", "condition": "a20_r1_v8", "session": 2}
    targets = [template.format(**keys) for template in
               (layout.SESSION_SPEC, layout.SESSION_RUNS, layout.SESSION_TRACE)]
    done = subprocess.run([*SNAKEMAKE, *targets, *CI], cwd=workdir, capture_output=True,
                          text=True, timeout=600)   # targets first: --config takes the rest
    assert done.returncode == 0, done.stdout + done.stderr
    assert sorted(p.relative_to(workdir).as_posix()
                  for p in (workdir / "results").rglob("*.parquet")) == sorted(targets[1:])
    for target in targets:
        assert (workdir / target).read_bytes() == (ci_run / target).read_bytes(), target


def test_two_clean_runs_give_identical_tables(ci_run, tmp_path):
    other = make_workdir(tmp_path / "second")
    commit_all(other)
    snakemake(other)
    first, second = read_tables(ci_run), read_tables(other)
    assert first.keys() == second.keys()
    for path, table in first.items():
        assert table.equals(second[path], check_metadata=True), path


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGKILL], ids=["interrupt", "kill"])
def test_killed_run_resumes_with_only_unfinished_sessions(ci_run, tmp_path, sig):
    """Ctrl-C, or a hard kill followed by `--unlock`: only unfinished sessions rerun."""
    workdir = make_workdir(tmp_path / "killed")
    records = [workdir / _session_files(*key)[0] for key in _sessions(workdir)]
    process = subprocess.Popen([*SNAKEMAKE, *CI[:2], "--cores", "1", *CI[4:]], cwd=workdir,
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                               start_new_session=True)
    for line in process.stderr:  # kill right after Snakemake registers the first session
        if line.startswith("Finished jobid") and "(Rule: session)" in line:
            break
    os.killpg(process.pid, sig)
    process.communicate(timeout=120)
    finished = {p: p.stat().st_mtime_ns for p in records if p.exists()}
    assert 0 < len(finished) < len(records), "the kill must fall between sessions"
    assert not (workdir / layout.REPORT).exists()
    if sig == signal.SIGKILL:
        snakemake(workdir, "--unlock")
    snakemake(workdir)
    assert {p: p.stat().st_mtime_ns for p in finished} == finished
    assert all(p.exists() for p in records)
    assert read_tables(workdir) == read_tables(ci_run)


def test_protocol_edited_after_freeze_is_refused(tmp_path):
    workdir = make_workdir(tmp_path / "edited")
    path = workdir / CI_PROTOCOL / "studies" / "ci_static.yaml"
    path.write_text(path.read_text().replace("timeout_s: 1.5", "timeout_s: 2.5"))
    done = snakemake(workdir, "-n", check=False)
    output = done.stdout + done.stderr
    assert done.returncode != 0
    assert "protocol differs from the frozen one" in output
    assert "modified: studies/ci_static.yaml" in output
    assert not (workdir / "results").exists()


def test_comment_only_edit_is_accepted(tmp_path):
    workdir = make_workdir(tmp_path / "comment")
    path = workdir / CI_PROTOCOL / "studies" / "ci_static.yaml"
    path.write_text("# reviewed, no change\n" + path.read_text())
    assert "protocol refused" not in snakemake(workdir, "-n").stderr


def test_lint_leaves_only_documented_lints(tmp_path):
    """The only lint left is the conda/container one (docs/pipeline.md explains why)."""
    workdir = make_workdir(tmp_path / "lint")
    done = snakemake(workdir, "--lint", check=False)
    output = done.stdout + done.stderr
    titles = set(re.findall(r"^    \* (.+?):?$", output, flags=re.MULTILINE))
    assert "Lints for rule" in output
    assert titles == {"Specify a conda environment or container for each rule."}, titles


def test_refreeze_reruns_everything_and_is_reported_as_deviation(ci_run, tmp_path):
    workdir = make_workdir(tmp_path / "refrozen")
    shutil.copytree(ci_run / "results", workdir / "results")
    path = workdir / CI_PROTOCOL / "studies" / "ci_jump.yaml"
    path.write_text(path.read_text().replace("seed: 9002", "seed: 9003"))
    subprocess.run([sys.executable, "-m", "pipeline", "--protocol-dir", CI_PROTOCOL, "freeze",
                    "--reason", "new jump seed"],
                   cwd=workdir, check=True, capture_output=True)
    refused = snakemake(workdir, "-n", check=False)
    assert refused.returncode != 0
    assert "protocol re-frozen after the stage-2 lock" in refused.stdout + refused.stderr
    (workdir / layout.STAGE2_LOCK).unlink()   # the re-freeze reruns stage 1 (a deviation)
    before = mtimes(workdir)
    snakemake(workdir)
    after = mtimes(workdir)
    assert [p for p in before if "traces" in p.parts and after[p] == before[p]] == []
    new_sha = _ci_hash(workdir)
    assert new_sha != _ci_hash(ci_run)
    for path in parquet_files(workdir):
        assert read_provenance(workdir / path)["protocol_sha256"] == new_sha
    report = (workdir / layout.REPORT).read_text()
    deviations = report.split("## Deviations")[1].split("## Design")[0]
    assert "new jump seed" in deviations and "modified: studies/ci_jump.yaml" in deviations
