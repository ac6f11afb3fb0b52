"""The report stage on the ci profile: files, contrasts once each, claims, HTML, --report."""

import json
import re
import zipfile
from pathlib import Path

import pyarrow.parquet as pq
import pytest
import yaml

import provenance
from pipeline import calibration, layout, replays
from pipeline.report.render import browser
from pipeline.report.render.figures import FIGURES
from pipeline.report.sections import claims

from .conftest import CI_PROTOCOL, ci_protocol, snakemake


def _section(text: str, heading: str) -> str:
    """The Markdown section under ``## heading`` or ``### heading``, up to the next heading
    of its level or above."""
    lines = text.splitlines()
    start = next(i for i, line in enumerate(lines) if line.lstrip("#") == f" {heading}"
                 and line.startswith("##"))
    level = len(lines[start]) - len(lines[start].lstrip("#"))
    end = next((i for i in range(start + 1, len(lines))
                if lines[i].startswith("#") and len(lines[i]) - len(lines[i].lstrip("#"))
                <= level), len(lines))
    return "\n".join(lines[start + 1:end])


def _cell_text(cell: str) -> str:
    """A Markdown table cell as plain text: a [link](#anchor) as its text, **bold** unbolded."""
    return re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", cell).replace("**", "").strip()


def _report_script(page: str, name: str):
    """The JSON of ``var <name> = ...`` in <script id="<name>"> of Snakemake's report page."""
    found = re.search(rf'<script id="{name}">\s*var \w+ = (.*?);\s*</script>', page, re.S)
    return json.loads(found.group(1))


def _text(caption_html: str) -> str:
    """A rendered caption as plain text, whitespace collapsed."""
    return " ".join(re.sub(r"<[^>]+>", "", caption_html).split())


def _contrast_ids(workdir):
    """Every prespecified contrast of the ci profile: of its studies and of its cross-study
    families."""
    proto = ci_protocol(workdir)
    return [*(c["id"] for s in proto.studies for c in proto.contrasts(s)),
            *(c["id"] for f in proto.cross_study_families for c in proto.cross_study_contrasts(f))]


def test_report_files_exist(ci_run):
    for path in (layout.REPORT, layout.REPORT_HTML):
        assert (ci_run / path).stat().st_size > 0, path
    tables = {p.name for p in (ci_run / layout.REPORT_TABLES).glob("*.tex")}
    assert {"contrasts.tex", "claims.tex", "runs.tex", "exclusions.tex", "design.tex",
            "static_authority_ci_static.tex", "boundary_ci_boundary.tex"} <= tables
    figures = {p.name for p in (ci_run / layout.REPORT_FIGURES).glob("*.png")}
    # speed_ladder: ci_stage2's contrasts sit at two speeds of one ramp (8 m/s and the
    # located 7.5 m/s)
    assert figures == {"forest.png", "outcome_rates.png", "stroke_traces.png",
                       "boundary_scan.png", "speed_ladder.png",
                       "replay_ci_selector_a20_r1_v8_s1_p1.png"}
    for name in figures:
        assert (ci_run / layout.REPORT_FIGURES / name).read_bytes()[:4] == b"\x89PNG"
    text = (ci_run / layout.REPORT).read_text()
    assert text.index("## Provenance") < text.index("## Deviations")
    for skipped in ("cross_geometry", "mechanism_ladder"):
        assert f"Skipped `{skipped}`" in text
    scan = _section(text, "Boundary location (stages 1 and 2)")
    assert "Study `ci_boundary`" in scan and "| a25_r1_v8_5 | 25 | 8.5 |" in scan
    assert "chosen: condition `a20_r1_v7_5`" in scan and "Study `ci_ladder`" in scan
    assert "| ci_stage2 | located_gap | ci_boundary | resolved | a20_r1_v7_5 |" in scan
    assert "stage2.tex" in {p.name for p in (ci_run / layout.REPORT_TABLES).glob("*.tex")}


def test_selector_decisions_section_for_ci_selector(ci_run):
    section = _section((ci_run / layout.REPORT).read_text(), "Selector decisions")
    tables = {p.name for p in (ci_run / layout.REPORT_TABLES).glob("*.tex")}
    assert {"selector_ci_selector.tex", "selector_calibration_ci_selector.tex"} <= tables
    requests = len(pq.read_table(ci_run / layout.STUDY_DECISIONS.format(study="ci_selector")))
    assert f"Study `ci_selector` ({requests} selector request(s))" in section
    row = next(line for line in section.splitlines() if line.startswith("| a20_r1_v8 |"))
    assert row.startswith(f"| a20_r1_v8 | dart_s | joint: {requests} | 2 | {requests} |")
    assert "Wheel-spin audit" in section and "152.28" in section
    for table in calibration.TABLES:
        path = ci_run / layout.CALIBRATION_TABLE.format(study="ci_calibration", table=table)
        digest = provenance.read_provenance(path)["table_sha256"]
        assert f"| ci_calibration | {table} | {digest} |" in section


