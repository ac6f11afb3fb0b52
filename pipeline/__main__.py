"""Command line of the pipeline: the commands the Snakemake rules (and `make freeze`) call.

    python -m pipeline freeze [--profile P ...] [--reason TEXT]
    python -m pipeline check   --profile P [--out results/protocol/P.check.json]
    python -m pipeline spec    --profile P --study S --condition C --session N --out F.json
    python -m pipeline runs    --profile P --study S --out results/S/runs.parquet
    python -m pipeline calibrate --profile P --study S --runs results/S/runs.parquet
                               --calmap F --outcome F --baseline F
    python -m pipeline gatetable --profile P --study S --runs results/S/runs.parquet
                               --out results/S/gate.parquet
    python -m pipeline effects --profile P --study S --runs results/S/runs.parquet
                               --out results/S/effects.parquet
    python -m pipeline cross-effects --profile P --family F
                               --runs results/S1/runs.parquet results/S2/runs.parquet ...
                               --out results/cross_study/F/effects.parquet
    python -m pipeline decisions --profile P --study S --runs results/S/runs.parquet
                               --out results/S/decisions.parquet
    python -m pipeline boundary --profile P --study S --runs results/S/runs.parquet
                               --out results/S/boundary.parquet
    python -m pipeline perturbation --profile P --study S
                               --out results/S/perturbation.parquet
    python -m pipeline branch-fidelity --profile P --study S
                               --out results/S/branch_fidelity.parquet
    python -m pipeline replay  --profile P --study S --condition C --session N --pair P
                               --spec F.json --runs results/S/runs.parquet --out F.png
    python -m pipeline report  --profile P --out results/report

Every command except ``freeze`` loads the profile, validates it and refuses to run
unless its hash equals the one frozen in protocol/prereg.lock. A violation prints
``error: <file>: field '<path>': <rule>: <detail>`` and exits with status 2.
"""

import argparse
import json
import sys
from pathlib import Path

import pyarrow.parquet as pq

import provenance
from pipeline import boundary, calibration, layout, protocol, replays, tables
from pipeline.audits import branch_fidelity, perturbation
from pipeline.boundary import stage2
from pipeline.calibration import gatetable
from pipeline.protocol import design, freeze
from pipeline.protocol.errors import ProtocolError
from pipeline.sessions import embedding, expand


def _frozen(args) -> protocol.Protocol:
    """The validated profile, refused unless frozen and design-checked."""
    proto = protocol.load(args.profile, args.protocol_dir, stage2_lock=args.stage2_lock)
    freeze.verify(proto)
    design.check(proto)
    return proto


def _write_json(path: Path, value) -> None:
    """Atomically write ``value`` as indented, key-sorted JSON."""
    text = json.dumps(value, indent=2, sort_keys=True) + "\n"
    provenance.atomic_write_bytes(Path(path), text.encode("utf-8"))


def cmd_freeze(args) -> None:
    """Validate and freeze profiles into protocol/prereg.lock."""
    entries = freeze.freeze(args.protocol_dir, args.profile or None, args.reason)
    for entry in entries:
        kind = "preregistered" if entry["previous_sha256"] is None else "DEVIATION re-frozen"
        print(f"{entry['profile']}: {kind} {entry['protocol_sha256']} "
              f"({freeze.describe_changes(entry['changed'])})")
    if not entries:
        print("protocol unchanged; lock not rewritten")


def cmd_check(args) -> None:
    """Validate the profile, check lock and design; refresh the stamp if --out is given."""
    proto = _frozen(args)
    if args.out:
        freeze.refresh_stamp(proto, args.out)
    print(f"{proto.profile}: valid and frozen, protocol_sha256 {proto.sha256}")


def _upstream(prov: dict) -> dict:
    """Provenance items an output inherits from its input table: the session seeds and,
    for a selector study, the calibration tables' hashes."""
    keys = ("session_seeds", "calibration")
    return {k: prov[k] for k in keys if k in prov}


