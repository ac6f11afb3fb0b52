"""Selector perturbation audit (pipeline/audits/perturbation.py): flips, harmful flips and the
invariance region on small synthetic calibration tables; the audit block's validation
messages; the audited selector is the one a selector arm embeds; the report section."""

import math
from dataclasses import replace

import pandas as pd
import pytest

from pipeline import protocol
from pipeline.audits import perturbation
from pipeline.protocol.errors import ProtocolError
from pipeline.report.inputs import QueryAudit
from pipeline.report.render.document import Heading, Table
from pipeline.report.sections import perturbation as report
from pipeline.sessions import expand
from sim.control.latch import decide
from sim.spec import parse_run_spec

from .conftest import REPO, TEST_PROTOCOL, edit_yaml, repository_protocol

CAL, CLS, ANGLE = "ci_calibration", "ci_tabletop_r1", 20.0
SPEEDS = (7.5, 8.5)
#: outcome evidence: static is eligible at 8.5 m/s only, timed at 7.5 m/s only
ELIGIBLE = {("static", 8.5), ("timed", 7.5)}
ANGLE_ERRORS, SPEED_ERRORS = [-1.0, 0.0], [-0.6, -0.3, 0.0, 0.3, 0.6]


def _tables() -> dict[str, list[dict]]:
    """Calibration tables of the ci class at its two points (20 deg, 7.5 and 8.5 m/s)."""
    calmap, outcome, baseline = [], [], []
    for speed in SPEEDS:
        for action in ("static", "timed"):
            point = {"profile_class": CLS, "action": action, "angle_deg": ANGLE,
                     "speed_mps": speed}
            calmap.append({**point, "n_pairs": 2, "d_theta0_rad": 0.05,
                           "d_omega0_radps": 0.2, "d_wheel_mean_radps": 0.5})
            eligible = (action, speed) in ELIGIBLE
            outcome.append({**point, "k_preset": 6 if eligible else 3, "n_preset": 6,
                            "k_dart": 3, "n_dart": 6, "eligible": eligible,
                            "rule_min_success_difference": 2, "rule_min_preset_rate": 0.8})
        baseline.append({"profile_class": CLS, "angle_deg": ANGLE, "speed_mps": speed,
                         "n_runs": 2, "theta0_rad": 0.3, "omega0_radps": -0.4,
                         **{f"wheel_speed_radps_{c}": 30.0 for c in ("fl", "fr", "rl", "rr")},
                         "flight_time_s": 0.8, "theta_surf_rad": 0.0})
    return {"calmap": calmap, "outcome": outcome, "baseline": baseline}


def _edit(protocol_dir, change):
    edit_yaml(protocol_dir / "studies" / f"{CAL}.yaml", change)


@pytest.fixture
def audited(protocol_dir):
    """The ci calibration audited with the outcome-only rule and no corners (δα = δv = 0),
    so that the outcome table alone decides: the reference is timed at 7.5 m/s and static
    at 8.5 m/s."""
    def change(d):
        d["calibration"]["perturbation_audit"].update(
            params={"selector": {"variant": "outcome_only", "delta_angle_deg": 0.0,
                                 "delta_speed_mps": 0.0,
                                 "support": {"calmap_radius": {"static": 0.75, "timed": 0.75},
                                             "outcome_radius": {"static": 0.75,
                                                                "timed": 0.75}}}},
            angle_error_deg=ANGLE_ERRORS, speed_error_mps=SPEED_ERRORS)
    _edit(protocol_dir, change)
    proto = protocol.load("ci", protocol_dir)
    grid = perturbation.ErrorGrid.from_protocol(perturbation.audit_block(proto, CAL))
    return perturbation.audit(perturbation.audit_points(proto, CAL, _tables()), grid)


def _row(frame, speed, angle_error, speed_error):
    hit = frame[(frame["speed_mps"] == speed) & (frame["angle_error_deg"] == angle_error)
                & (frame["speed_error_mps"] == speed_error)]
    assert len(hit) == 1
    return hit.iloc[0]


def test_one_row_per_point_and_error_pair_with_the_reference(audited):
    assert list(audited.columns) == list(perturbation.COLUMNS)
    assert len(audited) == len(SPEEDS) * len(ANGLE_ERRORS) * len(SPEED_ERRORS)
    reference = audited.groupby("speed_mps")["reference_action"].unique()
    assert [list(v) for v in reference] == [["timed"], ["static"]]
    for speed in SPEEDS:
        row = _row(audited, speed, 0.0, 0.0)
        assert row["action"] == row["reference_action"] and not row["flipped"]


