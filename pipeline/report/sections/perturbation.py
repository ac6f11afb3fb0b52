"""Selector perturbation audit of each calibration study with an audit (perturbation.parquet;
``pipeline.perturbation``; paper Sec. V after Table I).

Per study the report prints the audit's counts beside the paper's ("3465 queries at 21
calibrated conditions, decisions invariant within ±0.5°/±0.2 m/s and through ±2.5° angle
error, all 66 harmful flips at the timed condition for speed error ≥ 0.25 m/s"), the
flips and harmful flips per (angle error, speed error) and per condition, and the
invariance region. The paper's numbers are for its 21-condition calibration
(``calibration_full`` here); another study's audit has other conditions.
"""

from collections.abc import Mapping

import pandas as pd

from pipeline.audits import perturbation
from pipeline.report.render.document import Heading, Text
from pipeline.report.sections.decisions import tally

PAPER_QUERIES, PAPER_CONDITIONS, PAPER_HARMFUL = 3465, 21, 66
#: the paper's invariance statements: (|angle error| bound deg, |speed error| bound m/s)
PAPER_BOX, PAPER_ANGLE_ONLY = (0.5, 0.2), (2.5, 0.0)
PAPER_HARMFUL_SPEED = 0.25
DEFINITIONS = (
    "Each query is one DART-S decision (`sim.control.latch.decide`: baseline prediction at "
    "the five points, then `selector.select`) at a calibration point (true designed angle "
    "and commanded speed) with the angle and speed estimates off by the query's errors "
    "(estimate minus truth, the selector's `angle_estimate_offset_deg` / "
    "`speed_estimate_offset_mps`); no simulation. Definitions (ours; the paper gives none): "
    "a *flip* is a query whose ground action (neutral, static, timed) differs from the "
    "error-free decision at the same point; a *harmful* flip is a flip to a preset that "
    "the calibration outcome table does not make eligible at the true point (a flip to "
    "neutral, i.e. abstaining to DART, the outcome table's reference arm, is never "
    "harmful). Invariance region: for each |angle error| bound A of the grid, the largest "
    "grid |speed error| bound V such that no query with |angle error| <= A and |speed "
    "error| <= V flips (empty: a query at the smallest |speed error| flips). "
    "`pipeline/audits/perturbation.py`.")


def _verdict(value: bool | None) -> str:
    return {True: "yes", False: "no", None: "not in the grid"}[value]


