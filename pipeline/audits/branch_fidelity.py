"""Selector branch-fidelity audit of a calibration study (paper Sec. V-C after Table I:
branch fidelity over positive, negative and boundary branches; docs/selector.md, audits).

Quantity: for every query of a suite placed on the study's calibration points by the fixed
rules below, the branch the audited DART-S selector takes (*observed*: ``latch.decide``
through ``perturbation.decide``, the query's estimate set by the estimate offsets, the
selector completed as the perturbation audit completes it) against the branch
pipeline/audits/branch_spec.py *specifies* from the study's calmap, outcome and baseline tables
(*expected*), and whether they match. Selector queries, no simulation.

Suite (OUR rules, fixed in the protocol before any data: the paper reports 48 positive, 24
negative and 24 uncertainty-boundary branches without saying where its queries lie). From
the study's calibration points (class, designed angle, commanded speed: the protocol's
conditions, not the data) and the audited selector's bounds δα, δv:

- ``calibration_point``: every point itself;
- ``interpolation``: per class and designed angle, the midpoint in speed of every two
  adjacent calibrated speeds. No midway-angle query: the baseline does not interpolate
  across ramp geometries (docs/selector.md, baseline prediction table) and a midway angle of
  the 5° grid has two equally near calibrated angles, so it is a fallback by construction,
  not an interpolation;
- ``boundary``: for every point on an edge of its class's support box (the angle and speed
  ranges of the class's points) and each such edge with a positive bound and a
  non-degenerate range, the point moved inward across that edge by ``boundary_inset`` x
  the bound (α̂ = α ∓ inset·δα at the point's speed, or v̂ = v ∓ inset·δv at its angle):
  the error box then reaches (1 − inset) x the bound beyond the edge.

A query is anchored at a calibration point (the lower speed of a midpoint), whose latch
state (terrain angle, lip radius, roughness) it uses, with estimate offsets = query −
anchor.

*Observed branch class* of a decision: ``preset`` (branch preset); ``abstain`` (branch
fallback, reason ``corners_disagree``: the five points disagree); ``fallback`` (any other
neutral + DART: ``no_qualified_candidate``, ``baseline_unsupported``, ``rough_runup``);
else the branch itself (``forced``). A query *matches* iff its specified branch is decided
and equals the observed class with the same ground action; an ``undecided`` query is
counted as such, never as a match or a mismatch.
"""

import itertools
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

import provenance
from pipeline.audits import branch_spec, perturbation
from pipeline.audits.perturbation import AuditPoint, QueryDecision
from pipeline.protocol.errors import ProtocolError
from pipeline.sessions import embedding

KEY = "branch_fidelity"
"""The calibration block: ``calibration.branch_fidelity``."""
KINDS = ("interpolation", "calibration_point", "boundary")
COLUMNS = ("kind", "condition", "profile_class", "angle_deg", "speed_mps",
           "angle_offset_deg", "speed_offset_mps", "expected_branch", "expected_action",
           "expected_reason", "expected_points", "observed_branch", "action", "branch",
           "reason", "decided", "match")
"""Columns of branch_fidelity.parquet, one row per query: the kind, the anchor condition,
the query's estimate (α̂ deg, v̂ m/s) and offsets from the anchor, the specified branch
(``branch_spec.Expected``), the observed class and the decision, ``decided``, ``match``."""


@dataclass(frozen=True)
class SuiteQuery:
    """One query of the suite: its kind, its anchor and the intended estimate (deg, m/s)."""

    kind: str
    anchor: AuditPoint
    angle_deg: float
    speed_mps: float


def _interpolation(points: tuple[AuditPoint, ...]) -> list[SuiteQuery]:
    lines: dict[tuple[str, float], list[AuditPoint]] = {}
    for p in points:
        lines.setdefault((p.profile_class, p.angle_deg), []).append(p)
    return [SuiteQuery("interpolation", low, low.angle_deg, (low.speed_mps + high.speed_mps) / 2)
            for line in lines.values()
            for low, high in itertools.pairwise(sorted(line, key=lambda p: p.speed_mps))]


def _inward(value: float, values: list[float], bound: float, inset: float) -> list[float]:
    """``value`` moved inward by ``inset`` x ``bound`` from each edge of the range of
    ``values`` it lies on (none for a zero bound or a degenerate range)."""
    low, high = min(values), max(values)
    if bound <= 0 or low == high:
        return []
    return [edge + sign * inset * bound for edge, sign in ((low, 1.0), (high, -1.0))
            if value == edge]


def _boundary(points: tuple[AuditPoint, ...], inset: float) -> list[SuiteQuery]:
    out = []
    for p in points:
        cls = [q for q in points if q.profile_class == p.profile_class]
        out += [SuiteQuery("boundary", p, a, p.speed_mps) for a in _inward(
            p.angle_deg, [q.angle_deg for q in cls], p.config.angle_err_deg, inset)]
        out += [SuiteQuery("boundary", p, p.angle_deg, v) for v in _inward(
            p.speed_mps, [q.speed_mps for q in cls], p.config.speed_err_mps, inset)]
    return out


