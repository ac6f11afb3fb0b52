"""Selector branch-fidelity audit (pipeline/audits/branch_fidelity.py,
pipeline/audits/branch_spec.py):
the suite on the ci calibration points, the specified branch on synthetic calibration
tables (positive, negative, boundary abstention, undecided, baseline and roughness), the
selector's branch against it, a wrong selector answer reported as a mismatch, the audit
block's validation messages, the claim and the report section."""

import math
from dataclasses import replace

import pandas as pd
import pytest

from pipeline import protocol
from pipeline.audits import branch_fidelity, branch_spec, perturbation
from pipeline.audits.perturbation import QueryDecision
from pipeline.protocol.errors import ProtocolError
from pipeline.report.inputs import QueryAudit
from pipeline.report.render.document import Heading, Table, Text
from pipeline.report.sections import branch_fidelity as report
from pipeline.report.sections import claims

from .conftest import TEST_PROTOCOL, edit_yaml, repository_protocol

CAL, CLS, ANGLE = "ci_calibration", "ci_tabletop_r1", 20.0
SPEEDS = (7.5, 8.5)
# the natural state of tests/sim/test_selector.py (outside F_int) and a CalMap shift that
# brings it inside (joint screen), so the outcome table alone decides deployability
NATURAL = {"theta0_rad": math.radians(33.3), "omega0_radps": -0.665,
           **{f"wheel_speed_radps_{c}": 40.0 for c in ("fl", "fr", "rl", "rr")},
           "flight_time_s": 1.55, "theta_surf_rad": 0.0}
HELPS = {"d_theta0_rad": 0.06, "d_omega0_radps": 0.157, "d_wheel_mean_radps": 5.0}
NO_SHIFT = {"d_theta0_rad": 0.0, "d_omega0_radps": 0.0, "d_wheel_mean_radps": 0.0}


def _tables(eligible: set[tuple[str, float]], shift=HELPS) -> dict[str, list[dict]]:
    """Calibration tables of the ci class at 20 deg, 7.5 and 8.5 m/s: the preset ``action``
    is outcome-eligible at ``speed`` iff (action, speed) is in ``eligible``."""
    calmap, outcome, baseline = [], [], []
    for speed in SPEEDS:
        for action in ("static", "timed"):
            point = {"profile_class": CLS, "action": action, "angle_deg": ANGLE,
                     "speed_mps": speed}
            calmap.append({**point, "n_pairs": 6, **shift})
            ok = (action, speed) in eligible
            outcome.append({**point, "k_preset": 6 if ok else 3, "n_preset": 6, "k_dart": 3,
                            "n_dart": 6, "eligible": ok, "rule_min_success_difference": 2,
                            "rule_min_preset_rate": 0.8})
        baseline.append({"profile_class": CLS, "angle_deg": ANGLE, "speed_mps": speed,
                         "n_runs": 6, **NATURAL})
    return {"calmap": calmap, "outcome": outcome, "baseline": baseline}


def _edit(protocol_dir, change):
    edit_yaml(protocol_dir / "studies" / f"{CAL}.yaml", change)


@pytest.fixture
def ci_protocol():
    """The repository's ci profile: ci_calibration audits ci_selector's DART-S arm (δα = 0,
    δv = 0.1 m/s, radii 0.75) with boundary inset 0.5."""
    return protocol.load("ci", TEST_PROTOCOL)


def _audit(proto, tables, decide=perturbation.decide) -> pd.DataFrame:
    points = perturbation.audit_points(proto, CAL, tables, branch_fidelity.KEY)
    block = perturbation.audit_block(proto, CAL, branch_fidelity.KEY)
    return branch_fidelity.audit(branch_fidelity.suite(points, block["boundary_inset"]),
                                 decide)


def _by_speed(frame) -> dict[tuple[str, float], tuple[str, str]]:
    return {(r.kind, round(r.speed_mps, 6)): (r.expected_branch, r.expected_action)
            for r in frame.itertuples()}


