"""Selector perturbation audit of a calibration study (paper Sec. V-C after Table I;
docs/selector.md, audits).

Quantity: the DART-S decision at every calibration point of a calibration study when the
selector's coarse inputs are wrong — angle estimate α̂ = α + e_α, speed estimate
v̂ = v + e_v, for every (e_α, e_v) of the protocol's grid
(``calibration.perturbation_audit``; α the designed ramp angle, v the commanded entry
speed of the point) — against the *reference* decision, the same query with
(e_α, e_v) = (0, 0). The selector is the one a selector arm would run: the named
controller's ``params.selector`` with the block's ``params`` deep-merged over it, completed
with the point's profile class and that class's rows of the study's calmap, outcome and
baseline tables (``embedding.completed``, as a session spec embeds them), parsed by
``sim.spec.parse_run_spec`` and decided by ``sim.control.latch.decide`` (the baseline
predicts the natural state at the five points, then ``selector.select``), with the errors
as ``angle_estimate_offset_deg`` / ``speed_estimate_offset_mps``. No simulation: a query is
one selector decision.

Definitions (OUR definitions: docs/selector.md and the paper define neither):

- *flip*: the query's executed ground action (``neutral``, ``static``, ``timed``) differs
  from the reference action at the same point. A change of branch or reason code with
  the same action (``corners_disagree`` instead of ``no_qualified_candidate``, both
  neutral + DART) is not a flip: the vehicle does the same thing.
- *harmful flip*: a flip to a preset that the calibration outcome table does not make
  eligible at the true point (the point's own outcome row: k_preset − k_dart ≥
  ``min_success_difference`` and k_preset / n_preset ≥ ``min_preset_rate``; a preset
  with no row there is not eligible). A flip to ``neutral`` (abstain → DART) is never
  harmful: DART is the reference arm of the outcome table, so abstaining gives up a
  qualified benefit but is not worse than DART on the calibration evidence.
- *invariance region*: for each angle bound A (each |e_α| of the grid), the largest
  speed bound V (an |e_v| of the grid) such that no query with |e_α| ≤ A and |e_v| ≤ V
  flips (symmetric boxes around the reference; V None if a query at the smallest |e_v|
  already flips).
"""

import itertools
import math
from collections.abc import Mapping
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING

import pandas as pd

import provenance
from pipeline.protocol import platform
from pipeline.protocol.errors import ProtocolError
from pipeline.protocol.model import Condition
from pipeline.protocol.points import calibration_point
from pipeline.sessions import embedding

if TYPE_CHECKING:  # sim is imported where it is used: the protocol checks do not need it
    from sim.control.latch import LatchState, SelectorConfig

COLUMNS = ("condition", "profile_class", "angle_deg", "speed_mps", "angle_error_deg",
           "speed_error_mps", "action", "branch", "reason", "reference_action",
           "reference_branch", "reference_reason", "flipped", "harmful")
"""Columns of perturbation.parquet, one row per query."""
NEUTRAL = "neutral"


@dataclass(frozen=True)
class ErrorGrid:
    """Input-estimate errors (estimate minus truth): angle (deg) and speed (m/s); every
    pair of the product is one query per point."""

    angle_error_deg: tuple[float, ...]
    speed_error_mps: tuple[float, ...]

    @classmethod
    def from_protocol(cls, block: dict) -> "ErrorGrid":
        """The grid of a ``calibration.perturbation_audit`` block."""
        return cls(tuple(float(e) for e in block["angle_error_deg"]),
                   tuple(float(e) for e in block["speed_error_mps"]))

    def pairs(self) -> tuple[tuple[float, float], ...]:
        """Every (angle error, speed error), angle-major."""
        return tuple(itertools.product(self.angle_error_deg, self.speed_error_mps))


@dataclass(frozen=True, eq=False)
class AuditPoint:
    """One calibrated condition as the audited selector sees it: the true point (class,
    designed angle in deg, commanded speed in m/s), the parsed selector configuration
    (``latch.SelectorConfig``) and the latch state of a run there."""

    condition: str
    profile_class: str
    angle_deg: float
    speed_mps: float
    config: "SelectorConfig"
    latch: "LatchState"


@dataclass(frozen=True)
class QueryDecision:
    """What one query decided: the ground action id, the branch (``preset`` / ``fallback`` /
    ``forced``) and the selector's reason code (docs/selector.md, selector and run loop)."""

    action: str
    branch: str
    reason: str


def audit_block(protocol, study_id: str, key: str = "perturbation_audit") -> Mapping:
    """The ``calibration.<key>`` block of a calibration study (default the perturbation
    audit's; ``branch_fidelity`` for pipeline/audits/branch_fidelity.py)."""
    return getattr(protocol.studies[study_id].calibration, key)