def cmd_spec(args) -> None:
    """Write the session spec JSON of one (study, condition, session)."""
    proto = _frozen(args)
    extra, tables_rows = {}, None
    if args.study in proto.calibrated_studies:
        tables_rows, extra["calibration"] = embedding.load(proto, args.study)
    prov = provenance.make(proto, **extra)
    _write_json(args.out, expand.session_spec(proto, args.study, args.condition, args.session,
                                              prov, tables_rows))


def cmd_runs(args) -> None:
    """Assemble the run table of a study (records, endpoints, gate flags)."""
    proto = _frozen(args)
    frame, extra = tables.run_table(proto, args.study)
    recorded = extra.pop("calibration")
    if args.study in proto.calibrated_studies:
        extra["calibration"] = embedding.check_sessions(proto, args.study, recorded)
    provenance.write_table(frame, args.out, provenance.make(
        proto, study=args.study, **extra, **tables.located_provenance(proto, args.study)))


def cmd_calibrate(args) -> None:
    """Build the calibration tables (calmap, outcome, baseline) of a calibration study."""
    proto = _frozen(args)
    if args.study not in proto.calibration_studies:
        raise ProtocolError(proto.path(f"studies/{args.study}.yaml"), "calibration",
                            "not a calibration study", f"'{args.study}'")
    prov = tables.check_same_protocol(Path(args.runs), proto)
    runs, excluded = calibration.calibration_runs(proto, args.study,
                                                  pq.read_table(args.runs).to_pandas())
    for table in calibration.TABLES:
        frame = calibration.build(proto, args.study, runs, table)
        provenance.write_table(frame, getattr(args, table), provenance.make(
            proto, study=args.study, **_upstream(prov), table=table,
            table_sha256=calibration.digest(frame), runs_used=len(runs),
            runs_excluded_timebase=excluded,
            **proto.studies[args.study].calibration.as_record()))


def cmd_gatetable(args) -> None:
    """Build gate.parquet, the DART speed gate's table, of a calibration study with a
    ``calibration.gate_rule`` (``pipeline.gatetable``)."""
    proto = _frozen(args)
    if args.study not in proto.gate_studies:
        raise ProtocolError(proto.path(f"studies/{args.study}.yaml"), "calibration.gate_rule",
                            "no gate rule", f"'{args.study}' is not a calibration study with "
                            "a gate_rule block")
    prov = tables.check_same_protocol(Path(args.runs), proto)
    runs, excluded = calibration.calibration_runs(proto, args.study,
                                                  pq.read_table(args.runs).to_pandas())
    block = proto.studies[args.study].calibration.gate_rule
    frame = gatetable.build(runs, gatetable.GateRule.from_protocol(block))
    provenance.write_table(frame, args.out, provenance.make(
        proto, study=args.study, **_upstream(prov), table=gatetable.TABLE,
        table_sha256=calibration.digest(frame), runs_used=len(runs),
        runs_excluded_timebase=excluded, gate_rule=block,
        profile_classes=proto.studies[args.study].calibration.profile_classes))


def cmd_effects(args) -> None:
    """Compute the effects table of a study from its run table."""
    proto = _frozen(args)
    prov = tables.check_same_protocol(Path(args.runs), proto)
    runs = pq.read_table(args.runs).to_pandas()
    effects = tables.effects_table(proto, args.study, runs)
    provenance.write_table(effects, args.out, provenance.make(
        proto, study=args.study, **_upstream(prov),
        **tables.located_provenance(proto, args.study),
        bootstrap=proto.analysis["bootstrap"], alpha=proto.analysis["alpha"]))


