"""Calibration and selector studies: validation messages, points, tables, embedding."""

import math

import pandas as pd
import pytest
import yaml

import provenance
from pipeline import calibration, layout, protocol
from pipeline.protocol.errors import ProtocolError
from pipeline.protocol.points import calibration_points
from pipeline.sessions import embedding, expand, seeds
from sim.control.selector import VARIANTS

from .conftest import REPO, TEST_PROTOCOL, edit_yaml, repository_protocol

CAL, SEL = "ci_calibration", "ci_selector"


@pytest.fixture(scope="module")
def ci():
    return protocol.load("ci", TEST_PROTOCOL)


def _refused(protocol_dir, profile="ci"):
    with pytest.raises(ProtocolError) as info:
        protocol.load(profile, protocol_dir)
    return info.value


def _edit(protocol_dir, study, change):
    edit_yaml(protocol_dir / "studies" / f"{study}.yaml", change)


# --- validation -------------------------------------------------------------------------

@pytest.mark.parametrize(("change", "field", "rule"), [
    (lambda d: d["calibration"]["outcome_rule"].update(min_preset_rate="high"),
     "calibration.outcome_rule.min_preset_rate", "schema rule 'type'"),
    (lambda d: d["calibration"]["outcome_rule"].update(min_preset_rate=1.5),
     "calibration.outcome_rule.min_preset_rate", "schema rule 'maximum'"),
    (lambda d: d["calibration"].pop("outcome_rule"),
     "calibration.outcome_rule", "schema rule 'required'"),
    (lambda d: d["calibration"].update(profile_class="x"),
     "calibration.profile_class", "schema rule 'additionalProperties'"),
    (lambda d: d["calibration"]["profile_classes"].update(moon="lunar"),
     "calibration.profile_classes.moon", "unknown terrain"),
    (lambda d: d["calibration"].update(profile_classes={"tabletop_35": "tabletop"}),
     "conditions[0].terrain", "terrain has no profile class"),
    (lambda d: d["conditions"][1].update(entry_speed_mps=7.5),
     "conditions[1]", "duplicate calibration point"),
    (lambda d: d["arms"][1].update(controller="static_nose_up"),
     "arms[1].controller", "calibration arms fly the DART airborne law"),
    (lambda d: d["arms"][1].update(controller="dart_s"),
     "arms[1].controller", "calibration arms are neutral or a forced preset"),
    (lambda d: d["arms"][2].update(controller="static_dart"),
     "arms[2].controller", "duplicate calibration action"),
    (lambda d: d["arms"].pop(0),
     "arms", "a calibration study needs a neutral (DART) arm"),
], ids=["rule-type", "rule-range", "rule-missing", "misspelt-key", "unknown-terrain",
        "unclassed-terrain", "duplicate-point", "not-dart", "selector-arm",
        "duplicate-action", "no-neutral"])
def test_malformed_calibration_block_names_the_field(protocol_dir, change, field, rule):
    _edit(protocol_dir, CAL, change)
    err = _refused(protocol_dir)
    assert err.file.endswith(f"studies/{CAL}.yaml")
    assert (err.field, err.rule) == (field, rule)
    assert f"{CAL}.yaml: field '{field}'" in str(err)


def test_calibration_point_needs_a_ramp_angle(protocol_dir):
    def flat(d):
        d["calibration"]["profile_classes"]["flat"] = "flat"
        d["conditions"][0].update(terrain="flat", terrain_overrides={})
    _edit(protocol_dir, CAL, flat)
    err = _refused(protocol_dir)
    assert (err.field, err.rule) == ("conditions[0].terrain",
                                     "a calibration point needs a ramp angle")


@pytest.mark.parametrize(("change", "field", "rule"), [
    (lambda d: d.pop("calibrated_by"), "calibrated_by", "required: the study has a selector arm"),
    (lambda d: d.update(calibrated_by="ci_jump"), "calibrated_by", "unknown calibration study"),
    (lambda d: d["arms"].pop(1), "calibrated_by",
     "the study has no selector or speed-gated arm"),
    (lambda d: d["conditions"][0].update(terrain="tabletop_35", terrain_overrides={}),
     "conditions[0].terrain", "terrain has no profile class"),
    (lambda d: d["arms"][1]["params"]["selector"].update(delta_speed_mps=-1),
     "arms[1].params.selector.delta_speed_mps", "schema rule 'minimum'"),
    (lambda d: d["arms"][1]["params"]["selector"].update(calmap=[]),
     "arms[1].params.selector.calmap", "schema rule 'additionalProperties'"),
], ids=["no-calibration", "not-a-calibration", "no-selector-arm", "unclassed-terrain",
        "bad-override", "table-in-protocol"])