def test_suite_places_midpoints_points_and_boundary_queries(ci_protocol):
    frame = _audit(ci_protocol, _tables(set()))
    assert list(frame.columns) == list(branch_fidelity.COLUMNS)
    # δα = 0: no angle-boundary query; the speed edges 7.5 and 8.5 moved in by 0.05 m/s
    assert [(k, round(v, 6)) for k, v in zip(frame["kind"], frame["speed_mps"],
                                             strict=True)] == [
        ("interpolation", 8.0), ("calibration_point", 7.5), ("calibration_point", 8.5),
        ("boundary", 7.55), ("boundary", 8.45)]
    assert set(frame["angle_deg"].round(9)) == {ANGLE}
    assert list(frame["condition"]) == ["a20_r1_v7_5", "a20_r1_v7_5", "a20_r1_v8_5",
                                        "a20_r1_v7_5", "a20_r1_v8_5"]


def test_negative_tables_specify_fallback_everywhere_and_the_selector_agrees(ci_protocol):
    frame = _audit(ci_protocol, _tables(set()))
    assert set(frame["expected_branch"]) == {branch_spec.FALLBACK}
    assert set(frame["expected_reason"]) == {"no_deployable_preset"}
    assert "static: outcome" in frame["expected_points"].iloc[0]
    assert set(frame["reason"]) == {"no_qualified_candidate"}
    assert frame["match"].all() and frame["decided"].all()
    cats = {c.name: (c.matched, c.queries) for c in branch_fidelity.categories(frame)}
    assert cats == {"positive interpolation": (0, 0), "positive at a calibration point": (0, 0),
                    "negative": (5, 5), "uncertainty-boundary abstention": (0, 0)}


def test_positive_interpolation_and_boundary_abstention(ci_protocol):
    """static eligible at both points: the midpoint's box lies inside the support box
    (preset static); a box at a speed edge (the points themselves and the boundary queries)
    reaches outside it at two corners (abstain)."""
    frame = _audit(ci_protocol, _tables({("static", 7.5), ("static", 8.5)}))
    assert _by_speed(frame) == {
        ("interpolation", 8.0): ("preset", "static"),
        ("calibration_point", 7.5): ("abstain", "neutral"),
        ("calibration_point", 8.5): ("abstain", "neutral"),
        ("boundary", 7.55): ("abstain", "neutral"),
        ("boundary", 8.45): ("abstain", "neutral")}
    point = frame[frame["kind"] == "calibration_point"].iloc[0]
    assert point["expected_points"].startswith("nominal=static (timed: outcome); "
                                               "mm=- (static: calmap")
    assert frame["match"].all()
    assert set(frame.loc[frame["expected_branch"] == "abstain", "reason"]) == {
        "corners_disagree"}
    cats = {c.name: (c.matched, c.queries) for c in branch_fidelity.categories(frame)}
    assert cats["positive interpolation"] == (1, 1)
    assert cats["uncertainty-boundary abstention"] == (4, 4)


def test_outcome_radius_edge_inside_the_box_abstains(ci_protocol):
    """static eligible at 8.5 only: at the midpoint the nearest outcome points are
    equidistant (one not eligible), the upper corner's nearest is 8.5: abstain."""
    frame = _audit(ci_protocol, _tables({("static", 8.5)}))
    assert _by_speed(frame)[("interpolation", 8.0)] == ("abstain", "neutral")
    assert frame["match"].all()


def test_no_transition_is_a_fallback(ci_protocol):
    """Eligible outcome evidence, but a zero CalMap shift leaves the natural state outside
    F_int: no preset deployable."""
    frame = _audit(ci_protocol, _tables({("static", 7.5), ("static", 8.5)}, NO_SHIFT))
    assert set(frame["expected_branch"]) == {"fallback"}
    assert "static: transition" in frame["expected_points"].iloc[0]
    assert frame["match"].all()


def test_two_deployable_presets_are_undecided_not_judged(ci_protocol):
    eligible = {(a, v) for a in ("static", "timed") for v in SPEEDS}
    frame = _audit(ci_protocol, _tables(eligible))
    mid = frame[frame["kind"] == "interpolation"].iloc[0]
    assert (mid["expected_branch"], mid["expected_reason"]) == ("undecided",
                                                                "preset_preference")
    assert not mid["decided"] and not mid["match"]
    assert mid["action"] == "static"          # the selector's preference (candidates order)
    assert branch_fidelity.mismatches(frame).empty
    # the edge queries abstain whatever the preference: two corners have no preset
    assert set(frame.loc[frame["kind"] != "interpolation", "expected_branch"]) == {"abstain"}