def cmd_cross_effects(args) -> None:
    """Compute the effects table of a cross-study family from the run tables of its
    studies (each named by its provenance ``study``, one per study of the family)."""
    proto = _frozen(args)
    file = proto.path(f"claims/{args.family}.yaml")
    if args.family not in proto.cross_study_families:
        raise ProtocolError(file, "studies", "not a cross-study family",
                            f"'{args.family}' is not a cross-study family of profile "
                            f"'{proto.profile}'")
    studies = proto.families[args.family].studies
    runs, seeds, calibrations = {}, {}, {}
    for path in map(Path, args.runs):
        prov = tables.check_same_protocol(path, proto)
        study = prov.get("study")
        if study not in studies or study in runs:
            raise ProtocolError(str(path), "dart_s.provenance.study",
                                "not one run table per study of the family",
                                f"study {study!r}; family '{args.family}' needs one run "
                                f"table of each of {', '.join(studies)}")
        runs[study] = pq.read_table(path).to_pandas()
        seeds |= {f"{study}/{key}": seed for key, seed in prov["session_seeds"].items()}
        if "calibration" in prov:
            calibrations[study] = prov["calibration"]
    missing = [s for s in studies if s not in runs]
    if missing:
        raise ProtocolError(file, "studies", "run table missing",
                            f"no --runs table of {', '.join(missing)}")
    effects = tables.cross_study_effects_table(proto, args.family, runs)
    extra = {"calibration": calibrations} if calibrations else {}
    provenance.write_table(effects, args.out, provenance.make(
        proto, family=args.family, studies=list(studies), session_seeds=seeds, **extra,
        bootstrap=proto.analysis["bootstrap"], alpha=proto.analysis["alpha"]))


def cmd_decisions(args) -> None:
    """Write decisions.parquet of a selector study: one row per selector request."""
    from sim.records import decision_table  # deferred: sim loads PyBullet; only this command

    proto = _frozen(args)
    if args.study not in proto.selector_studies:
        raise ProtocolError(proto.path(f"studies/{args.study}.yaml"), "calibrated_by",
                            "not a selector study", f"'{args.study}' has no selector arm")
    prov = tables.check_same_protocol(Path(args.runs), proto)
    frame = decision_table(pq.read_table(args.runs).to_pandas())
    provenance.write_table(frame, args.out, provenance.make(proto, study=args.study,
                                                            **_upstream(prov)))


def cmd_boundary(args) -> None:
    """Stage 1 of boundary location: scan summary, preregistered selection, stage-2 lock."""
    proto = _frozen(args)
    if args.study not in proto.boundary_studies:
        raise ProtocolError(proto.path(f"studies/{args.study}.yaml"), "boundary",
                            "not a boundary study", f"'{args.study}' has no boundary block")
    block = proto.studies[args.study].boundary
    prov = tables.check_same_protocol(Path(args.runs), proto)
    runs = pq.read_table(args.runs).to_pandas()
    selection = boundary.select(proto, args.study, runs)
    table = selection.table.copy()
    chosen = selection.chosen["condition"] if selection.found else None
    table["chosen"] = table["condition"] == chosen
    stage1_sha256 = stage2.records_sha256({args.study: runs})
    stage2.lock_selection(args.stage2_lock, f"{proto.profile}/{args.study}", proto.sha256,
                          stage1_sha256, selection)
    provenance.write_table(table, args.out, provenance.make(
        proto, study=args.study, **_upstream(prov), stage1_sha256=stage1_sha256,
        baseline_arm=block.baseline_arm, treatment_arm=block.treatment_arm,
        endpoint=block.endpoint, selection=json.loads(
            json.dumps(selection.as_record(), default=stage2.json_safe))))
    print(selection.reason)


def cmd_perturbation(args) -> None:
    """Write perturbation.parquet of a calibration study: the selector perturbation audit,
    one row per (calibration point, angle error, speed error) query."""
    proto = _frozen(args)
    if args.study not in proto.perturbation_studies:
        raise ProtocolError(proto.path(f"studies/{args.study}.yaml"),
                            "calibration.perturbation_audit", "no perturbation audit",
                            f"'{args.study}' is not a calibration study with an audit block")
    rows, entry = embedding.load_tables(proto, args.study)
    block = perturbation.audit_block(proto, args.study)
    grid = perturbation.ErrorGrid.from_protocol(block)
    frame = perturbation.audit(perturbation.audit_points(proto, args.study, rows), grid)
    provenance.write_table(frame, args.out, provenance.make(
        proto, study=args.study, calibration=entry, perturbation_audit=block))