def test_malformed_selector_study_names_the_field(protocol_dir, change, field, rule):
    _edit(protocol_dir, SEL, change)
    err = _refused(protocol_dir)
    assert err.file.endswith(f"studies/{SEL}.yaml")
    assert (err.field, err.rule) == (field, rule)


@pytest.mark.parametrize(("change", "field"), [
    (lambda c: c.pop("params"), "controllers.dart_s.params"),
    (lambda c: c["params"]["selector"].update(variant="greedy"),
     "controllers.dart_s.params.selector.variant"),
    (lambda c: c.update(airborne="none"), "controllers.dart_s.airborne"),
], ids=["no-params", "unknown-variant", "no-dart"])
def test_malformed_selector_controller_names_the_field(protocol_dir, change, field):
    edit_yaml(protocol_dir / "controllers.yaml", lambda d: change(d["controllers"]["dart_s"]))
    err = _refused(protocol_dir)
    assert err.file.endswith("controllers.yaml") and err.field == field


def test_selector_params_on_a_fixed_controller_are_refused(protocol_dir):
    def add(d):
        d["controllers"]["dart"]["params"] = d["controllers"]["dart_s"]["params"]
    edit_yaml(protocol_dir / "controllers.yaml", add)
    err = _refused(protocol_dir)
    assert (err.field, err.rule) == ("controllers.dart.params.selector",
                                     "only a selector controller takes selector params")


def test_duplicate_study_seed_is_refused(protocol_dir):
    _edit(protocol_dir, CAL, lambda d: d.update(seed=9012))
    err = _refused(protocol_dir)
    assert (err.field, err.rule) == ("seed", "duplicate study seed")
    assert "ci_calibration" in err.detail or "ci_selector" in err.detail


def test_schema_variants_are_the_selector_variants():
    schema = yaml.safe_load((REPO / "workflow/schemas/controllers.schema.yaml").read_text())
    assert tuple(schema["$defs"]["selector"]["properties"]["variant"]["enum"]) == VARIANTS


# --- points, seeds, tables --------------------------------------------------------------

def test_points_are_class_designed_angle_and_commanded_speed():
    default = protocol.load("default", REPO / "protocol")
    points = calibration_points(default, "calibration_tabletop")
    assert points["a35_v13"] == {"profile_class": "tabletop", "angle_deg": 35.0,
                                 "speed_mps": 13.0}
    assert {p["angle_deg"] for p in points.values()} == {30.0, 35.0, 40.0}


@pytest.mark.parametrize("profile", ["ci", "default"])
def test_calibration_sessions_are_disjoint_from_evaluation_sessions(profile):
    proto = protocol.load(profile, repository_protocol(profile))
    def session_seeds(study_ids):
        return {seeds.session_seed(seeds.session_entropy(
                    proto.studies[s].seed, proto.sha256, s, c, n))
                for s in study_ids for c, n in layout.sessions_of(proto.studies[s])}
    calibrating = session_seeds(proto.calibration_studies)
    others = session_seeds([s for s in proto.studies if s not in proto.calibration_studies])
    assert calibrating and others and not calibrating & others


def _calibration_run_table():
    """A synthetic run table of ci_calibration: 2 points x 2 sessions x 1 pair x 3 arms."""
    rows = []
    for condition, speed in (("a20_r1_v7_5", 7.5), ("a20_r1_v8_5", 8.5)):
        for session in (1, 2):
            for arm, action, shift in (("dart", "neutral", 0.0), ("static_dart", "static", 0.1),
                                       ("timed_dart", "timed", 0.05)):
                row = {"condition": condition, "session": session, "pair": 1, "arm": arm,
                       "controller_action": action, "entry_speed_target_mps": speed,
                       "gate_timebase_ok": True, "post_touchdown_ok": action != "neutral",
                       "takeoff_pitch_rad": 0.2 + shift + 0.01 * session,
                       "takeoff_pitch_rate_radps": -0.9 + shift,
                       "takeoff_wheel_speed_mean_radps": 60.0 + speed,
                       "flight_time_s": 0.6 + 0.01 * speed, "theta_surf_rad": 0.0}
                row.update({f"takeoff_wheel_speed_radps_{c}": 60.0 + speed
                            for c in ("fl", "fr", "rl", "rr")})
                rows.append(row)
    return pd.DataFrame(rows)