def test_wrong_selector_answers_are_mismatches(ci_protocol):
    def always_static(point, angle_offset, speed_offset):
        return QueryDecision("static", "preset", "ok")

    frame = _audit(ci_protocol, _tables(set()), always_static)
    assert set(frame["observed_branch"]) == {"preset"}
    assert not frame["match"].any()
    assert len(branch_fidelity.mismatches(frame)) == len(frame) == 5
    cats = {c.name: c.matched for c in branch_fidelity.categories(frame)}
    assert cats["negative"] == 0


def test_right_branch_with_the_wrong_action_is_a_mismatch(ci_protocol):
    def timed_instead(point, angle_offset, speed_offset):
        decision = perturbation.decide(point, angle_offset, speed_offset)
        return replace(decision, action="timed") if decision.branch == "preset" else decision

    frame = _audit(ci_protocol, _tables({("static", 7.5), ("static", 8.5)}), timed_instead)
    wrong = branch_fidelity.mismatches(frame)
    assert list(wrong["kind"]) == ["interpolation"]


def test_baseline_and_roughness_cases_of_the_specification(ci_protocol):
    point = perturbation.audit_points(ci_protocol, CAL, _tables({("static", 7.5),
                                                                 ("static", 8.5)}),
                                      branch_fidelity.KEY)[0]
    cfg = point.config
    beyond = branch_spec.Query(CLS, ANGLE, 8.8)      # 8.9 > 8.5 + 0.25: no prediction
    assert branch_spec.expected_branch(cfg, beyond) == branch_spec.Expected(
        "fallback", "neutral", "baseline_unsupported", "")
    decision = perturbation.decide(point, 0.0, 8.8 - point.latch.planned_speed_mps)
    assert (branch_fidelity.observed_branch(decision), decision.reason) == (
        "fallback", "baseline_unsupported")
    rough = branch_spec.Query(CLS, ANGLE, 8.0, rough=True)
    assert branch_spec.expected_branch(cfg, rough).reason == "rough_runup"
    other_angle = branch_spec.Query(CLS, 23.0, 8.0)   # 3 deg from the only calibrated angle
    assert branch_spec.expected_branch(cfg, other_angle).reason == "baseline_unsupported"


def test_observed_branch_classes():
    assert branch_fidelity.observed_branch(QueryDecision("static", "preset", "ok")) == "preset"
    assert branch_fidelity.observed_branch(
        QueryDecision("neutral", "fallback", "corners_disagree")) == "abstain"
    for reason in ("no_qualified_candidate", "baseline_unsupported", "rough_runup"):
        assert branch_fidelity.observed_branch(
            QueryDecision("neutral", "fallback", reason)) == "fallback"


def _refused(protocol_dir):
    with pytest.raises(ProtocolError) as info:
        protocol.load("ci", protocol_dir)
    return info.value


WHERE = "calibration.branch_fidelity"


@pytest.mark.parametrize(("change", "field", "rule"), [
    (lambda b: b.pop("boundary_inset"), f"{WHERE}.boundary_inset", "schema rule 'required'"),
    (lambda b: b.update(boundary_inset=1.0), f"{WHERE}.boundary_inset",
     "schema rule 'exclusiveMaximum'"),
    (lambda b: b.update(boundary_inset=0), f"{WHERE}.boundary_inset",
     "schema rule 'exclusiveMinimum'"),
    (lambda b: b.update(suite=[0.0]), f"{WHERE}.suite", "schema rule 'additionalProperties'"),
    (lambda b: b.update(controller="nobody"), f"{WHERE}.controller", "unknown controller"),
    (lambda b: b.update(controller="dart"), f"{WHERE}.controller",
     "the audit needs a selector controller"),
    (lambda b: b["params"]["selector"].update(delta_speed_mps=-0.1),
     f"{WHERE}.params.selector.delta_speed_mps", "schema rule 'minimum'"),
    (lambda b: b["params"]["selector"].update(angle_estimate_offset_deg=0.5),
     f"{WHERE}.params.selector.angle_estimate_offset_deg",
     "the query suite sets the estimate offsets"),
    (lambda b: b["params"]["selector"].update(variant="outcome_only"),
     f"{WHERE}.params.selector.variant", "the branch specification is the joint selector's"),
    (lambda b: b.update(controller="dart_s_budget_only"), f"{WHERE}.controller",
     "the branch specification is the joint selector's"),
], ids=["no-inset", "inset-1", "inset-0", "misspelt-key", "unknown-controller",
        "not-selector", "merged-schema", "offset", "variant", "variant-of-controller"])