def test_selector_execution_section_for_ci_gate(ci_run):
    section = _section((ci_run / layout.REPORT).read_text(), "Selector execution")
    tables = {p.name for p in (ci_run / layout.REPORT_TABLES).glob("*.tex")}
    assert {"execution_ci_gate.tex", "execution_gate_ci_gate.tex"} <= tables
    runs = pq.read_table(ci_run / layout.STUDY_RUNS.format(study="ci_gate")).to_pandas()
    assert {"action_executed", "gate_decision", "stop_margin_m",
            "preset_done_before_fillet"} <= set(runs.columns)
    for arm in ("dart_gated", "dart_s_gated"):
        refused = runs[(runs["arm"] == arm) & (runs["condition"] == "a20_r1_v7_5")]
        median = f"{refused['stop_margin_m'].median():.2f}"
        assert (f"| a20_r1_v7_5 | {arm} | 2 | 2/2 | 0 | 0 | 2 | 2/2 | {median} |"
                in section), arm
        assert f"| a20_r1_v8_5 | {arm} | 2 | 2/2 | 2 | 0 | 0 | 0/0 |" in section, arm
    assert "| ci_tabletop_r1 | 20 | 7.5 | 0 | 2 | 0 | False |" in section
    assert "| ci_tabletop_r1 | 20 | 8.5 | 2 | 2 | 1 | True |" in section
    text = (ci_run / layout.REPORT).read_text()
    row = next(line for line in _section(text, "Paper claims").splitlines()
               if line.startswith("| [selector_execution](#claim-selector_execution) |"))
    assert "ci_gate/a20_r1_v7_5/dart_gated: 2/2 decisions" in row
    assert row.rstrip().endswith(f"| **{claims.DESCRIPTIVE}** |")
    detail = _section(text, "Claims in detail")
    assert "ci_gate/a20_r1_v7_5/dart_s_gated: 2/2 decisions" in detail   # ours, in full


def test_perturbation_audit_section_for_ci_calibration(ci_run):
    path = ci_run / layout.STUDY_PERTURBATION.format(study="ci_calibration")
    audit = pq.read_table(path).to_pandas()
    block = provenance.read_provenance(path)["perturbation_audit"]
    queries = 2 * len(block["angle_error_deg"]) * len(block["speed_error_mps"])
    assert len(audit) == queries
    section = _section((ci_run / layout.REPORT).read_text(), "Selector perturbation audit")
    assert f"Study `ci_calibration` ({queries} queries at 2 calibration point(s))" in section
    assert f"| queries | 3465 | {queries} |" in section
    assert f"| harmful flips | 66 | {int(audit['harmful'].sum())} |" in section
    tables = {p.name for p in (ci_run / layout.REPORT_TABLES).glob("*.tex")}
    assert {f"perturbation{part}_ci_calibration.tex"
            for part in ("", "_errors", "_conditions", "_invariance")} <= tables


def test_branch_fidelity_section_for_ci_calibration(ci_run):
    path = ci_run / layout.STUDY_BRANCH_FIDELITY.format(study="ci_calibration")
    audit = pq.read_table(path).to_pandas()
    # the suite: the midpoint 8 m/s, the two points, the two speed-boundary queries
    assert sorted(audit["kind"]) == ["boundary", "boundary", "calibration_point",
                                     "calibration_point", "interpolation"]
    assert "outcome_eligible" in provenance.read_provenance(path)
    section = _section((ci_run / layout.REPORT).read_text(), "Selector branch fidelity")
    assert f"Study `ci_calibration` ({len(audit)} queries)" in section
    decided = audit[audit["decided"]]
    matched = int(decided["match"].sum())
    assert ("No mismatch" in section) == (matched == len(decided))
    row = next(line for line in section.splitlines() if line.startswith("| interpolation |"))
    interpolation = audit[audit["kind"] == "interpolation"]
    assert row.startswith(f"| interpolation | 1 | {int(interpolation['match'].sum())}/"
                          f"{int(interpolation['decided'].sum())} |")
    tables = {p.name for p in (ci_run / layout.REPORT_TABLES).glob("*.tex")}
    assert {f"branch_fidelity{part}_ci_calibration.tex"
            for part in ("", "_kinds", "_queries")} <= tables