def _run_spec(protocol, study_id: str, condition: Condition, cls: str,
              rows_by_table: dict[str, list[dict]], key: str) -> dict:
    """The run spec of an audited selector run at a calibration condition (as
    ``expand.controller_of`` builds a selector arm's, with the controller of the audit
    block ``calibration.<key>``)."""
    study = protocol.studies[study_id]
    block = audit_block(protocol, study_id, key)
    named = protocol.controllers[block["controller"]]
    params = platform.deep_merge(named.params, block.get("params", {}))
    params["selector"] = embedding.completed(
        params["selector"], cls, rows_by_table, study_id,
        f"condition '{condition.id}' of study '{study_id}'")
    return {"run_id": f"{study_id}/{condition.id}/{key}",
            "terrain": platform.resolve_terrain(protocol.terrain, condition.terrain,
                                                condition.terrain_overrides),
            "entry_speed_mps": condition.entry_speed_mps,
            "controller": {"action": named.action, "airborne": named.airborne,
                           "speed_gate": named.speed_gate, "params": params},
            "vehicle": platform.resolve_vehicle(protocol.vehicle, study.vehicle_overrides)}


def audit_points(protocol, study_id: str, rows_by_table: dict[str, list[dict]],
                 key: str = "perturbation_audit") -> tuple[AuditPoint, ...]:
    """Every condition of calibration study ``study_id`` as an :class:`AuditPoint`, with
    the study's tables as row lists (``calibration.records`` of each Parquet) and the
    selector of the audit block ``calibration.<key>``.

    The latch state is the one ``sim.run`` builds at a run's latch, reduced to what
    ``latch.decide`` reads: the terrain's ramp angle, lip radius (None on a tabletop),
    roughness flag and profile, and the planned speed = the commanded speed (no speed
    gate: the semantic check refuses a gated controller). The dynamic fields (time,
    position, pitch, wheel spins, lip distance) are NaN: the selector does not read them.
    """
    # deferred: sim loads PyBullet (~0.8 s); every pipeline command imports this module
    from sim.control.latch import LatchState
    from sim.spec import parse_run_spec

    study = protocol.studies[study_id]
    classes = study.calibration.profile_classes
    out = []
    for condition in study.conditions:
        point = calibration_point(protocol, classes, condition)
        spec = parse_run_spec(_run_spec(protocol, study_id, condition,
                                        point["profile_class"], rows_by_table, key))
        ter, nan = spec.terrain, math.nan
        latch = LatchState(
            t_s=nan, x_m=nan, speed_mps=spec.entry_speed_mps,
            planned_speed_mps=spec.entry_speed_mps, pitch_rad=nan, pitch_rate_radps=nan,
            wheel_speed_radps=(nan,) * 4, d_lip_m=nan, d_latch_m=nan, profile=ter.profile,
            angle_deg=math.degrees(ter.angle), rise_m=ter.rise,
            lip_radius_m=ter.lip_radius, lip_arc_m=ter.lip_arc,
            exit_angle_deg=math.degrees(ter.exit_angle), rough=ter.rough)
        out.append(AuditPoint(condition.id, point["profile_class"], point["angle_deg"],
                              point["speed_mps"], spec.params["selector"], latch))
    return tuple(out)


def decide(point: AuditPoint, angle_error_deg: float, speed_error_mps: float) -> QueryDecision:
    """The audited selector's decision at ``point`` with the given input-estimate errors
    (``latch.decide`` with them as the estimate offsets)."""
    from sim.control.latch import decide as latch_decide  # deferred: PyBullet, as above

    config = replace(point.config, angle_offset_deg=angle_error_deg,
                     speed_offset_mps=speed_error_mps)
    _, record = latch_decide(config, point.latch)
    return QueryDecision(record["action"], record["branch"], record["reason"])


def is_harmful(point: AuditPoint, reference: QueryDecision, decision: QueryDecision) -> bool:
    """A flip to a preset the outcome table does not make eligible at the true point (the
    module docstring's definition)."""
    if decision.action in (reference.action, NEUTRAL):
        return False
    evidence = point.config.outcome.lookup(point.profile_class, decision.action,
                                           point.angle_deg, point.speed_mps)
    return not evidence.eligible