def cmd_branch_fidelity(args) -> None:
    """Write branch_fidelity.parquet of a calibration study: the selector branch-fidelity
    audit, one row per query of the suite (expected against observed branch)."""
    proto = _frozen(args)
    if args.study not in proto.branch_fidelity_studies:
        raise ProtocolError(proto.path(f"studies/{args.study}.yaml"),
                            f"calibration.{branch_fidelity.KEY}", "no branch-fidelity audit",
                            f"'{args.study}' is not a calibration study with an audit block")
    rows, entry = embedding.load_tables(proto, args.study)
    block = perturbation.audit_block(proto, args.study, branch_fidelity.KEY)
    points = perturbation.audit_points(proto, args.study, rows, branch_fidelity.KEY)
    frame = branch_fidelity.audit(branch_fidelity.suite(points, block["boundary_inset"]))
    provenance.write_table(frame, args.out, provenance.make(
        proto, study=args.study, calibration=entry, branch_fidelity=block,
        outcome_eligible=branch_fidelity.eligible_rows(rows["outcome"])))


def cmd_replay(args) -> None:
    """Re-simulate one replay of the profile, verify it against the record, draw it."""
    proto = _frozen(args)
    entry = replays.find(proto, args.study, args.condition, args.session, args.pair)
    replays.render(proto, entry, Path(args.spec), Path(args.runs), args.out)


def cmd_report(args) -> None:
    """Write the report directory of the profile (report.md, report.html, tables, figures)."""
    from pipeline.report.build import build  # matplotlib: only the report pays the import

    build(_frozen(args), args.out)


def parser() -> argparse.ArgumentParser:
    top = argparse.ArgumentParser(prog="python -m pipeline", description=__doc__,
                                  formatter_class=argparse.RawDescriptionHelpFormatter)
    top.add_argument("--protocol-dir", type=Path, default=protocol.PROTOCOL_DIR,
                     help="the protocol directory (profiles/, studies/, claims/, prereg.lock)")
    top.add_argument("--stage2-lock", type=Path, default=Path(layout.STAGE2_LOCK),
                     help="the stage-2 lock of boundary location (default: %(default)s)")
    sub = top.add_subparsers(dest="command", required=True)
    p = sub.add_parser("freeze", help="validate and freeze profiles into prereg.lock")
    p.add_argument("--profile", action="append", help="profile to freeze (default: all)")
    p.add_argument("--reason", default="", help="why (recorded; required in spirit for "
                                                "a re-freeze, which is a deviation)")
    p.set_defaults(func=cmd_freeze)
    commands = (("check", cmd_check, ()),
                ("spec", cmd_spec, ("study", "condition", "session")),
                ("runs", cmd_runs, ("study",)),
                ("calibrate", cmd_calibrate, ("study", "runs", *calibration.TABLES)),
                ("gatetable", cmd_gatetable, ("study", "runs")),
                ("effects", cmd_effects, ("study", "runs")),
                ("cross-effects", cmd_cross_effects, ("family",)),
                ("decisions", cmd_decisions, ("study", "runs")),
                ("boundary", cmd_boundary, ("study", "runs")),
                ("perturbation", cmd_perturbation, ("study",)),
                ("branch-fidelity", cmd_branch_fidelity, ("study",)),
                ("replay", cmd_replay, ("study", "condition", "session", "pair", "spec",
                                        "runs")),
                ("report", cmd_report, ()))
    for name, func, extra in commands:
        p = sub.add_parser(name, help=(func.__doc__ or name))
        p.add_argument("--profile", required=True)
        if name != "calibrate":
            p.add_argument("--out", type=Path, required=name != "check")
        for arg in extra:
            p.add_argument(f"--{arg}", required=True,
                           type=int if arg in ("session", "pair") else str)
        if name == "cross-effects":
            p.add_argument("--runs", required=True, nargs="+",
                           help="the run table of every study of the family")
        p.set_defaults(func=func)
    return top


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    try:
        args.func(args)
    except ProtocolError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
