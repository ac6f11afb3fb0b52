"""Assemble and write the report of a finished profile (results/report/).

Order: provenance (protocol hash, freeze, code version, packages), deviations, excluded
and incomplete records, design check, the paper-claims table, the contrast table, the
static-authority summary (Table I analogue), the physics-option ablation, the ballistic
estimate, the boundary scans, the selector decisions, the selector execution (speed gate),
the selector perturbation audits, the selector branch-fidelity audits, the figures (or why
each is skipped), the replays
(side-view frame strips of re-simulated runs), and the Parquet files read.
"""

from importlib import metadata
from pathlib import Path

import pandas as pd

import provenance
from pipeline import boundary, layout
from pipeline.calibration import gatetable
from pipeline.protocol import design, freeze
from pipeline.protocol import located as located_mod
from pipeline.records import chain
from pipeline.report import inputs
from pipeline.report.render import figures, html, latex, markdown
from pipeline.report.render.document import Block, Figure, Heading, Table, Text
from pipeline.report.sections import ablation as ablation_mod
from pipeline.report.sections import ballistic as ballistic_mod
from pipeline.report.sections import branch_fidelity as branch_fidelity_mod
from pipeline.report.sections import claims, contrasts, integrity
from pipeline.report.sections import decisions as decisions_mod
from pipeline.report.sections import execution as execution_mod
from pipeline.report.sections import perturbation as perturbation_mod
from pipeline.report.sections import static as static_mod
from pipeline.report.sections.replays import replay_blocks


def _relative(path: str) -> Path:
    """A report output's path relative to the report directory (pipeline.layout)."""
    return Path(path).relative_to(layout.REPORT_DIR)


MD, HTML = _relative(layout.REPORT), _relative(layout.REPORT_HTML)
RECORDS = _relative(layout.REPORT_RECORDS)
TABLES, FIGURES = _relative(layout.REPORT_TABLES), _relative(layout.REPORT_FIGURES)


def provenance_rows(protocol, result: chain.ResultChain) -> pd.DataFrame:
    """Protocol hash, the freeze it matches, the root hash of the verified result set, the
    code at freeze and now, package versions."""
    entry = freeze.verify(protocol)
    frozen = next((e for e in freeze.profile_history(protocol.root, protocol.profile)
                   if e["sequence"] == entry["sequence"]), None)
    if frozen is None:  # verify refuses such a lock; never a StopIteration here
        frozen = {"sequence": entry["sequence"], "frozen_at_utc": "-", "reason": "",
                  "code_version": entry.get("code_version", "-")}
    packages = {**provenance.package_versions(), "matplotlib": metadata.version("matplotlib")}
    return pd.DataFrame([
        ("protocol profile", protocol.profile),
        ("protocol sha256", protocol.sha256),
        ("result set (tables, root sha256)",
         f"{len(result.files)} tables, {result.root_sha256} ({RECORDS.as_posix()})"),
        ("frozen (lock sequence, UTC, reason)",
         f"{frozen['sequence']}, {frozen['frozen_at_utc']}, {frozen['reason'] or '-'}"),
        ("code at freeze", frozen["code_version"]),
        ("code now (report)", provenance.code_version()),
        ("packages", packages),
    ], columns=["item", "value"])


def static_summaries(protocol, studies) -> dict[str, pd.DataFrame]:
    """The static-authority summary of every settle study with a neutral arm."""
    out = {}
    for study in studies.values():
        if not inputs.is_static_study(protocol, study.spec):
            continue
        arms = {a.id: a.controller for a in study.spec.arms}
        neutral = [a for a, c in arms.items() if protocol.controllers[c].action == "neutral"
                   and protocol.controllers[c].airborne == "none"]
        if not neutral:
            continue
        settled = []
        for (condition, session), runs in study.runs.groupby(["condition", "session"]):
            traces = inputs.traces(protocol, study.id, condition, int(session),
                                   list(runs["run_id"]))
            settled += [{"run_id": rid, **static_mod.settled_state(trace)}
                        for rid, trace in traces.items()]
        out[study.id] = static_mod.static_summary(study.runs, pd.DataFrame(settled),
                                                  neutral[0], arms)
    return out


