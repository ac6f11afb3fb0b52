"""Command line of the pipeline: the commands the Snakemake rules (and `make freeze`) call.

    python -m pipeline freeze [--profile P ...] [--reason TEXT]
    python -m pipeline check   --profile P [--out results/protocol/P.check.json]
    python -m pipeline session --profile P --study S --condition C --session N
                               --spec F.json --runs RUNS.parquet --trace TRACE.parquet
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
    python -m pipeline verify  --profile P [--stage1 S ...]
    python -m pipeline identify-sobol  --profile P --part N --candidates F --runs F
    python -m pipeline identify-refine --profile P --round R --centre C --history F ...
                               --candidates F --runs F
    python -m pipeline identify-check  --profile P --rank K --session N --history F ...
                               --out F
    python -m pipeline identify-select --profile P --history F ... --check_runs F ...
                               --checks F --conflicts F --result F
    python -m pipeline identify-report --profile P --out results/identify

Global options: ``--protocol-dir DIR`` (default ``protocol``; the ci test profile lives in
``tests/protocol``) and ``--stage2-lock FILE`` (default ``results/stage2.lock``).

Every command except ``freeze`` loads the profile, validates it and refuses to run
unless its hash equals the one frozen in the directory's prereg.lock
(``pipeline.protocol.freeze.load_frozen``); ``session``, run once per session, verifies
it by that hash without re-validating it (the workflow validated it when it was parsed).
A violation prints ``error: <file>: field '<path>': <rule>: <detail>`` and exits with
status 2; an input record that is missing, does not parse or no longer hashes to what was
recorded prints ``error: <file>: <what> (read by rule <rule>, ...)`` and exits with status
2. This module only parses arguments: each command is one job function of its stage
package.
"""

import argparse
import importlib
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from pipeline import layout
from pipeline.protocol import PROTOCOL_DIR, freeze
from pipeline.protocol.errors import ProtocolError
from provenance import ProvenanceError

REBUILD = ("delete it and run again: the workflow rebuilds it and everything made from it "
           "(a missing record is rebuilt the same way)")
"""What a refusal of the end-of-run verification (``verify``) tells the user to do."""


REVALIDATED = ("check", "verify")
"""The commands that re-run the protocol's checks (schema, sanity, semantics, design). Every
other command is a job of the workflow, which ran them on the same files with the same code
when it was parsed: a job verifies the protocol by its frozen hash only
(``freeze.load_frozen(revalidate=False)``), 0.4 CPU s less for each of a profile's jobs."""


def stage(module: str, function: str) -> Callable[..., Any]:
    """The job function ``function`` of stage module ``module``, imported when called: each
    command imports only its own stage (a session job neither the statistics nor the
    report), which matters for the thousands of session jobs of a profile."""
    def call(*args: Any) -> Any:
        return getattr(importlib.import_module(module), function)(*args)
    return call


def cmd_freeze(args) -> None:
    """Validate and freeze profiles into the directory's prereg.lock."""
    entries = freeze.freeze(args.protocol_dir, args.profile or None, args.reason)
    for entry in entries:
        kind = "preregistered" if entry["previous_sha256"] is None else "DEVIATION re-frozen"
        print(f"{entry['profile']}: {kind} {entry['protocol_sha256']} "
              f"({freeze.describe_changes(entry['changed'])})")
    if not entries:
        print("protocol unchanged; lock not rewritten")


def cmd_check(args, proto) -> None:
    """Validate the profile, check lock and design; refresh the stamp if --out is given."""
    if args.out:
        freeze.refresh_stamp(proto, args.out)
    print(f"{proto.profile}: valid and frozen, protocol_sha256 {proto.sha256}")


def cmd_report(args, proto) -> None:
    """Write the report directory of the profile (report.md, report.html, tables, figures)."""
    stage("pipeline.report.build", "build")(proto, args.out)


def cmd_verify(args, proto) -> None:
    """Verify the whole result set as a hash chain (the end of every workflow run)."""
    print(stage("pipeline.records.verify", "check_result_set")(proto, args.stage1).summary())


