"""The DART speed gate's table (pipeline/calibration/gatetable.py): building gate.parquet from
calibration runs, embedding it in a gated arm's spec, and the protocol refusals."""

import math

import pandas as pd
import pytest

from pipeline import calibration, protocol
from pipeline.calibration import gatetable
from pipeline.protocol.errors import ProtocolError
from pipeline.sessions import embedding, expand

from .conftest import TEST_PROTOCOL, edit_yaml

CAL, GATE = "ci_calibration", "ci_gate"


@pytest.fixture(scope="module")
def ci():
    return protocol.load("ci", TEST_PROTOCOL)


def _runs(points: dict[tuple[float, float], list[tuple[bool, float]]],
          cls: str = "tabletop") -> pd.DataFrame:
    """Keyed calibration runs (``calibration.calibration_runs`` columns): per (angle,
    speed) the DART runs' (post_touchdown_ok, first-contact pitch in degrees), plus one
    static-preset run per point that must not count."""
    rows = []
    for (angle, speed), runs in points.items():
        for ok, pitch_deg in runs:
            rows.append({"profile_class": cls, "angle_deg": angle, "speed_mps": speed,
                         "action": "neutral", "post_touchdown_ok": ok,
                         "first_contact_pitch_rad": math.radians(pitch_deg),
                         "theta_surf_rad": 0.0})
        rows.append({"profile_class": cls, "angle_deg": angle, "speed_mps": speed,
                     "action": "static", "post_touchdown_ok": False,
                     "first_contact_pitch_rad": 0.0, "theta_surf_rad": 0.0})
    return pd.DataFrame(rows)


# --- building ---------------------------------------------------------------------------

def test_feasible_iff_the_dart_success_rate_reaches_the_threshold():
    runs = _runs({(40.0, 8.0): [(False, 0.0)] * 5 + [(True, 0.0)],         # 1/6
                  (40.0, 13.0): [(True, 0.0)] * 4 + [(False, 0.0)],        # 4/5 = 0.8
                  (40.0, 13.5): [(True, 0.0)] * 3 + [(False, 0.0)],        # 3/4 < 0.8
                  (35.0, 13.0): [(True, 0.0)] * 6})                        # 6/6
    table = gatetable.build(runs, gatetable.GateRule(0.8))
    assert list(table.columns) == list(gatetable.COLUMNS)
    got = {(r["angle_deg"], r["entry_speed_mps"]): (r["k_dart"], r["n_dart"], r["feasible"])
           for r in table.to_dict("records")}
    assert got == {(35.0, 13.0): (6, 6, True), (40.0, 8.0): (1, 6, False),
                   (40.0, 13.0): (4, 5, True), (40.0, 13.5): (3, 4, False)}
    assert set(table["rule_min_success_rate"]) == {0.8}
    assert table["rule_max_landing_pitch_error_deg"].isna().all()
    assert len(calibration.digest(table)) == 64      # null, not NaN: canonical JSON hashes


@pytest.mark.parametrize(("threshold", "feasible"), [(0.7, True), (0.7 + 1e-9, False)])
def test_threshold_edge(threshold, feasible):
    runs = _runs({(20.0, 7.5): [(True, 0.0)] * 7 + [(False, 0.0)] * 3})   # 7/10
    table = gatetable.build(runs, gatetable.GateRule(threshold))
    assert table["success_rate"].iloc[0] == 0.7
    assert bool(table["feasible"].iloc[0]) is feasible


def test_landing_pitch_bound_counts_a_landed_run_beyond_it_as_failed():
    runs = _runs({(20.0, 7.5): [(True, -12.0), (True, -11.5)],
                  (20.0, 8.5): [(True, -5.0), (True, 9.99)],
                  (20.0, 9.0): [(True, float("nan")), (True, 0.0)]})       # no first contact
    table = gatetable.build(runs, gatetable.GateRule(1.0, 10.0)).set_index("entry_speed_mps")
    assert table["k_dart"].to_dict() == {7.5: 0, 8.5: 2, 9.0: 1}
    assert table["feasible"].to_dict() == {7.5: False, 8.5: True, 9.0: False}
    assert set(table["rule_max_landing_pitch_error_deg"]) == {10.0}


