"""The report's document model and its reader-facing views (pipeline/report/): one set of
blocks rendered to Markdown and HTML alike, badges and links in cells, the contents, the
anchors, display units, gate badges, verdict counts and the forest-plot rows."""

import math

import pandas as pd
import pytest

from pipeline.report import paper_values
from pipeline.report.build import check_anchors, code_text
from pipeline.report.render import figure_data, html, latex, markdown
from pipeline.report.render.document import (
    Badge,
    Contents,
    Disclosure,
    Heading,
    Link,
    Table,
    Text,
    first_sentence,
    slug,
    with_contents,
)
from pipeline.report.sections import claims, contrasts


def _row(**overrides) -> dict:
    """An effects row of a confirmatory two-arm contrast on a radian endpoint."""
    row = {"study": "s", "id": "x", "family": "f", "status": "confirmatory",
           "endpoint": "takeoff_pitch_rad",
           "binary": False, "effect": math.radians(3.0), "ci_low": math.radians(2.0),
           "ci_high": math.radians(4.0), "mean_a": 0.1, "mean_b": 0.05, "p_raw": 0.01,
           "p_holm": 0.02, "gates_pass": True, "claim_passes": True, "note": "",
           "n_sessions": 8, "n_pairs": 24, "k_by_arm": [], "arms": ["a", "b"],
           "weights": [1.0, -1.0], "conditions": [], "condition": "c", "term_studies": [],
           "arm_a": "a", "arm_b": "b"}
    row.update({g: True for g in contrasts.GATES})
    row.update(overrides)
    return row


def test_one_set_of_blocks_renders_badges_links_anchors_and_disclosures_alike():
    frame = pd.DataFrame([{"claim": Link("c1", "#claim-c1"),
                           "verdict": Badge("reproduced", "pass", "every gate")}])
    blocks = with_contents([Heading(1, "Report", "top"), Contents(),
                            Heading(2, "Paper claims", "paper-claims"),
                            Table(frame, anchor="claims"),
                            Heading(3, "c1", "claim-c1"),
                            Disclosure("Short.", "Short. And the rest."),
                            Text("see [the claims](#paper-claims)")])
    page = html.render(blocks, base=".", title="t")
    text = markdown.render(blocks)
    assert '<h2 id="paper-claims">' in page and '<table id="claims">' in page
    assert '<a href="#claim-c1">c1</a>' in page
    assert '<span class="badge pass" title="every gate">reproduced</span>' in page
    assert "<details><summary>Short.</summary><p>Short. And the rest.</p></details>" in page
    assert '<a href="#paper-claims">the claims</a>' in page
    assert '<nav class="contents"><ul><li><a href="#paper-claims">Paper claims</a>' in page
    assert "| [c1](#claim-c1) | **reproduced** (every gate) |" in text
    assert '<a id="claim-c1"></a>\n### c1' in text and "- [Paper claims](#paper-claims)" in text
    # LaTeX cells are the plain text of the same cells
    assert "c1 & reproduced (every gate)" in latex.tabular(frame, "claims", "claims")


def test_contents_lists_the_headings_of_the_chosen_levels_in_order():
    blocks = with_contents([Contents(), Heading(2, "A b"), Heading(3, "sub"), Heading(2, "C")])
    assert blocks[0].entries == ((2, "A b", "a-b"), (2, "C", "c"))
    assert slug("Design check (minimum p)") == "design-check-minimum-p"


def test_two_blocks_with_one_anchor_are_refused():
    with pytest.raises(ValueError, match="anchor 'x'"):
        check_anchors([Heading(2, "x"), Table(pd.DataFrame(), anchor="x")])
    check_anchors([Heading(2, "x"), Table(pd.DataFrame(), anchor="y"), Heading(3, "z")])


def test_badge_tone_must_be_known():
    with pytest.raises(ValueError, match="tone"):
        Badge("x", "green")


def test_first_sentence_and_code_text():
    assert first_sentence("Re-frozen. Because of x.") == "Re-frozen."
    assert first_sentence("One line without a stop") == "One line without a stop"
    assert code_text({"git_commit": "0123456789abcdef", "git_dirty": True}) == \
        "commit `0123456789ab` + local changes"
    assert code_text({"git_commit": None, "git_dirty": None}) == "not from a git checkout"


