"""Assemble and write the report of a finished profile (results/report/).

The answer first: one line with the profile, the protocol hash and its freeze, and the
verified result set; the verdict counts; the paper-claims table (the paper's number, ours,
the verdict as a badge, a link to the claim's section); the contents; the forest plot of
every effect with the paper's value beside ours. Then one section per claim and per claim
family, the study summaries (static authority, ablation, ballistic estimate, boundary
location, selector decisions, execution), the figures (paper Figs. 3-6 analogues, the
paper's numbers drawn beside ours) and the replays. Last, an appendix: provenance,
deviations (each reason's first sentence, the whole behind a disclosure), run counts,
exclusions, the selector perturbation and branch-fidelity audits, the design check, every
column of every contrast and the Parquet files read.
"""

from importlib import metadata
from pathlib import Path

import pandas as pd

import provenance
from analysis.endpoints import settled_state
from pipeline import boundary, layout
from pipeline.calibration import gatetable
from pipeline.protocol import design, freeze
from pipeline.protocol import located as located_mod
from pipeline.records import chain
from pipeline.report import inputs
from pipeline.report.render import figures, html, latex, markdown
from pipeline.report.render.document import (
    Badge,
    Block,
    Contents,
    Disclosure,
    Figure,
    Heading,
    Table,
    Text,
    demoted,
    first_sentence,
    with_contents,
)
from pipeline.report.sections import ablation as ablation_mod
from pipeline.report.sections import ballistic as ballistic_mod
from pipeline.report.sections import branch_fidelity as branch_fidelity_mod
from pipeline.report.sections import claims, contrasts, integrity
from pipeline.report.sections import decisions as decisions_mod
from pipeline.report.sections import execution as execution_mod
from pipeline.report.sections import perturbation as perturbation_mod
from pipeline.report.sections import platform as platform_mod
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
    frozen = freeze.frozen_entry(protocol)
    packages = {**provenance.package_versions(), "matplotlib": metadata.version("matplotlib")}
    return pd.DataFrame([
        ("protocol profile", protocol.profile),
        ("protocol sha256", protocol.sha256),
        ("result set (tables, root sha256)",
         f"{len(result.files)} tables, {result.root_sha256} ({RECORDS.as_posix()})"),
        ("frozen (lock sequence, UTC, reason)",
         f"{frozen['sequence']}, {frozen['frozen_at_utc']}, "
         f"{first_sentence(frozen['reason']) if frozen['reason'] else '-'}"),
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
            settled += [{"run_id": rid, **settled_state(trace)}
                        for rid, trace in traces.items()]
        out[study.id] = static_mod.static_summary(study.runs, pd.DataFrame(settled),
                                                  neutral[0], arms)
    return out


def figure_blocks(data: figures.FigureInputs, directory: Path, specs,
                  heading: bool = True) -> list[Block]:
    """Draw every figure of ``specs`` whose data the profile has; say why others are not
    (under a "Figures" heading if ``heading``)."""
    blocks: list[Block] = [Heading(2, "Figures", "figures")] if heading else []
    for spec in specs:
        prepared = spec.prepare(data)
        if prepared is None:
            blocks.append(Text(f"Skipped `{spec.name}` (paper {spec.paper}): this profile "
                               f"has no {spec.needs}."))
            continue
        path = directory / f"{spec.name}.png"
        spec.draw(prepared, data, path)
        blocks.append(Figure(f"{FIGURES.as_posix()}/{path.name}",
                             f"{spec.name} (analogue of paper {spec.paper}): {spec.caption}",
                             anchor=f"figure-{spec.name}"))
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


def headline(protocol, result: chain.ResultChain, n_deviations: int) -> str:
    """The report's first line: profile, protocol hash and its freeze, the result set."""
    frozen = freeze.frozen_entry(protocol)
    refrozen = (f", re-frozen {n_deviations} time(s) since its preregistration "
                f"([appendix](#deviations))" if n_deviations else "")
    when = str(frozen["frozen_at_utc"]).replace("T", " ")[:16]
    return (f"Profile `{protocol.profile}` · protocol `{protocol.sha256[:12]}` frozen "
            f"{when} UTC (lock entry {frozen['sequence']}{refrozen}) · result set "
            f"`{result.root_sha256[:12]}` ({len(result.files)} records, verified) · code "
            f"{code_text(provenance.code_version())}")


def code_text(version: dict) -> str:
    """The code version in a few words: ``commit abc123def456`` (``+ local changes``), or
    that the code is not a git checkout."""
    if not version.get("git_commit"):
        return "not from a git checkout"
    dirty = " + local changes" if version.get("git_dirty") else ""
    return f"commit `{version['git_commit'][:12]}`{dirty}"


def verdict_frame(table: pd.DataFrame, platform: str = "nominal") -> pd.DataFrame:
    """The verdict counts of the claims table, one row per platform, as badges."""
    counts = claims.verdict_counts(table)
    row = {"platform": platform, "claims": len(table)}
    row.update({name: Badge(str(counts[name]), tone)
                for name, tone in claims.VERDICT_GROUPS})
    return pd.DataFrame([row])


def claim_detail_blocks(table: pd.DataFrame, effects: pd.DataFrame) -> list[Block]:
    """One section per paper claim: the claim, the paper's numbers, ours in full, the
    verdict and its contrasts (the columns that matter)."""
    blocks: list[Block] = [Heading(2, "Claims in detail", "claims-in-detail")]
    for r in table.to_dict("records"):
        blocks += [Heading(3, f"{r['claim']} ({r['section']})", claims.claim_anchor(r["claim"])),
                   Text(f"**Claim:** {r['statement']}. **Paper:** {r['paper']}. "
                        f"**Verdict:** {r['verdict']}."),
                   Text(f"**Ours:** {r['ours'] or 'not run in this profile'}.")]
        rows = claims.claim_effects(r, effects)
        if len(rows):
            blocks.append(Table(contrasts.compact_rows(rows), wide=True))
    return blocks


def family_blocks(protocol, effects: pd.DataFrame) -> list[Block]:
    """One section per claim family of the profile: its contrasts, the columns that matter
    (effects in display units, badges for gates and the claim, a failed gate named in its
    tooltip)."""
    blocks: list[Block] = [Heading(2, "Contrasts by claim family", "families"),
                           Text("Effects are arm A - arm B in display units (angles in "
                                "degrees, rates in deg/s, binary endpoints as differences "
                                "of proportions) with the two-level cluster-bootstrap 95 % "
                                "interval; p raw and Holm within the family; gates: pass, "
                                "fail (hover or see the bracket for the failed gate) or n/a. "
                                "Every column of every contrast is in the appendix.")]
    for family_id, family in protocol.families.items():
        rows = effects[effects["family"] == family_id] if not effects.empty else effects
        blocks += [Heading(3, family_id, f"family-{family_id}"),
                   Text(first_sentence(family.description))]
        blocks.append(Table(contrasts.compact_rows(rows), wide=True) if len(rows)
                      else Text("No contrast of this family ran in this profile."))
    return blocks


def deviation_blocks(deviations: pd.DataFrame, table) -> list[Block]:
    """The re-freezes: each one's first sentence shown, its whole reason behind it; the
    full table in LaTeX."""
    if not len(deviations):
        return [Text("None: the protocol was frozen once and not changed.")]
    table(deviations, "deviations", f"{len(deviations)} re-freeze(s) of the profile after its "
          "preregistration")   # the LaTeX table; the report shows disclosures
    return [Disclosure(f"**Re-freeze {d['sequence']}** ({d['frozen_at_utc']}; "
                       f"{d['changed']}): {first_sentence(d['reason'])}", d["reason"])
            for d in deviations.to_dict("records")]


def document(protocol, out: Path) -> list[Block]:
    """Every block of the report; writes the LaTeX tables and figures under ``out``, and
    the verified result set at ``out``/records.json.

    Order: the answer first (headline, verdict counts, the claims table, contents, the
    forest plot), then one section per claim and per claim family, the study summaries,
    figures and replays, and an appendix with provenance, deviations, run counts,
    exclusions, the selector audits, the design check, every column of every contrast and
    the sources."""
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
        return Table(frame, f"{caption} (LaTeX: `{TABLES.as_posix()}/{name}.tex`)",
                     anchor=f"table-{name}", wide=len(frame.columns) > latex.WIDE_COLUMNS)

    deviations = integrity.deviation_rows(protocol)
    claim_table = claims.claims_table(protocol, effects, {s.id: s.runs for s in studies.values()},
                                      static, fidelity)
    latex.write(claim_table, tables_dir, "claims", "Paper claims and verdicts")
    scans = inputs.load_boundary(protocol)
    data = figures.FigureInputs(protocol, studies, effects, inputs.condition_table(protocol),
                                scans)
    platform_line, platform_blocks = platform_mod.identification_summary(protocol)
    blocks: list[Block] = [
        Heading(1, f"DART-S reproduction report: profile `{protocol.profile}`", "top"),
        Text(headline(protocol, result, len(deviations))),
        Table(verdict_frame(claim_table), anchor="verdicts"),
        Text(platform_line),
        Heading(2, "Paper claims", "paper-claims"),
        Text("Each headline claim of the paper, our number and the verdict: reproduced "
             "(every confirmatory contrast has Holm p < alpha, passes every gate and has the "
             "paper's sign), not reproduced, descriptive only, or not run in this profile. "
             "A verdict concerns direction and significance; compare magnitudes with the "
             "paper's. Angles in degrees. Each claim links to its details."),
        Table(claims.first_screen_view(claim_table, effects), anchor="claims"),
        Contents(),
    ]
    blocks += [Heading(2, "Effects at a glance", "forest")]
    blocks += figure_blocks(data, figures_dir, (figures.FOREST,), heading=False)
    blocks += claim_detail_blocks(claim_table, effects)
    blocks += family_blocks(protocol, effects)
    blocks.append(Heading(2, "Static authority (Table I analogue)", "static-authority"))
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
    blocks += boundary_blocks(protocol, scans, table)
    selector = inputs.load_decisions(protocol)
    blocks += decisions_mod.section(selector, {s: studies[s].runs for s in selector}, table)
    gates = inputs.load_gates(protocol)
    blocks += execution_mod.section({s: studies[s].runs for s in gates}, gates, table)
    audits = inputs.load_perturbation(protocol)
    blocks += figure_blocks(data, figures_dir, figures.SECTION_FIGURES)
    blocks += replay_blocks(protocol, figures_dir, FIGURES.as_posix())

    runs = pd.concat([integrity.run_summary(s.id, s.runs) for s in studies.values()],
                     ignore_index=True)
    blocks += platform_blocks
    blocks += [Heading(2, "Appendix", "appendix"),
               Heading(3, "Provenance", "provenance"), Table(provenance_rows(protocol, result)),
               Heading(3, "Deviations from the preregistration", "deviations"),
               *deviation_blocks(deviations, table),
               Heading(3, "Excluded and incomplete records", "exclusions"),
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
    blocks += demoted(perturbation_mod.section(audits, table))
    blocks += demoted(branch_fidelity_mod.section(fidelity, table))
    blocks += [Heading(3, "Design check (minimum attainable p, Holm first step)", "design"),
               table(pd.DataFrame(design.design_rows(protocol)).drop(columns="index"),
                     "design", "Smallest attainable Holm-adjusted p per contrast")]
    blocks += [Heading(3, "Every contrast, every column", "contrasts"),
               Text("One row per prespecified contrast (effects Parquet rows). Effects are "
                    "the contrast column in display units (column unit): arm A - arm B, or "
                    "the weighted sum of the arms' outcomes in a pair, or a weighted sum of "
                    "arm differences at several conditions ([condition]) or in several "
                    "studies ([study/condition: arm A - arm B], a cross-study contrast, "
                    "whose study column lists its studies); k/n per arm for binary "
                    "endpoints, Wilson 95 % intervals and means for arms A and B of a "
                    "two-arm contrast (A - B in the contrast column); cluster CI: "
                    "two-level cluster bootstrap 95 %; p: the test column's (exact "
                    "sign-flip, or exact Wilcoxon over session tuples), Holm within the "
                    "family; gates: pass, fail, or n/a "
                    "(not applied by the contrast's gate set)."),
               table(contrasts.contrast_rows(effects), "contrasts", "Prespecified contrasts")]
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
    blocks += [Heading(3, "Sources", "sources"),
               Text("Generated by `python -m pipeline report` from: "
                    + ", ".join(f"`{s}`" for s in sources)
                    + " and the session trace Parquet files under `results/traces/`.")]
    check_anchors(blocks)
    return with_contents(blocks)


def check_anchors(blocks: list[Block]) -> None:
    """Refuse two sections, tables or figures with the same anchor (a link would resolve
    to the first only)."""
    seen: set[str] = set()
    for block in blocks:
        anchor = block.id if isinstance(block, Heading) else getattr(block, "anchor", "")
        if not anchor:
            continue
        if anchor in seen:
            raise ValueError(f"report: two blocks with the anchor '{anchor}'")
        seen.add(anchor)


def build(protocol, out: Path = Path(layout.REPORT_DIR)) -> None:
    """Write report.md, report.html, tables/*.tex and figures/*.png under ``out``."""
    out = Path(out)
    blocks = document(protocol, out)
    title = f"DART-S reproduction report: {protocol.profile}"
    provenance.atomic_write_bytes(out / MD, markdown.render(blocks).encode("utf-8"))
    provenance.atomic_write_bytes(out / HTML,
                                  html.render(blocks, out, title).encode("utf-8"))