def audit(points: tuple[AuditPoint, ...], grid: ErrorGrid) -> pd.DataFrame:
    """One row per (point, angle error, speed error) with the decision, the reference
    decision, ``flipped`` and ``harmful`` (:data:`COLUMNS`)."""
    rows = []
    for point in points:
        reference = decide(point, 0.0, 0.0)
        for angle_error, speed_error in grid.pairs():
            decision = decide(point, angle_error, speed_error)
            rows.append({
                "condition": point.condition, "profile_class": point.profile_class,
                "angle_deg": point.angle_deg, "speed_mps": point.speed_mps,
                "angle_error_deg": angle_error, "speed_error_mps": speed_error,
                "action": decision.action, "branch": decision.branch,
                "reason": decision.reason, "reference_action": reference.action,
                "reference_branch": reference.branch, "reference_reason": reference.reason,
                "flipped": decision.action != reference.action,
                "harmful": is_harmful(point, reference, decision)})
    return pd.DataFrame(rows, columns=list(COLUMNS))


# --- summary ----------------------------------------------------------------------------

@dataclass(frozen=True)
class InvarianceBox:
    """No query with |angle error| ≤ ``angle_bound_deg`` and |speed error| ≤
    ``speed_bound_mps`` flips, and ``speed_bound_mps`` is the largest grid |speed error|
    for which that holds (None: a query at the smallest |speed error| flips)."""

    angle_bound_deg: float
    speed_bound_mps: float | None


@dataclass(frozen=True)
class AuditSummary:
    """Counts of an audit frame (:func:`audit`): queries, conditions, flips and harmful
    flips overall, per (angle error, speed error) (``by_error``) and per condition
    (``by_condition``), and the invariance region (one box per grid |angle error|)."""

    queries: int
    conditions: int
    flips: int
    harmful: int
    by_error: pd.DataFrame
    by_condition: pd.DataFrame
    invariance: tuple[InvarianceBox, ...]


def _counts(group: pd.DataFrame) -> pd.Series:
    return pd.Series({"queries": len(group), "flips": int(group["flipped"].sum()),
                      "harmful": int(group["harmful"].sum())})


def invariance(frame: pd.DataFrame) -> tuple[InvarianceBox, ...]:
    """The invariance region of an audit frame (module docstring), by increasing angle
    bound."""
    angle, speed = frame["angle_error_deg"].abs(), frame["speed_error_mps"].abs()
    speed_levels = sorted(set(speed))
    boxes = []
    for bound in sorted(set(angle)):
        flipped = speed[(angle <= bound) & frame["flipped"]]
        first = flipped.min() if len(flipped) else math.inf
        below = [level for level in speed_levels if level < first]
        boxes.append(InvarianceBox(bound, below[-1] if below else None))
    return tuple(boxes)


def no_flip_within(frame: pd.DataFrame, angle_bound_deg: float,
                   speed_bound_mps: float) -> bool | None:
    """Whether no query with |angle error| ≤ the angle bound and |speed error| ≤ the
    speed bound flips; None if the grid does not reach both bounds (1e-9 tolerance)."""
    angle, speed = frame["angle_error_deg"].abs(), frame["speed_error_mps"].abs()
    tol = 1e-9
    if angle.max() < angle_bound_deg - tol or speed.max() < speed_bound_mps - tol:
        return None
    inside = (angle <= angle_bound_deg + tol) & (speed <= speed_bound_mps + tol)
    return not bool(frame.loc[inside, "flipped"].any())


def summarize(frame: pd.DataFrame) -> AuditSummary:
    """The :class:`AuditSummary` of an audit frame."""
    by_error = (frame.groupby(["angle_error_deg", "speed_error_mps"])[["flipped", "harmful"]]
                .apply(_counts).reset_index())
    keys = ["condition", "profile_class", "angle_deg", "speed_mps", "reference_action",
            "reference_reason"]
    by_condition = (frame.groupby(keys, sort=False)[["flipped", "harmful"]].apply(_counts)
                    .reset_index())
    return AuditSummary(len(frame), frame["condition"].nunique(),
                        int(frame["flipped"].sum()), int(frame["harmful"].sum()),
                        by_error, by_condition, invariance(frame))


def write_audit(protocol, study_id: str, out: Path) -> None:
    """The job of rule ``perturbation_audit``: perturbation.parquet of a calibration
    study, one row per (calibration point, angle error, speed error) query."""
    if study_id not in protocol.perturbation_studies:
        raise ProtocolError(protocol.path(f"studies/{study_id}.yaml"),
                            "calibration.perturbation_audit", "no perturbation audit",
                            f"'{study_id}' is not a calibration study with an audit block")
    embedded = embedding.load_tables(protocol, study_id)
    rows = embedded.rows
    block = audit_block(protocol, study_id)
    frame = audit(audit_points(protocol, study_id, rows), ErrorGrid.from_protocol(block))
    provenance.write_table(frame, out, provenance.make(
        protocol, study=study_id, calibration=embedded.entry, inputs=embedded.inputs,
        perturbation_audit=block))