def test_effects_are_shown_in_display_units():
    r = _row()
    assert contrasts.effect_text(r) == "+3 deg [+2, +4]"
    assert contrasts.scaled(r, "mean_a") == pytest.approx(math.degrees(0.1))
    rate = _row(endpoint="takeoff_pitch_rate_radps")
    assert contrasts.effect_text(rate) == "+3 deg/s [+2, +4]"
    binary = _row(endpoint="post_touchdown_ok", binary=True, effect=0.417, ci_low=0.125,
                  ci_high=0.708)
    assert contrasts.effect_text(binary) == "+0.42 Δp [+0.12, +0.71]"
    view = contrasts.contrast_rows(pd.DataFrame([_row(wilson_a_low=None, wilson_a_high=None,
                                                      wilson_b_low=None, wilson_b_high=None,
                                                      alternative="greater", test="t",
                                                      loso=True)]))
    assert view.loc[0, "unit"] == "deg" and view.loc[0, "effect"] == pytest.approx(3.0)
    assert view.loc[0, "cluster CI"] == "[2, 4]"


def test_a_failed_gate_is_named_in_its_badge_and_a_not_run_row_is_not_run():
    failing = _row(gates_pass=False, claim_passes=False, gate_loso=False, gate_timebase=False)
    badge = contrasts.gate_badge(failing)
    assert (badge.text, badge.tone) == ("fail", "fail")
    assert badge.note.startswith("timebase: ") and "; loso: " in badge.note
    assert contrasts.gate_badge(_row()) == Badge("pass", "pass")
    assert contrasts.gate_badge(_row(gates_pass=None)).text == "n/a"
    skipped = _row(note="not run: no boundary", gates_pass=False, claim_passes=False,
                   effect=math.nan, ci_low=math.nan, ci_high=math.nan)
    assert contrasts.gate_badge(skipped).text == contrasts.claim_badge(skipped).text == \
        "not run"
    compact = contrasts.compact_rows(pd.DataFrame([failing, skipped]))
    assert list(compact.columns) == ["id", "status", "condition", "contrast", "endpoint",
                                     "effect [cluster CI]", "k/n", "S", "p raw", "p Holm",
                                     "gates", "claim"]
    assert compact.loc[0, "effect [cluster CI]"] == "+3 deg [+2, +4]"
    assert compact.loc[1, "effect [cluster CI]"] == "not run: no boundary"


def test_verdict_counts_group_every_reproduced_verdict():
    table = pd.DataFrame({"verdict": [claims.REPRODUCED, claims.AT_LOCATED,
                                      claims.NOT_REPRODUCED, claims.DESCRIPTIVE,
                                      claims.NOT_RUN, claims.NOT_RUN]})
    assert claims.verdict_counts(table) == {"reproduced": 2, "not reproduced": 1,
                                            "descriptive": 1, "not run": 2}


def test_forest_rows_carry_the_paper_value_in_our_unit():
    """The boundary contrast at 40 deg / 13 m/s: the paper's +1.00 difference of
    proportions beside ours; a descriptive row without a paper value gets NaN; a row of
    another status is left out."""
    paper = paper_values.paper_effect("bd_ok_dart_s_vs_dart_a40_v13")
    assert paper is not None and paper.value == pytest.approx(1.0)
    rows = pd.DataFrame([
        _row(id="bd_ok_dart_s_vs_dart_a40_v13", endpoint="post_touchdown_ok", binary=True,
             effect=0.0, ci_low=0.0, ci_high=0.0, p_holm=1.0),
        _row(id="no_paper_value", status="descriptive"),
        _row(id="audit_row", status="audit"),
    ])
    forest = figure_data.forest_rows(rows, alpha=0.05)
    assert forest["id"].tolist() == ["bd_ok_dart_s_vs_dart_a40_v13", "no_paper_value"]
    first, second = forest.to_dict("records")
    assert first["unit"] == contrasts.PROPORTION and first["paper_value"] == 1.0
    assert not first["significant"] and second["significant"]
    assert second["effect"] == pytest.approx(3.0) and math.isnan(second["paper_value"])