def figure_blocks(data: figures.FigureInputs, directory: Path) -> list[Block]:
    """Draw every registered figure whose data the profile has; say why others are not."""
    blocks: list[Block] = [Heading(2, "Figures")]
    for spec in figures.FIGURES:
        prepared = spec.prepare(data)
        if prepared is None:
            blocks.append(Text(f"Skipped `{spec.name}` (paper {spec.paper}): this profile "
                               f"has no {spec.needs}."))
            continue
        path = directory / f"{spec.name}.png"
        spec.draw(prepared, data, path)
        blocks.append(Figure(f"{FIGURES.as_posix()}/{path.name}",
                             f"{spec.name} (analogue of paper {spec.paper}): {spec.caption}"))
    return blocks


def _outcome(selection: dict) -> str:
    """The outcome sentence of one stage-1 selection record."""
    if selection["chosen"] is None:
        reason = selection["reason"].removeprefix(boundary.NO_BOUNDARY).lstrip(": ")
        lead = (boundary.NO_BOUNDARY if selection["reason"].startswith(boundary.NO_BOUNDARY)
                else selection["reason"])
        return f"**{lead}**" + (f": {reason}" if reason and reason != lead else "")
    c = selection["chosen"]
    where = ", ".join(f"{label} {c[key]:g}{unit}" for key, label, unit in (
        ("angle_deg", "angle", " deg"), ("speed_mps", "speed", " m/s"), ("gap", "gap", ""),
        ("effect", "effect", "")) if c.get(key) is not None)
    return f"chosen: condition `{c['condition']}` ({where}); {selection['reason']}"


def stage2_rows(protocol) -> pd.DataFrame:
    """One row per located condition: its study, source, status and what it runs at."""
    rows = []
    for (study_id, condition), state in protocol.located.items():
        runs_at = ""
        if state.status == located_mod.RESOLVED:
            c = protocol.studies[study_id].condition(condition)
            runs_at = f"{c.terrain} at {c.entry_speed_mps:g} m/s"
        rows.append({"study": study_id, "condition": condition, "located_from": state.source,
                     "status": state.status, "stage1_condition": state.stage1_condition or "",
                     "runs_at": runs_at, "reason": state.reason})
    return pd.DataFrame(rows)


def boundary_blocks(protocol, scans: dict[str, pd.DataFrame], table) -> list[Block]:
    """The boundary-location section: per stage-1 study the rule, its outcome and the table;
    then the stage-2 (located) conditions and what became of them."""
    if not scans:
        return []
    blocks: list[Block] = [
        Heading(2, "Boundary location (stages 1 and 2)"),
        Text("Stage 1: each grid-scan study counts k/n of the baseline arm (A) and treatment "
             "arm (B) at every grid point (designed ramp angle, entry speed); each ladder "
             "study estimates the session-equal effect B - A per speed. The selection rule "
             "preregistered in the study file picks the stage-2 condition; the pick is fixed "
             "in the stage-2 lock results/stage2.lock (published with the results) with the hash "
             "of the stage-1 records, before any stage-2 session is specified. Stage 2: a "
             "located condition of a later study runs at the picked condition, in the same "
             "claim family as the paper's condition (Holm covers both); with no pick its "
             "contrasts are listed as not run and count with p = 1.")]
    for study_id, frame in scans.items():
        selection = frame.attrs["selection"]
        rule = ", ".join(f"{k} = {v}" for k, v in selection["rule"].items())
        arm_a, arm_b = frame.attrs["arms"]
        blocks += [Text(f"Study `{study_id}`: A = `{arm_a}`, B = `{arm_b}`, endpoint "
                        f"`{frame.attrs['endpoint']}`; rule {rule}. {_outcome(selection)}."),
                   table(frame, f"boundary_{study_id}",
                         f"Stage 1 of {study_id}: every candidate condition")]
    located = stage2_rows(protocol)
    if len(located):
        blocks.append(table(located, "stage2", "Stage 2: the located conditions"))
    return blocks


