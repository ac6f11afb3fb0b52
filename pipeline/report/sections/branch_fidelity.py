"""Selector branch fidelity of each calibration study with the audit (branch_fidelity.parquet;
``pipeline.branch_fidelity``, ``pipeline.branch_spec``; paper Sec. V after Table I).

Per study the report prints the branch categories beside the paper's ("the prespecified
selector executes all 48 positive interpolation branches, all 24 negative branches, and
all 24 uncertainty-boundary abstentions as specified. The realized interval audit accepts
42/48 positive selected actions"), per kind of query the count, matched k/n, undecided
queries and the specified and observed branches, the mismatches with their point and
reasons (or that there are none) and every query. A category or kind without a query is
said so, with the reason, not left out.
"""

from collections.abc import Mapping

import pandas as pd

from pipeline.audits import branch_fidelity, branch_spec
from pipeline.report.render.document import Heading, Text
from pipeline.report.sections.decisions import tally

PAPER = {"positive interpolation": "48/48", "positive at a calibration point": "not stated",
         "negative": "24/24", "uncertainty-boundary abstention": "24/24"}
"""The paper's counts of branches executed as specified, per category."""
PAPER_REALIZED = "42/48"
EMPTY_KIND = {
    "interpolation": "no class and designed angle has two calibrated speeds",
    "calibration_point": "the study has no calibration point",
    "boundary": "no support-box edge with a positive bound and a non-degenerate range",
}
"""Why a kind of the suite has no query (pipeline/audits/branch_fidelity.py)."""
DEFINITIONS = (
    "Each query is one DART-S decision (`sim.control.latch.decide`, as in the perturbation "
    "audit) at a latch estimate of the suite, compared with the branch that "
    "`pipeline/audits/branch_spec.py` specifies from the calibration tables without calling the "
    "selector; no simulation. Suite (our rules, fixed in the protocol; the paper does not "
    "say where its queries lie): *interpolation* queries midway in speed between adjacent "
    "calibrated speeds at a designed angle; *calibration_point* queries at the points; "
    "*boundary* queries moved inside a support-box edge by `boundary_inset` x the bound, "
    "so the error box crosses the edge. Specification (our reading of paper Sec. III-C "
    "with docs/selector.md §4-§6): a preset is deployable at a point of the error box "
    "(nominal and four corners) iff the n-safeguard passes, CalMap supports it (class "
    "box and radius), its nearest outcome evidence is eligible within the radius, and the "
    "natural state is outside F_int while natural plus the preset's CalMap shift is "
    "inside; specified branch: *preset* if the same single preset is deployable at every "
    "box point, *fallback* (negative) if none is deployable anywhere, a point lacks a "
    "natural-state prediction or the run-up is rough, *abstain* (neutral + DART) if the "
    "box is not uniform, *undecided* if two presets are deployable at a point (the paper "
    "states no preference). Observed class: preset; abstain = fallback with "
    "`corners_disagree`; fallback = any other neutral + DART. A query matches iff it is "
    "decided and the class and ground action agree; undecided queries are counted, not "
    "judged.")


def _no_query_reason(provenance: Mapping) -> str:
    counts = provenance["outcome_eligible"]
    if counts["eligible"] == 0:
        return (f"no query: none of the {counts['rows']} outcome rows of the calibration is "
                "eligible (no preset is outcome-eligible at any calibration point), so no "
                "box point has a deployable preset")
    return "no query of the suite is specified so"


def comparison(frame: pd.DataFrame, provenance: Mapping) -> pd.DataFrame:
    """Per branch category: the paper's count, ours (matched/queries, or why none), and
    the realized interval audit the query-only audit does not run."""
    rows = []
    for cat in branch_fidelity.categories(frame):
        ours = (f"{cat.matched}/{cat.queries}" if cat.queries
                else _no_query_reason(provenance))
        rows.append((f"{cat.name} branches as specified", PAPER[cat.name], ours))
    undecided = int((frame["expected_branch"] == branch_spec.UNDECIDED).sum())
    rows += [("undecided queries (two deployable presets at a box point)", "-",
              str(undecided)),
             ("realized interval audit accepts positive selected actions", PAPER_REALIZED,
              "not run: the audit is query-only (no simulation at the queries)")]
    return pd.DataFrame(rows, columns=["quantity", "paper", "ours"])


def kind_rows(frame: pd.DataFrame) -> pd.DataFrame:
    """Per kind of the suite (every kind, empty ones included): queries, matched k/n over
    the decided queries, undecided, and the specified and observed branches tallied."""
    rows = []
    for kind in branch_fidelity.KINDS:
        part = frame[frame["kind"] == kind]
        decided = int(part["decided"].sum())
        rows.append({"kind": kind, "queries": len(part),
                     "matched": f"{int(part['match'].sum())}/{decided}",
                     "undecided": len(part) - decided,
                     "expected": tally(part["expected_branch"]),
                     "observed": tally(part["observed_branch"])})
    return pd.DataFrame(rows)


MISMATCH_COLUMNS = ["kind", "condition", "angle_deg", "speed_mps", "expected_branch",
                    "expected_action", "expected_reason", "observed_branch", "action",
                    "reason", "expected_points"]
QUERY_COLUMNS = ["kind", "condition", "angle_deg", "speed_mps", "expected_branch",
                 "expected_action", "observed_branch", "action", "reason", "match"]


def _selector_text(provenance: Mapping) -> str:
    block = provenance["branch_fidelity"]
    params = block.get("params")
    hashes = ", ".join(f"{t} `{h}`" for t, h in provenance["calibration"]["sha256"].items())
    return (f"Selector: controller `{block['controller']}`"
            + (f" with params {params}" if params else "")
            + f"; boundary inset {block['boundary_inset']:g}; calibration tables (sha256) "
            + hashes + ".")


def section(audits: Mapping, table) -> list:
    """Report blocks of the branch-fidelity section: per calibration study with the audit
    (``audits`` maps study id to ``inputs.QueryAudit``) the comparison with the paper,
    the per-kind table, the mismatches and every query; ``table(frame, name, caption)``
    writes one table. Empty without audits."""
    if not audits:
        return []
    blocks: list = [Heading(2, "Selector branch fidelity"), Text(DEFINITIONS)]
    for study_id, data in audits.items():
        frame = data.frame
        kinds = kind_rows(frame)
        empty = [f" Kind `{k}` has no query ({EMPTY_KIND[k]})."
                 for k, n in zip(kinds["kind"], kinds["queries"], strict=True) if n == 0]
        wrong = branch_fidelity.mismatches(frame)
        blocks += [
            Text(f"Study `{study_id}` ({len(frame)} queries). {_selector_text(data.provenance)}"
                 + "".join(empty)
                 + " The paper's counts are for its own suite and calibration."),
            table(comparison(frame, data.provenance), f"branch_fidelity_{study_id}",
                  f"Branch fidelity of {study_id} beside the paper"),
            table(kinds, f"branch_fidelity_kinds_{study_id}",
                  f"Queries, matches and branches per kind of query, {study_id}")]
        if len(wrong):
            blocks.append(table(wrong[MISMATCH_COLUMNS], f"branch_fidelity_mismatches_{study_id}",
                                f"Queries whose observed branch differs from the specified "
                                f"one, {study_id}"))
        else:
            blocks.append(Text("No mismatch: every decided query took its specified branch "
                               "and ground action."))
        blocks.append(table(frame[QUERY_COLUMNS], f"branch_fidelity_queries_{study_id}",
                            f"Every query: specified and observed branch, {study_id}"))
    return blocks