@pytest.mark.parametrize(("speed", "speed_error", "action", "reason", "flipped", "harmful"), [
    # v̂ = 7.8: nearest points still 7.5, where timed is eligible
    (7.5, 0.3, "timed", "ok", False, False),
    # v̂ = 8.1: nearest points 8.5: static is chosen, which is not eligible at 7.5
    (7.5, 0.6, "static", "ok", True, True),
    # v̂ = 7.2: below the baseline's speed range (7.5 - 0.25): abstain to DART
    (7.5, -0.3, "neutral", "baseline_unsupported", True, False),
    # v̂ = 7.9: timed (eligible at 7.5), not eligible at the true 8.5
    (8.5, -0.6, "timed", "ok", True, True),
    (8.5, -0.3, "static", "ok", False, False),
    (8.5, 0.3, "neutral", "baseline_unsupported", True, False),
])
def test_flip_and_harmful_flip(audited, speed, speed_error, action, reason, flipped, harmful):
    row = _row(audited, speed, 0.0, speed_error)
    assert (row["action"], row["reason"]) == (action, reason)
    assert (bool(row["flipped"]), bool(row["harmful"])) == (flipped, harmful)


def test_abstaining_is_a_flip_but_never_harmful(audited):
    # α̂ = 19 deg is outside the class's support box (one calibrated angle): neutral
    off = audited[audited["angle_error_deg"] == -1.0]
    assert set(off["action"]) == {"neutral"}
    assert off["flipped"].all() and not off["harmful"].any()
    assert set(audited.loc[audited["harmful"], "action"]) <= {"static", "timed"}


def test_summary_and_invariance_region(audited):
    summary = perturbation.summarize(audited)
    assert (summary.queries, summary.conditions, summary.flips, summary.harmful) == (
        20, 2, 16, 2)
    cell = summary.by_error.set_index(["angle_error_deg", "speed_error_mps"])
    # queries, flips, harmful: 7.5 m/s flips to static (harmful), 8.5 m/s to neutral
    assert cell.loc[(0.0, 0.6)].tolist() == [2, 2, 1]
    assert cell.loc[(-1.0, 0.0)].tolist() == [2, 2, 0]
    assert summary.by_condition["flips"].tolist() == [8, 8]
    # |angle error| <= 0: the first flips are at |speed error| 0.3; at 1 deg at once
    assert summary.invariance == (perturbation.InvarianceBox(0.0, 0.0),
                                  perturbation.InvarianceBox(1.0, None))
    assert perturbation.no_flip_within(audited, 0.5, 0.2) is True
    assert perturbation.no_flip_within(audited, 1.0, 0.0) is False
    assert perturbation.no_flip_within(audited, 2.5, 0.0) is None     # beyond the grid


def test_invariance_grows_with_the_flip_free_box():
    frame = pd.DataFrame([{"angle_error_deg": a, "speed_error_mps": v,
                           "flipped": abs(v) > 0.2 or abs(a) > 1.0}
                          for a in (-2.0, -1.0, 0.0, 1.0, 2.0)
                          for v in (-0.3, -0.2, 0.0, 0.2, 0.3)])
    assert perturbation.invariance(frame) == (
        perturbation.InvarianceBox(0.0, 0.2), perturbation.InvarianceBox(1.0, 0.2),
        perturbation.InvarianceBox(2.0, None))


def test_the_audited_selector_is_the_selector_arm_s():
    """Repository ci: the audit block's params equal ci_selector's DART-S arm, so a query
    decides as that arm's parsed spec does at the same latch."""
    proto = protocol.load("ci", TEST_PROTOCOL)
    points = perturbation.audit_points(proto, CAL, _tables())
    spec = expand.session_spec(proto, "ci_selector", "a20_r1_v8", 1, {}, _tables())
    arm = next(r for r in spec["runs"] if r["meta"]["arm"] == "dart_s")
    arm_config = parse_run_spec(arm).params["selector"]
    for point in points:
        for error in (0.0, 0.3):
            mine = perturbation.decide(point, 0.0, error)
            _, record = decide(replace(arm_config, speed_offset_mps=error), point.latch)
            assert (mine.action, mine.branch, mine.reason) == (
                record["action"], record["branch"], record["reason"])


def _refused(protocol_dir):
    with pytest.raises(ProtocolError) as info:
        protocol.load("ci", protocol_dir)
    return info.value