def test_tables_are_built_from_the_keyed_calibration_runs(ci):
    frame = _calibration_run_table()
    frame.loc[0, "gate_timebase_ok"] = False          # a35 point, session 1, DART arm
    runs, excluded = calibration.calibration_runs(ci, CAL, frame)
    assert excluded == 1 and len(runs) == len(frame) - 1
    assert set(runs["profile_class"]) == {"ci_tabletop_r1"}
    assert set(runs["speed_mps"]) == {7.5, 8.5} and set(runs["angle_deg"]) == {20.0}
    calmap = calibration.build(ci, CAL, runs, "calmap")
    assert set(calmap["action"]) == {"static", "timed"}
    slow = calmap[(calmap["action"] == "static") & (calmap["speed_mps"] == 7.5)].iloc[0]
    assert slow["n_pairs"] == 1 and math.isclose(slow["d_theta0_rad"], 0.1)
    outcome = calibration.build(ci, CAL, runs, "outcome")
    assert set(outcome["rule_min_success_difference"]) == {0}
    assert outcome["eligible"].all()
    baseline = calibration.build(ci, CAL, runs, "baseline")
    assert list(baseline["n_runs"]) == [1, 2]


def test_digest_is_of_the_content_only(tmp_path, ci):
    runs, _ = calibration.calibration_runs(ci, CAL, _calibration_run_table())
    frame = calibration.build(ci, CAL, runs, "calmap")
    path = tmp_path / "calmap.parquet"
    provenance.write_table(frame, path, {"anything": 1})
    assert calibration.digest(pd.read_parquet(path)) == calibration.digest(frame)
    changed = frame.assign(d_theta0_rad=frame["d_theta0_rad"] + 1e-9)
    assert calibration.digest(changed) != calibration.digest(frame)


# --- embedding into the session spec ----------------------------------------------------

def _tables(ci):
    runs, _ = calibration.calibration_runs(ci, CAL, _calibration_run_table())
    rows = {t: calibration.records(calibration.build(ci, CAL, runs, t))
            for t in calibration.TABLES}
    rows["calmap"].append({**rows["calmap"][0], "profile_class": "other"})
    return rows


def test_selector_spec_embeds_the_rows_of_its_class_and_sim_accepts_it(ci):
    from sim.spec import parse_run_spec

    spec = expand.session_spec(ci, SEL, "a20_r1_v8", 1, {"protocol_sha256": "x"}, _tables(ci))
    selector_runs = [r for r in spec["runs"] if r["controller"]["action"] == "selector"]
    assert len(selector_runs) == ci.studies[SEL].pairs_per_session
    params = selector_runs[0]["controller"]["params"]["selector"]
    assert params["profile_class"] == "ci_tabletop_r1"
    assert {r["profile_class"] for t in calibration.TABLES for r in params[t]} == \
        {"ci_tabletop_r1"}
    assert params["variant"] == "joint" and params["n_min_mps2"] == 2.0   # controller
    assert params["delta_angle_deg"] == 0.0                               # arm override
    assert params["support"]["calmap_radius"] == {"static": 0.75, "timed": 0.75}
    parsed = parse_run_spec(selector_runs[0], spec["session"]["nuisance"])
    assert parsed.params["selector"].profile_class == "ci_tabletop_r1"


def test_selector_spec_without_tables_or_class_rows_is_refused(ci):
    with pytest.raises(ValueError, match="calibration tables are required"):
        expand.session_spec(ci, SEL, "a20_r1_v8", 1, {})
    tables = {**_tables(ci), "baseline": []}
    with pytest.raises(ProtocolError) as info:
        expand.session_spec(ci, SEL, "a20_r1_v8", 1, {}, tables)
    assert info.value.field == "profile_class" and "baseline.parquet" in info.value.file


def test_sessions_from_other_calibration_tables_are_refused(ci, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    runs, _ = calibration.calibration_runs(ci, CAL, _calibration_run_table())
    for table in calibration.TABLES:
        provenance.write_table(calibration.build(ci, CAL, runs, table),
                               embedding.table_path(CAL, table),
                               {"protocol_sha256": ci.sha256})
    current = embedding.load(ci, SEL).entry
    assert embedding.check_sessions(ci, SEL, {"s1": current}) == current
    stale = {**current, "sha256": {**current["sha256"], "calmap": "0" * 64}}
    with pytest.raises(ProtocolError) as info:
        embedding.check_sessions(ci, SEL, {"s1": current, "s2": stale})
    assert info.value.file == "s2"
    assert info.value.rule == "session built from other calibration tables"