def test_malformed_block_names_the_field(protocol_dir, change, field, rule):
    _edit(protocol_dir, lambda d: change(d["calibration"]["branch_fidelity"]))
    err = _refused(protocol_dir)
    assert err.file.endswith(f"studies/{CAL}.yaml")
    assert (err.field, err.rule) == (field, rule)
    assert f"{CAL}.yaml: field '{field}'" in str(err)


def test_default_full_and_ci_audit_their_calibration_studies():
    for name, studies in (("ci", [CAL]), ("default", ["calibration_tabletop"]),
                          ("full", ["calibration_tabletop", "calibration_full"])):
        assert protocol.load(name, repository_protocol(name)).branch_fidelity_studies == studies


def _provenance(eligible: int):
    return {"branch_fidelity": {"controller": "dart_s", "boundary_inset": 0.5},
            "calibration": {"study": CAL, "sha256": {"calmap": "abc"}},
            "outcome_eligible": {"eligible": eligible, "rows": 4}}


def _written():
    written = {}

    def table(frame, name, caption):
        written[name] = frame
        return Table(frame, caption)

    return written, table


def test_report_section_says_why_a_category_is_empty(ci_protocol):
    frame = _audit(ci_protocol, _tables(set()))
    written, table = _written()
    blocks = report.section({CAL: QueryAudit(frame, _provenance(0))}, table)
    assert blocks[0] == Heading(2, "Selector branch fidelity")
    assert set(written) == {f"branch_fidelity_{CAL}", f"branch_fidelity_kinds_{CAL}",
                            f"branch_fidelity_queries_{CAL}"}
    ours = written[f"branch_fidelity_{CAL}"].set_index("quantity")["ours"]
    assert ours["negative branches as specified"] == "5/5"
    assert ours["positive interpolation branches as specified"].startswith(
        "no query: none of the 4 outcome rows of the calibration is eligible")
    assert ours["realized interval audit accepts positive selected actions"].startswith(
        "not run")
    kinds = written[f"branch_fidelity_kinds_{CAL}"].set_index("kind")
    assert kinds.loc["interpolation", "matched"] == "1/1"
    assert Text("No mismatch: every decided query took its specified branch and ground "
                "action.") in blocks
    assert report.section({}, table) == []


def test_report_section_lists_mismatches_and_empty_kinds(ci_protocol):
    frame = _audit(ci_protocol, _tables(set()),
                   lambda p, a, v: QueryDecision("static", "preset", "ok"))
    frame = frame[frame["kind"] != "boundary"]
    written, table = _written()
    blocks = report.section({CAL: QueryAudit(frame, _provenance(0))}, table)
    wrong = written[f"branch_fidelity_mismatches_{CAL}"]
    assert len(wrong) == 3 and set(wrong["observed_branch"]) == {"preset"}
    assert "expected_points" in wrong.columns
    assert any(isinstance(b, Text) and "Kind `boundary` has no query" in b.text
               for b in blocks)


def test_claim_is_descriptive_only_when_the_audit_ran(ci_protocol):
    frame = _audit(ci_protocol, _tables(set()))
    effects = pd.DataFrame(columns=["study", "id"])

    def row(fidelity):
        table = claims.claims_table(ci_protocol, effects, {}, {}, fidelity)
        return table.set_index("claim").loc["branch_fidelity"]

    ran = row({CAL: QueryAudit(frame, _provenance(0))})
    assert ran["verdict"] == claims.DESCRIPTIVE
    assert ran["ours"] == (f"{CAL}: positive interpolation 0/0, positive at a calibration "
                           "point 0/0, negative 5/5, uncertainty-boundary abstention 0/0 as "
                           "specified (0 undecided)")
    assert row({})["verdict"] == claims.NOT_RUN