def test_every_contrast_appears_exactly_once(ci_run):
    section = _section((ci_run / layout.REPORT).read_text(), "Every contrast, every column")
    tex = (ci_run / layout.REPORT_TABLES / "contrasts.tex").read_text()
    ids = _contrast_ids(ci_run)
    assert ids
    header = next(line for line in section.splitlines() if line.startswith("| study | id |"))
    rows = [line for line in section.splitlines() if line.startswith("| ci_")]
    assert len(rows) == len(ids)
    for cid in ids:
        assert sum(f"| {cid} |" in line for line in rows) == 1, cid
        assert sum(cid.replace("_", r"\_") in line for line in tex.splitlines()) == 1, cid
        row = next(line for line in rows if f"| {cid} |" in line)
        assert row.count(" | ") == header.count(" | ")        # one cell per column


def test_claims_table_has_one_row_per_paper_claim_with_a_verdict(ci_run):
    paper = yaml.safe_load((ci_run / CI_PROTOCOL / "paper.yaml").read_text())["claims"]
    section = _section((ci_run / layout.REPORT).read_text(), "Paper claims")
    lines = section.splitlines()
    header = next(line for line in lines if line.startswith("| claim |"))
    columns = [c.strip() for c in header.strip("|").split("|")]
    rows = [[_cell_text(c) for c in line.strip("|").split(" | ")]
            for line in lines[lines.index(header) + 2:] if line.startswith("| ")]
    assert [r[0] for r in rows] == [c["id"] for c in paper]
    assert all(f"[{c['id']}](#claim-{c['id']})" in section for c in paper)   # linked
    verdicts = {r[0]: r[columns.index("verdict")] for r in rows}
    assert set(verdicts.values()) <= set(claims.VERDICTS)
    assert verdicts["static_pitch"] == claims.DESCRIPTIVE            # ci_static has nose_up
    assert verdicts["boundary_40_13"] == claims.NOT_RUN
    assert verdicts["branch_fidelity"] == claims.DESCRIPTIVE         # ci_calibration's audit


def test_html_is_self_contained(ci_run):
    page = (ci_run / layout.REPORT_HTML).read_text()
    assert not re.search(r"https?://|<link|<script|@import|url\(", page)
    sources = re.findall(r'src="([^"]*)"', page)
    figures = list((ci_run / layout.REPORT_FIGURES).glob("*.png"))
    assert len(sources) == len(figures) > 0     # every figure embedded, nothing linked
    assert all(s.startswith("data:image/png;base64,") for s in sources)
    assert all(cid in page for cid in _contrast_ids(ci_run))


def test_snakemake_report_with_captions(ci_run):
    snakemake(ci_run, "--report", "results/report/snakemake.html")
    page = (ci_run / "results" / "report" / "snakemake.html").read_text()
    assert "outcome_rates" in page and "Wilson" in page