def test_missing_success_endpoint_is_refused():
    runs = _runs({(20.0, 7.5): [(True, 0.0)]}).astype({"post_touchdown_ok": object})
    runs.loc[0, "post_touchdown_ok"] = None
    with pytest.raises(ValueError, match="post_touchdown_ok missing"):
        gatetable.build(runs, gatetable.GateRule(0.5))


def test_rule_from_protocol_block():
    assert gatetable.GateRule.from_protocol({"min_success_rate": 1}) == gatetable.GateRule(1.0)
    assert gatetable.GateRule.from_protocol(
        {"min_success_rate": 1.0, "max_landing_pitch_error_deg": 10}) == \
        gatetable.GateRule(1.0, 10.0)


def test_gate_rows_are_the_exact_angle_of_the_class_by_speed():
    rows = calibration.records(gatetable.build(
        pd.concat([_runs({(40.0, 13.0): [(True, 0.0)], (40.0, 8.0): [(False, 0.0)],
                          (35.0, 8.0): [(True, 0.0)]}),
                   _runs({(40.0, 10.0): [(True, 0.0)]}, cls="other")]),
        gatetable.GateRule(0.8)))
    assert gatetable.gate_rows(rows, "tabletop", 40.0) == [
        {"entry_speed_mps": 8.0, "feasible": False},
        {"entry_speed_mps": 13.0, "feasible": True}]
    assert gatetable.gate_rows(rows, "tabletop", 40.5) == []


# --- embedding --------------------------------------------------------------------------

def _ci_gate_rows():
    """ci_calibration's gate rows as its own data make them: 7.5 m/s lands about -12 deg
    (beyond the 10 deg bound), 8.5 m/s about -5 deg."""
    runs = _runs({(20.0, 7.5): [(True, -12.0)] * 2, (20.0, 8.5): [(True, -5.0)] * 2},
                 cls="ci_tabletop_r1")
    return calibration.records(gatetable.build(runs, gatetable.GateRule(1.0, 10.0)))


def test_gated_arms_embed_the_gate_rows_and_sim_accepts_them(ci):
    from sim.spec import parse_run_spec

    assert embedding.embedded_tables(ci, GATE) == (*calibration.TABLES, gatetable.TABLE)
    assert embedding.embedded_tables(ci, "ci_selector") == calibration.TABLES
    assert GATE in ci.selector_studies and GATE in ci.calibrated_studies
    assert ci.gate_studies == [CAL]
    tables = {t: [{"profile_class": "ci_tabletop_r1"}] for t in calibration.TABLES}
    tables[gatetable.TABLE] = _ci_gate_rows()
    spec = expand.session_spec(ci, GATE, "a20_r1_v7_5", 1, {}, tables)
    run = next(r for r in spec["runs"] if r["meta"]["arm"] == "dart_gated")
    assert run["controller"]["speed_gate"] is True
    assert run["controller"]["params"]["gate_table"] == [
        {"entry_speed_mps": 7.5, "feasible": False}, {"entry_speed_mps": 8.5, "feasible": True}]
    parsed = parse_run_spec(run, spec["session"]["nuisance"])
    assert parsed.speed_gate and parsed.params["gate_table"][0]["feasible"] is False


def test_gated_arm_without_rows_at_its_angle_is_refused(ci):
    arm = ci.studies[GATE].arm("dart_gated")
    condition = ci.studies[GATE].conditions[0]
    with pytest.raises(ValueError, match="speed-gated: the calibration tables are required"):
        expand.controller_of(ci, GATE, arm, condition, None)
    other = [{**r, "angle_deg": 25.0} for r in _ci_gate_rows()]
    with pytest.raises(ProtocolError) as info:
        expand.controller_of(ci, GATE, arm, condition, {gatetable.TABLE: other})
    assert info.value.file.endswith(f"{CAL}/gate.parquet")
    assert info.value.rule == "no gate-table rows at the condition's class and ramp angle"