def document(protocol, out: Path) -> list[Block]:
    """Every block of the report; writes the LaTeX tables and figures under ``out``, and
    the verified result set at ``out``/records.json."""
    claims.check_references(protocol)
    result = chain.verify(protocol)
    provenance.write_json(Path(out) / RECORDS, {"root_sha256": result.root_sha256,
                                                "files": result.files})
    studies = inputs.load_studies(protocol)
    cross_study = inputs.load_cross_study(protocol)
    effects = inputs.all_effects(studies, cross_study)
    static = static_summaries(protocol, studies)
    fidelity = inputs.load_branch_fidelity(protocol)
    tables_dir, figures_dir = out / TABLES, out / FIGURES
    tables_dir.mkdir(parents=True, exist_ok=True)
    figures_dir.mkdir(parents=True, exist_ok=True)

    def table(frame: pd.DataFrame, name: str, caption: str) -> Table:
        latex.write(frame, tables_dir, name, caption)
        return Table(frame, f"{caption} (LaTeX: `{TABLES.as_posix()}/{name}.tex`)")

    blocks: list[Block] = [Heading(1, f"DART-S reproduction report: profile "
                                      f"`{protocol.profile}`"),
                           Heading(2, "Provenance"), Table(provenance_rows(protocol, result))]
    deviations = integrity.deviation_rows(protocol)
    blocks += [Heading(2, "Deviations from the preregistration"),
               table(deviations, "deviations", f"{len(deviations)} re-freeze(s) of the "
                     "profile after its preregistration") if len(deviations) else
               Text("None: the protocol was frozen once and not changed.")]
    runs = pd.concat([integrity.run_summary(s.id, s.runs) for s in studies.values()],
                     ignore_index=True)
    blocks += [Heading(2, "Excluded and incomplete records"),
               Text(f"{int(runs['timebase_excluded'].sum())} run(s) fail the ballistic "
                    f"time-base check (run table `timebase_ok` false) and are excluded from "
                    f"every contrast with their pair; {int(runs['incomplete'].sum())} "
                    f"run(s) are incomplete and count as endpoint failures."),
               table(runs, "runs", "Runs per study, condition and arm")]
    if not effects.empty:
        per_contrast = effects[["study", "id", "n_timebase_excluded_runs",
                                "n_timebase_excluded_pairs", "n_incomplete_window"]]
        blocks.append(table(per_contrast, "exclusions",
                            "Time-base exclusions and incomplete windows per contrast"))
    blocks += [Heading(2, "Design check (minimum attainable p, Holm first step)"),
               table(pd.DataFrame(design.design_rows(protocol)).drop(columns="index"),
                     "design", "Smallest attainable Holm-adjusted p per contrast")]
    blocks += [Heading(2, "Paper claims"),
               Text("Each headline claim of the paper (protocol/paper.yaml), the contrasts "
                    "of this protocol that test it and a verdict: reproduced (every "
                    "confirmatory contrast passes its claim: Holm p < alpha, every gate, "
                    "and the paper's sign), not reproduced, descriptive only, or not run in "
                    "this profile. A verdict concerns direction and significance; compare "
                    "magnitudes in the paper and ours columns. Angles in degrees (radian "
                    "endpoints x 180/pi)."),
               table(claims.claims_table(protocol, effects,
                                         {s.id: s.runs for s in studies.values()}, static,
                                         fidelity),
                     "claims", "Paper claims and verdicts")]
    blocks += [Heading(2, "Contrasts"),
               Text("One row per prespecified contrast (effects Parquet rows). Effects are "
                    "the contrast column in endpoint units: arm A - arm B, or the weighted "
                    "sum of the arms' outcomes in a pair, or a weighted sum of arm "
                    "differences at several conditions ([condition]) or in several "
                    "studies ([study/condition: arm A - arm B], a cross-study contrast, "
                    "whose study column lists its studies); k/n per arm for binary "
                    "endpoints, Wilson 95 % intervals and means for arms A and B of a "
                    "two-arm contrast (A - B in the contrast column); cluster CI: "
                    "two-level cluster bootstrap 95 %; p: the test column's (exact "
                    "sign-flip, or exact Wilcoxon over session tuples), Holm within the "
                    "family; gates: pass, fail, or n/a "
                    "(not applied by the contrast's gate set)."),
               table(contrasts.contrast_rows(effects), "contrasts", "Prespecified contrasts")]
    blocks.append(Heading(2, "Static authority (Table I analogue)"))
    if not static:
        blocks.append(Text("Skipped: this profile has no flat-ground settle study with a "
                           "neutral arm."))
    for study_id, frame in static.items():
        blocks += [Text(f"Study `{study_id}`: {static_mod.SOURCE} Paper Table I: ride "
                        f"height +8.3 / -6.3 cm (full lift / drop), static pitch +3.5 / "
                        f"-3.6 deg (front-up/rear-down preset and its mirror)."),
                   table(frame, f"static_authority_{study_id}",
                         f"Settled ride height and pitch per arm versus neutral, {study_id}")]
    blocks += ablation_mod.section(protocol, studies, table)
    blocks += ballistic_mod.section(protocol, studies, table)
    scans = inputs.load_boundary(protocol)
    blocks += boundary_blocks(protocol, scans, table)
    selector = inputs.load_decisions(protocol)
    blocks += decisions_mod.section(selector, {s: studies[s].runs for s in selector}, table)
    gates = inputs.load_gates(protocol)
    blocks += execution_mod.section({s: studies[s].runs for s in gates}, gates, table)
    audits = inputs.load_perturbation(protocol)
    blocks += perturbation_mod.section(audits, table)
    blocks += branch_fidelity_mod.section(fidelity, table)
    data = figures.FigureInputs(protocol, studies, effects, inputs.condition_table(protocol),
                                scans)
    blocks += figure_blocks(data, figures_dir)
    blocks += replay_blocks(protocol, figures_dir, FIGURES.as_posix())
    sources = [layout.STUDY_RUNS.format(study=s) for s in studies]
    sources += [layout.STUDY_EFFECTS.format(study=s) for s in studies]
    sources += [layout.FAMILY_EFFECTS.format(family=f) for f in cross_study]
    sources += [layout.STUDY_BOUNDARY.format(study=s) for s in scans]
    sources += [layout.STUDY_DECISIONS.format(study=s) for s in selector]
    sources += sorted({layout.CALIBRATION_TABLE.format(study=g.calibration,
                                                       table=gatetable.TABLE)
                       for g in gates.values()})
    sources += [layout.STUDY_PERTURBATION.format(study=s) for s in audits]
    sources += [layout.STUDY_BRANCH_FIDELITY.format(study=s) for s in fidelity]
    blocks += [Heading(2, "Sources"),
               Text("Generated by `python -m pipeline report` from: "
                    + ", ".join(f"`{s}`" for s in sources)
                    + " and the session trace Parquet files under `results/traces/`.")]
    return blocks


def build(protocol, out: Path = Path(layout.REPORT_DIR)) -> None:
    """Write report.md, report.html, tables/*.tex and figures/*.png under ``out``."""
    out = Path(out)
    blocks = document(protocol, out)
    title = f"DART-S reproduction report: {protocol.profile}"
    provenance.atomic_write_bytes(out / MD, markdown.render(blocks).encode("utf-8"))
    provenance.atomic_write_bytes(out / HTML,
                                  html.render(blocks, out, title).encode("utf-8"))