def cmd_boundary(args, proto) -> None:
    """Stage 1 of boundary location: scan summary, preregistered selection, stage-2 lock."""
    print(stage("pipeline.boundary.stage1", "write_stage1")(
        proto, args.study, args.runs, args.out, args.stage2_lock).reason)


@dataclass(frozen=True)
class Command:
    """One subcommand: its job (taking the parsed arguments and the frozen protocol), its
    own arguments, the Snakemake rule that calls it (named in every refusal) and its help."""

    job: Callable[[argparse.Namespace, Any], Any]
    args: tuple[str, ...]
    rule: str
    help: str


def job(target: str, call: Callable[..., Any]) -> Callable[[argparse.Namespace, Any], Any]:
    """The job of a command: ``call(function, args, protocol)`` with the stage function
    ``target`` ("module:function", imported when the job runs, :func:`stage`)."""
    module, function = target.split(":")
    return lambda args, proto: call(stage(module, function), args, proto)


COMMANDS = {
    "check": Command(cmd_check, (), "(parse time)", cmd_check.__doc__),
    "session": Command(
        job("pipeline.sessions.job:run_session",
            lambda f, a, p: f(p, a.study, a.condition, a.session, a.spec, a.runs, a.trace)),
        ("study", "condition", "session", "spec", "runs", "trace"), "session",
        "write one session spec (JSON) and simulate it"),
    "runs": Command(
        job("pipeline.tables.runs:write_run_table", lambda f, a, p: f(p, a.study, a.out)),
        ("study",), "run_table", "assemble a study's run table"),
    "calibrate": Command(
        job("pipeline.calibration.selector_tables:write_tables",
            lambda f, a, p: f(p, a.study, a.runs,
                              {t: getattr(a, t) for t in layout.SELECTOR_TABLES})),
        ("study", "runs", *layout.SELECTOR_TABLES), "calibration_tables",
        "build a calibration study's selector tables"),
    "gatetable": Command(
        job("pipeline.calibration.gatetable:write_gate_table",
            lambda f, a, p: f(p, a.study, a.runs, a.out)),
        ("study", "runs"), "gate_table", "build a calibration study's speed-gate table"),
    "effects": Command(
        job("pipeline.tables.effects:write_effects", lambda f, a, p: f(p, a.study, a.runs, a.out)),
        ("study", "runs"), "effects", "compute a study's effects table"),
    "cross-effects": Command(
        job("pipeline.tables.effects:write_cross_study_effects",
            lambda f, a, p: f(p, a.family, a.runs, a.out)),
        ("family",), "cross_study_effects", "compute a cross-study family's effects table"),
    "decisions": Command(
        job("pipeline.tables.decisions:write_decisions",
            lambda f, a, p: f(p, a.study, a.runs, a.out)),
        ("study", "runs"), "decisions", "a selector study's decisions"),
    "boundary": Command(cmd_boundary, ("study", "runs"), "boundary_select",
                        cmd_boundary.__doc__),
    "perturbation": Command(
        job("pipeline.audits.perturbation:write_audit", lambda f, a, p: f(p, a.study, a.out)),
        ("study",), "perturbation_audit", "the selector perturbation audit"),
    "branch-fidelity": Command(
        job("pipeline.audits.branch_fidelity:write_audit",
            lambda f, a, p: f(p, a.study, a.out)),
        ("study",), "branch_fidelity", "the selector branch-fidelity audit"),
    "replay": Command(
        job("pipeline.replays.strips:write_replay",
            lambda f, a, p: f(p, a.study, a.condition, a.session, a.pair, a.spec, a.runs,
                              a.out)),
        ("study", "condition", "session", "pair", "spec", "runs"), "replay",
        "re-simulate, verify and draw one replay"),
    "report": Command(cmd_report, (), "report", cmd_report.__doc__),
    "verify": Command(cmd_verify, (), "all", cmd_verify.__doc__),
    "identify-sobol": Command(
        job("pipeline.identify.job:write_sobol",
            lambda f, a, p: f(p, a.part, a.candidates, a.runs)),
        ("part", "candidates", "runs"), "identify_sobol", "one part of the Sobol search"),
    "identify-refine": Command(
        job("pipeline.identify.job:write_refine",
            lambda f, a, p: f(p, a.round, a.centre, a.history, a.candidates, a.runs)),
        ("round", "centre", "history", "candidates", "runs"), "identify_refine",
        "one centre of one refinement round"),
    "identify-check": Command(
        job("pipeline.identify.job:write_check",
            lambda f, a, p: f(p, a.rank, a.session, a.history, a.out)),
        ("rank", "session", "history"), "identify_check",
        "one check session of one of the best candidates"),
    "identify-select": Command(
        job("pipeline.identify.job:write_selection",
            lambda f, a, p: f(p, a.history, a.check_runs, a.checks, a.conflicts, a.result)),
        ("history", "check_runs", "checks", "conflicts", "result"), "identify_select",
        "the identification's checks, conflicts and result"),
    "identify-report": Command(
        job("pipeline.report.identification:write_report", lambda f, a, p: f(p, a.out)),
        (), "identify_report", "the identification's report, figure and verified records"),
}