def comparison(frame: pd.DataFrame, summary: perturbation.AuditSummary) -> pd.DataFrame:
    """The audit's counts and invariance statements beside the paper's."""
    harmful = frame[frame["harmful"]]
    smallest = harmful["speed_error_mps"].abs().min() if len(harmful) else None
    where = harmful.groupby(["condition", "reference_action"], sort=False).size()
    rows = [
        ("queries", PAPER_QUERIES, summary.queries),
        ("calibrated conditions", PAPER_CONDITIONS, summary.conditions),
        ("queries per condition", PAPER_QUERIES // PAPER_CONDITIONS,
         summary.queries // summary.conditions),
        ("decision flips", "not stated", summary.flips),
        ("harmful flips", PAPER_HARMFUL, summary.harmful),
        (f"no flip for |angle error| <= {PAPER_BOX[0]:g} deg and |speed error| <= "
         f"{PAPER_BOX[1]:g} m/s", "yes", _verdict(perturbation.no_flip_within(frame,
                                                                               *PAPER_BOX))),
        (f"no flip for |angle error| <= {PAPER_ANGLE_ONLY[0]:g} deg at zero speed error",
         "yes", _verdict(perturbation.no_flip_within(frame, *PAPER_ANGLE_ONLY))),
        ("smallest |speed error| of a harmful flip (m/s)",
         f">= {PAPER_HARMFUL_SPEED:g} (all harmful flips)",
         "-" if smallest is None else f"{smallest:g}"),
        ("conditions with a harmful flip (reference action: harmful flips)",
         "the timed condition (all 66)",
         ", ".join(f"{c} ({a}: {n})" for (c, a), n in where.items()) or "-"),
    ]
    return pd.DataFrame([(q, str(p), str(o)) for q, p, o in rows],
                        columns=["quantity", "paper", "ours"])


def _signed(value: float) -> str:
    return f"{value:+g}" if value else "0"


def error_matrix(by_error: pd.DataFrame) -> pd.DataFrame:
    """Flips/harmful flips per angle error (rows) and speed error (columns, m/s)."""
    cells = by_error.assign(cell=[f"{f}/{h}" for f, h in zip(by_error["flips"],
                                                           by_error["harmful"], strict=True)])
    matrix = cells.pivot(index="angle_error_deg", columns="speed_error_mps", values="cell")
    matrix.columns = [_signed(v) for v in matrix.columns]
    matrix.index = [_signed(v) for v in matrix.index]
    return matrix.rename_axis("angle error (deg) \\ speed error (m/s)").reset_index()


def condition_rows(frame: pd.DataFrame, by_condition: pd.DataFrame) -> pd.DataFrame:
    """Per condition: the true point, the reference decision, queries, flips, harmful
    flips and the actions flipped to."""
    flips = frame[frame["flipped"]]
    flipped_to = {c: tally(g["action"]) for c, g in flips.groupby("condition", sort=False)}
    return by_condition.assign(flipped_to=by_condition["condition"].map(flipped_to)
                               .fillna("-"))


def invariance_rows(boxes: tuple[perturbation.InvarianceBox, ...]) -> pd.DataFrame:
    """The invariance region as a table: |angle error| bound, largest |speed error|
    bound without a flip (empty: none)."""
    return pd.DataFrame([{"angle_error_bound_deg": b.angle_bound_deg,
                          "speed_error_bound_mps": b.speed_bound_mps} for b in boxes])


def _selector_text(provenance: Mapping) -> str:
    block = provenance["perturbation_audit"]
    params = block.get("params")
    hashes = ", ".join(f"{t} `{h}`" for t, h in
                       provenance["calibration"]["sha256"].items())
    return (f"Selector: controller `{block['controller']}`"
            + (f" with params {params}" if params else "")
            + f"; grid {len(block['angle_error_deg'])} angle errors x "
              f"{len(block['speed_error_mps'])} speed errors; calibration tables (sha256) "
            + hashes + ".")


def section(audits: Mapping, table) -> list:
    """Report blocks of the perturbation-audit section: per calibration study with an
    audit (``audits`` maps study id to ``inputs.QueryAudit``) the comparison with
    the paper, the per-error matrix, the per-condition table and the invariance region;
    ``table(frame, name, caption)`` writes one table. Empty without audits."""
    if not audits:
        return []
    blocks: list = [Heading(2, "Selector perturbation audit"), Text(DEFINITIONS)]
    for study_id, data in audits.items():
        summary = perturbation.summarize(data.frame)
        blocks += [
            Text(f"Study `{study_id}` ({summary.queries} queries at {summary.conditions} "
                 f"calibration point(s)). {_selector_text(data.provenance)} The paper's "
                 f"numbers are for its 21 calibrated conditions."),
            table(comparison(data.frame, summary), f"perturbation_{study_id}",
                  f"Perturbation audit of {study_id} beside the paper"),
            table(error_matrix(summary.by_error), f"perturbation_errors_{study_id}",
                  f"Flips/harmful flips per angle and speed error, {study_id}"),
            table(condition_rows(data.frame, summary.by_condition),
                  f"perturbation_conditions_{study_id}",
                  f"Flips and harmful flips per calibration point, {study_id}"),
            table(invariance_rows(summary.invariance), f"perturbation_invariance_{study_id}",
                  f"Invariance region (largest flip-free symmetric boxes), {study_id}")]
    return blocks