def test_snakemake_report_has_replays_figures_and_tables_with_captions(ci_run, tmp_path):
    target = tmp_path / "snakemake.zip"
    snakemake(ci_run, "--report", str(target))
    with zipfile.ZipFile(target) as archive:
        page = archive.read("snakemake/report.html").decode()
        members = {name: archive.read(name) for name in archive.namelist()}
    results, categories = _report_script(page, "results"), _report_script(page, "categories")
    assert set(categories) == {"Report", "Tables", "Figures", "Replays"}
    assert all(_text(entry["caption"]) for entry in results.values())   # every one captioned

    # the replay strip: its own category and study subcategory, labels, the PNG, a caption
    entry = replays.entries(ci_protocol(ci_run))[0]
    path = replays.path_of(entry)
    assert categories["Replays"] == {"ci_selector": [path]}
    replay = results[path]
    assert replay["job_properties"]["rule"] == "replay"
    assert replay["labels"] == {"condition": "a20_r1_v8", "session": 1, "pair": 1,
                                "arms": "dart, dart_s"}
    assert members[f"snakemake/{replay['data_uri']}"] == (ci_run / path).read_bytes()
    caption = _text(replay["caption"])
    for part in ("Replay of study ci_selector, condition a20_r1_v8, session 1, pair 1",
                 "re-simulated from the session spec results/specs/study=ci_selector/",
                 "verified against the recorded events of the run table "
                 "results/ci_selector/runs.parquet", "TinyRenderer", "protocol profile ci"):
        assert part in caption, part

    # report.md and report.html
    assert set(categories["Report"]["Reviewer report"]) == {layout.REPORT, layout.REPORT_HTML}
    assert "reviewer-facing report of protocol profile ci" in _text(
        results[layout.REPORT]["caption"])
    assert results[layout.REPORT]["labels"] == {"format": "Markdown"}

    # figures: every drawn figure but the replay copies, each naming its paper figure
    figures = [p for sub in categories["Figures"].values() for p in sub]
    drawn = {p.stem for p in (ci_run / layout.REPORT_FIGURES).glob("*.png")}
    assert {Path(p).stem for p in figures} == {n for n in drawn if not n.startswith("replay_")}
    paper = {spec.name: spec.paper for spec in FIGURES}
    for figure in figures:
        name = Path(figure).stem
        assert results[figure]["labels"] == {"figure": name, "paper": paper[name]}
        assert f"Figure {name}, the analogue of paper {paper[name]}:" in _text(
            results[figure]["caption"])
    assert "Wilson 95 % interval" in _text(
        results[f"{layout.REPORT_FIGURES}/outcome_rates.png"]["caption"])

    # tables: every .tex, in a subcategory, captioned with its paper counterpart or none
    tables = {p: sub for sub, paths in categories["Tables"].items() for p in paths}
    assert {Path(p).name for p in tables} == {
        p.name for p in (ci_run / layout.REPORT_TABLES).glob("*.tex")}
    assert tables[f"{layout.REPORT_TABLES}/static_authority_ci_static.tex"] == "Static authority"
    for table, sub in tables.items():
        labels, caption = results[table]["labels"], _text(results[table]["caption"])
        assert sub != "Other tables" and labels["table"] == Path(table).name, table
        assert caption.startswith(f"Table {Path(table).name}:"), table
        assert ("No paper counterpart" in caption if labels["paper"] == "-"
                else labels["paper"] in caption), table
    assert results[f"{layout.REPORT_TABLES}/static_authority_ci_static.tex"]["labels"][
        "paper"] == "Table I"


def test_replay_is_drawn_verified_and_in_the_report(ci_run):
    proto = ci_protocol(ci_run)
    entries = replays.entries(proto)
    assert [(e.study, e.arms) for e in entries] == [("ci_selector", ("dart", "dart_s"))]
    path = ci_run / replays.path_of(entries[0])
    assert path.read_bytes()[:4] == b"\x89PNG"
    log = (ci_run / layout.LOGS / "replay" / "ci_selector" / "a20_r1_v8_s1_p1.log").read_text()
    assert log.count("replay matches the record") == 2
    section = _section((ci_run / layout.REPORT).read_text(), "Replays")
    assert "figures/replay_ci_selector_a20_r1_v8_s1_p1.png" in section
    assert "session 1, pair 1: arms dart, dart_s" in section
    assert "verified against the recorded events" in section
    html = (ci_run / layout.REPORT_HTML).read_text()
    replay_html = html.split('<h2 id="replays">Replays</h2>')[1].split("<h2")[0]
    assert replay_html.count('src="data:image/png;base64,') == 1


def test_the_report_reads_in_a_browser(ci_run):
    """Headless Chromium at 1400 x 900: the verdict counts and the claims table start on the
    first screen, no table is wider than the page, every anchor resolves and every image
    loads; a screenshot of the first screen is written beside the report."""
    if not browser.CHROMIUM.exists():
        pytest.skip(f"no Chromium at {browser.CHROMIUM}: `apt-get install chromium` "
                    "(.ci/run installs it where it can)")
    page = ci_run / layout.REPORT_HTML
    check = browser.check_page(page, 1400, 900, first_screen=("#verdicts", "#claims"))
    assert check.problems() == []
    assert all(p.found and p.in_first_screen for p in check.first_screen)
    assert check.table_count > 10 and not check.scrolls_sideways
    shot = browser.screenshot(page, ci_run / layout.REPORT_DIR / "first_screen.png", 1400, 900)
    assert shot.read_bytes()[:4] == b"\x89PNG"


def test_markdown_and_html_carry_the_same_claims_and_anchors(ci_run):
    """One document model: every claim's verdict and every anchor of the HTML are in the
    Markdown too."""
    text = (ci_run / layout.REPORT).read_text()
    page = (ci_run / layout.REPORT_HTML).read_text()
    anchors = re.findall(r' id="([^"]+)"', page)
    assert len(anchors) == len(set(anchors)) > 30
    assert all(f'<a id="{a}"></a>' in text for a in anchors)
    for href in re.findall(r'href="#([^"]+)"', page):
        assert href in anchors, href