@pytest.mark.parametrize(("change", "field", "rule"), [
    (lambda b: b.update(angle_error_deg=["big"]),
     "calibration.perturbation_audit.angle_error_deg[0]", "schema rule 'type'"),
    (lambda b: b.update(speed_error_mps=[0.1, 0.1]),
     "calibration.perturbation_audit.speed_error_mps", "schema rule 'uniqueItems'"),
    (lambda b: b.update(speed_error_mps=[]),
     "calibration.perturbation_audit.speed_error_mps", "schema rule 'minItems'"),
    (lambda b: b.pop("controller"),
     "calibration.perturbation_audit.controller", "schema rule 'required'"),
    (lambda b: b.update(grid=[0.0]),
     "calibration.perturbation_audit.grid", "schema rule 'additionalProperties'"),
    (lambda b: b.update(controller="nobody"),
     "calibration.perturbation_audit.controller", "unknown controller"),
    (lambda b: b.update(controller="dart"),
     "calibration.perturbation_audit.controller", "the audit needs a selector controller"),
    (lambda b: b["params"]["selector"].update(delta_angle_deg=-1.0),
     "calibration.perturbation_audit.params.selector.delta_angle_deg",
     "schema rule 'minimum'"),
    (lambda b: b["params"]["selector"].update(speed_estimate_offset_mps=0.1),
     "calibration.perturbation_audit.params.selector.speed_estimate_offset_mps",
     "the audit grid sets the estimate offsets"),
], ids=["item-type", "duplicate", "empty", "no-controller", "misspelt-key",
        "unknown-controller", "not-selector", "merged-schema", "offset"])
def test_malformed_audit_block_names_the_field(protocol_dir, change, field, rule):
    _edit(protocol_dir, lambda d: change(d["calibration"]["perturbation_audit"]))
    err = _refused(protocol_dir)
    assert err.file.endswith(f"studies/{CAL}.yaml")
    assert (err.field, err.rule) == (field, rule)
    assert f"{CAL}.yaml: field '{field}'" in str(err)


def test_every_profile_audits_a_calibration_study():
    for name, studies in (("ci", [CAL]), ("default", ["calibration_tabletop"]),
                          ("full", ["calibration_tabletop", "calibration_full"])):
        assert protocol.load(name, repository_protocol(name)).perturbation_studies == studies


def test_full_grid_gives_the_paper_s_3465_queries():
    proto = protocol.load("full", REPO / "protocol")
    grid = perturbation.ErrorGrid.from_protocol(
        perturbation.audit_block(proto, "calibration_full"))
    conditions = len(proto.studies["calibration_full"].conditions)
    assert (conditions, len(grid.pairs()), conditions * len(grid.pairs())) == (21, 165, 3465)


def test_report_section(audited):
    written = {}

    def table(frame, name, caption):
        written[name] = frame
        return Table(frame, caption)

    prov = {"perturbation_audit": {"controller": "dart_s", "angle_error_deg": ANGLE_ERRORS,
                                   "speed_error_mps": SPEED_ERRORS},
            "calibration": {"study": CAL, "sha256": {"calmap": "abc"}}}
    blocks = report.section({CAL: QueryAudit(audited, prov)}, table)
    assert blocks[0] == Heading(2, "Selector perturbation audit")
    assert set(written) == {f"perturbation_{CAL}", f"perturbation_errors_{CAL}",
                            f"perturbation_conditions_{CAL}", f"perturbation_invariance_{CAL}"}
    ours = written[f"perturbation_{CAL}"].set_index("quantity")["ours"]
    assert (ours["queries"], ours["harmful flips"]) == ("20", "2")
    assert ours["smallest |speed error| of a harmful flip (m/s)"] == "0.6"
    matrix = written[f"perturbation_errors_{CAL}"]
    assert list(matrix.columns)[1:] == ["-0.6", "-0.3", "0", "+0.3", "+0.6"]
    assert matrix.iloc[0].tolist() == ["-1", "2/0", "2/0", "2/0", "2/0", "2/0"]
    assert matrix.iloc[1].tolist() == ["0", "2/1", "1/0", "0/0", "1/0", "2/1"]
    conditions = written[f"perturbation_conditions_{CAL}"]
    assert conditions["flipped_to"].tolist() == ["neutral: 7, static: 1",
                                                 "neutral: 7, timed: 1"]
    invariance = written[f"perturbation_invariance_{CAL}"]
    assert math.isnan(invariance["speed_error_bound_mps"].iloc[1])
    assert report.section({}, table) == []