def suite(points: tuple[AuditPoint, ...], inset: float) -> tuple[SuiteQuery, ...]:
    """The query suite of a calibration study's points (module docstring), in the order
    interpolation, calibration points, boundary."""
    return (*_interpolation(points),
            *(SuiteQuery("calibration_point", p, p.angle_deg, p.speed_mps) for p in points),
            *_boundary(points, inset))


def observed_branch(decision: QueryDecision) -> str:
    """The observed branch class of a decision (module docstring)."""
    if decision.branch == "fallback":
        return (branch_spec.ABSTAIN if decision.reason == "corners_disagree"
                else branch_spec.FALLBACK)
    return decision.branch


def audit(queries: tuple[SuiteQuery, ...],
          decide: Callable[[AuditPoint, float, float], QueryDecision] = perturbation.decide
          ) -> pd.DataFrame:
    """One row per query (:data:`COLUMNS`): the specified branch against the decision
    ``decide(anchor, angle offset, speed offset)`` (the audited selector; a test may pass
    another)."""
    rows = []
    for q in queries:
        latch = q.anchor.latch
        angle_offset = q.angle_deg - latch.angle_deg
        speed_offset = q.speed_mps - latch.planned_speed_mps
        # the estimate exactly as latch.decide forms it
        estimate = branch_spec.Query(
            q.anchor.profile_class, latch.angle_deg + angle_offset,
            latch.planned_speed_mps + speed_offset,
            float("inf") if latch.lip_radius_m is None else latch.lip_radius_m, latch.rough)
        expected = branch_spec.expected_branch(q.anchor.config, estimate)
        decision = decide(q.anchor, angle_offset, speed_offset)
        observed = observed_branch(decision)
        decided = expected.branch != branch_spec.UNDECIDED
        rows.append({
            "kind": q.kind, "condition": q.anchor.condition,
            "profile_class": q.anchor.profile_class, "angle_deg": estimate.angle_deg,
            "speed_mps": estimate.speed_mps, "angle_offset_deg": angle_offset,
            "speed_offset_mps": speed_offset, "expected_branch": expected.branch,
            "expected_action": expected.action, "expected_reason": expected.reason,
            "expected_points": expected.points, "observed_branch": observed,
            "action": decision.action, "branch": decision.branch, "reason": decision.reason,
            "decided": decided,
            "match": decided and (expected.branch, expected.action) == (observed,
                                                                        decision.action)})
    return pd.DataFrame(rows, columns=list(COLUMNS))


def eligible_rows(outcome_rows: list[dict]) -> dict[str, int]:
    """How many rows of a calibration study's outcome table are ``eligible`` (a preset
    outcome-eligible at its calibration point), of how many: without one, no query can
    have a deployable preset (provenance of branch_fidelity.parquet)."""
    return {"eligible": sum(bool(r["eligible"]) for r in outcome_rows),
            "rows": len(outcome_rows)}


# --- summary ----------------------------------------------------------------------------

CATEGORIES = (
    ("positive interpolation", lambda f: (f["kind"] == "interpolation")
     & (f["expected_branch"] == branch_spec.PRESET)),
    ("positive at a calibration point", lambda f: (f["kind"] == "calibration_point")
     & (f["expected_branch"] == branch_spec.PRESET)),
    ("negative", lambda f: f["expected_branch"] == branch_spec.FALLBACK),
    ("uncertainty-boundary abstention", lambda f: f["expected_branch"] == branch_spec.ABSTAIN),
)
"""The paper's branch categories over the specified branch (the suite's boundary queries
place a box across a support edge; a boundary query with no deployable preset inside is
specified ``fallback`` and counts as negative)."""


@dataclass(frozen=True)
class Category:
    """Queries of one branch category and how many of them matched."""

    name: str
    queries: int
    matched: int


def categories(frame: pd.DataFrame) -> tuple[Category, ...]:
    """:data:`CATEGORIES` counted on an audit frame."""
    out = []
    for name, select in CATEGORIES:
        rows = frame[select(frame)]
        out.append(Category(name, len(rows), int(rows["match"].sum())))
    return tuple(out)


def mismatches(frame: pd.DataFrame) -> pd.DataFrame:
    """The decided queries that did not match."""
    return frame[frame["decided"] & ~frame["match"]]


def write_audit(protocol, study_id: str, out: Path) -> None:
    """The job of rule ``branch_fidelity``: branch_fidelity.parquet of a calibration study,
    one row per query of the suite (expected against observed branch)."""
    if study_id not in protocol.branch_fidelity_studies:
        raise ProtocolError(protocol.path(f"studies/{study_id}.yaml"),
                            f"calibration.{KEY}", "no branch-fidelity audit",
                            f"'{study_id}' is not a calibration study with an audit block")
    embedded = embedding.load_tables(protocol, study_id)
    rows = embedded.rows
    block = perturbation.audit_block(protocol, study_id, KEY)
    points = perturbation.audit_points(protocol, study_id, rows, KEY)
    frame = audit(suite(points, block["boundary_inset"]))
    provenance.write_table(frame, out, provenance.make(
        protocol, study=study_id, calibration=embedded.entry, inputs=embedded.inputs,
        branch_fidelity=block,
        outcome_eligible=eligible_rows(rows["outcome"])))