# --- protocol refusals ------------------------------------------------------------------

def _refused(protocol_dir):
    with pytest.raises(ProtocolError) as info:
        protocol.load("ci", protocol_dir)
    return info.value


def _edit(protocol_dir, study, change):
    edit_yaml(protocol_dir / "studies" / f"{study}.yaml", change)


def _angle_25(d):
    d["conditions"][0].update(terrain="tabletop_25")


@pytest.mark.parametrize(("study", "change", "field", "rule"), [
    (GATE, lambda d: d.pop("calibrated_by"), "calibrated_by",
     "required: the study has a selector arm"),
    (GATE, lambda d: (d.pop("calibrated_by"), d["arms"].pop(1)), "calibrated_by",
     "required: the study has a speed-gated arm"),
    (CAL, lambda d: d["calibration"].pop("gate_rule"), "calibrated_by",
     "the calibration study has no gate_rule"),
    (GATE, _angle_25, "conditions[0].terrain", "terrain has no profile class"),
    (GATE, lambda d: d["arms"][0].update(params={"gate_table": []}),
     "arms[0].params.gate_table", "the gate table is embedded by the pipeline"),
    (CAL, lambda d: d["calibration"]["gate_rule"].update(min_success_rate=1.2),
     "calibration.gate_rule.min_success_rate", "schema rule 'maximum'"),
    (CAL, lambda d: d["calibration"]["gate_rule"].update(max_landing_pitch_error_deg=0),
     "calibration.gate_rule.max_landing_pitch_error_deg", "schema rule 'exclusiveMinimum'"),
], ids=["no-calibration-selector", "no-calibration-gated", "no-gate-rule", "unclassed",
        "hand-written-table", "rate-range", "pitch-bound"])
def test_malformed_gated_study_names_the_field(protocol_dir, study, change, field, rule):
    _edit(protocol_dir, study, change)
    err = _refused(protocol_dir)
    expected = GATE if field in ("calibrated_by", "conditions[0].terrain") else study
    assert err.file.endswith(f"studies/{expected}.yaml")
    assert (err.field, err.rule) == (field, rule)


def test_gated_condition_at_an_uncalibrated_angle_is_refused(protocol_dir):
    _edit(protocol_dir, CAL, lambda d: d["calibration"]["profile_classes"].update(
        tabletop_25="ci_tabletop_r1"))
    _edit(protocol_dir, GATE, _angle_25)
    err = _refused(protocol_dir)
    assert err.file.endswith(f"studies/{GATE}.yaml")
    assert (err.field, err.rule) == ("conditions[0].terrain",
                                     "ramp angle not calibrated for the speed gate")
    assert "at 25 deg" in err.detail and "its angles: 20" in err.detail


def test_gated_condition_without_a_ramp_angle_is_refused(protocol_dir):
    _edit(protocol_dir, CAL, lambda d: d["calibration"]["profile_classes"].update(
        flat="ci_tabletop_r1"))
    _edit(protocol_dir, GATE, lambda d: d["conditions"][0].update(
        terrain="flat", terrain_overrides={}))
    err = _refused(protocol_dir)
    assert (err.field, err.rule) == ("conditions[0].terrain",
                                     "a speed-gated arm needs a ramp angle")


def test_a_gate_table_in_controllers_yaml_is_refused(protocol_dir):
    edit_yaml(protocol_dir / "controllers.yaml", lambda d: d["controllers"]["dart_gated"]
              .update(params={"gate_table": [{"entry_speed_mps": 8.0, "feasible": True}]}))
    err = _refused(protocol_dir)
    assert err.file.endswith("controllers.yaml")
    assert (err.field, err.rule) == ("controllers.dart_gated.params.gate_table",
                                     "the gate table is embedded by the pipeline")