INT_ARGS = ("session", "pair", "part", "round", "centre", "rank")
PATH_ARGS = ("runs", "spec", "trace", "candidates", "checks", "conflicts", "result",
             *layout.SELECTOR_TABLES)
LIST_ARGS = ("history", "check_runs")
"""Arguments that take one or more paths."""
NO_OUT = ("calibrate", "verify", "session", "identify-sobol", "identify-refine",
          "identify-select")
"""Commands that write named outputs instead of one ``--out``."""


def parser() -> argparse.ArgumentParser:
    """The command line: global options, ``freeze``, and one subcommand per job."""
    top = argparse.ArgumentParser(prog="python -m pipeline", description=__doc__,
                                  formatter_class=argparse.RawDescriptionHelpFormatter)
    top.add_argument("--protocol-dir", type=Path, default=PROTOCOL_DIR,
                     help="the protocol directory (profiles/, studies/, claims/, prereg.lock)")
    top.add_argument("--stage2-lock", type=Path, default=Path(layout.STAGE2_LOCK),
                     help="the stage-2 lock of boundary location (default: %(default)s)")
    sub = top.add_subparsers(dest="command", required=True)
    p = sub.add_parser("freeze", help="validate and freeze profiles into prereg.lock")
    p.add_argument("--profile", action="append", help="profile to freeze (default: all)")
    p.add_argument("--reason", default="", help="why (recorded; required in spirit for "
                                                "a re-freeze, which is a deviation)")
    p.set_defaults(job=None)
    for name, command in COMMANDS.items():
        p = sub.add_parser(name, help=command.help)
        p.add_argument("--profile", required=True)
        if name not in NO_OUT:
            p.add_argument("--out", type=Path, required=name != "check")
        for arg in command.args:
            if arg in LIST_ARGS:
                p.add_argument(f"--{arg}", required=True, nargs="+", type=Path)
                continue
            p.add_argument(f"--{arg}", required=True,
                           type=int if arg in INT_ARGS else Path if arg in PATH_ARGS else str)
        if name == "cross-effects":
            p.add_argument("--runs", required=True, nargs="+", type=Path,
                           help="the run table of every study of the family")
        if name == "verify":
            p.add_argument("--stage1", nargs="*", default=[],
                           help="boundary studies whose stage 2 waits: verify their "
                                "stage-1 tables only")
        p.set_defaults(job=command.job)
    return top


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    try:
        if args.job is None:
            cmd_freeze(args)
        else:
            args.job(args, freeze.load_frozen(args.profile, args.protocol_dir,
                                              stage2_lock=args.stage2_lock,
                                              revalidate=args.command in REVALIDATED))
    except ProtocolError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except ProvenanceError as exc:
        rule = COMMANDS[args.command].rule if args.command in COMMANDS else None
        remedy = f"; {REBUILD}" if args.command == "verify" else ""
        print(f"error: {exc} (read by rule {rule}, `python -m pipeline {args.command}`)"
              f"{remedy}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
