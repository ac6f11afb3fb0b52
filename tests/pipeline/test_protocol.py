"""Schema and semantic validation of protocol files: messages name file, field, rule."""

import subprocess
import sys

import pytest

from pipeline import protocol
from pipeline.protocol.errors import ProtocolError

from .conftest import REPO, TEST_PROTOCOL, edit_yaml, repository_protocol


@pytest.mark.parametrize("profile", ["ci", "default"])
def test_repository_profiles_are_valid(profile):
    proto = protocol.load(profile, repository_protocol(profile))
    assert len(proto.sha256) == 64
    assert set(proto.studies) == set(proto.profile_doc["studies"])


def _refused(protocol_dir, profile="ci"):
    with pytest.raises(ProtocolError) as info:
        protocol.load(profile, protocol_dir)
    return info.value


def _edit_study(protocol_dir, change, study="ci_static"):
    edit_yaml(protocol_dir / "studies" / f"{study}.yaml", change)


def test_missing_field_names_file_and_field(protocol_dir):
    _edit_study(protocol_dir, lambda d: d.pop("sessions"))
    err = _refused(protocol_dir)
    assert err.file.endswith("studies/ci_static.yaml")
    assert err.field == "sessions"
    assert "required" in err.rule
    assert "ci_static.yaml: field 'sessions'" in str(err)


def test_wrong_type_names_nested_field(protocol_dir):
    _edit_study(protocol_dir, lambda d: d["conditions"][0].update(entry_speed_mps="fast"))
    err = _refused(protocol_dir)
    assert err.field == "conditions[0].entry_speed_mps"
    assert "type" in err.rule and "'fast'" in err.detail


def test_wrong_type_of_count(protocol_dir):
    _edit_study(protocol_dir, lambda d: d.update(sessions="two"))
    err = _refused(protocol_dir)
    assert (err.field, err.rule) == ("sessions", "schema rule 'type'")


def test_misspelt_key_is_named(protocol_dir):
    _edit_study(protocol_dir, lambda d: d.update(sesions=3))
    err = _refused(protocol_dir)
    assert err.field == "sesions" and "additionalProperties" in err.rule


@pytest.mark.parametrize(("text", "key", "line"), [
    ("sessions: 3\n", "sessions", 1),                       # the file has sessions already
    ("extra:\n  - {id: a, controller: neutral, id: b}\n", "id", 2),     # nested, flow style
])
def test_repeated_key_is_refused_with_its_line(protocol_dir, text, key, line):
    """PyYAML would keep the last of two equal keys; a protocol file may not repeat one."""
    path = protocol_dir / "studies" / "ci_static.yaml"
    lines = path.read_text(encoding="utf-8").splitlines(keepends=True)
    path.write_text("".join(lines) + text, encoding="utf-8")
    err = _refused(protocol_dir)
    assert err.file.endswith("studies/ci_static.yaml")
    assert (err.field, err.rule) == (key, "duplicate key")
    assert err.detail.startswith(f"line {len(lines) + line}:")


def test_unknown_study_in_profile(protocol_dir):
    edit_yaml(protocol_dir / "profiles" / "ci.yaml", lambda d: d["studies"].append("nope"))
    err = _refused(protocol_dir)
    assert err.file.endswith("profiles/ci.yaml")
    index = len(protocol.load("ci", TEST_PROTOCOL).profile_doc["studies"])
    assert (err.field, err.rule) == (f"studies[{index}]", "unknown study")


def test_unknown_controller(protocol_dir):
    _edit_study(protocol_dir, lambda d: d["arms"][1].update(controller="warp_drive"))
    err = _refused(protocol_dir)
    assert (err.field, err.rule) == ("arms[1].controller", "unknown controller")


def test_controller_action_not_available(protocol_dir):
    edit_yaml(protocol_dir / "controllers.yaml",
              lambda d: d["controllers"]["neutral"].update(action="warp"))
    err = _refused(protocol_dir)
    assert err.file.endswith("controllers.yaml")
    assert err.field == "controllers.neutral.action"


def test_unknown_terrain_and_noise(protocol_dir):
    _edit_study(protocol_dir, lambda d: d["conditions"][0].update(terrain="moon"))
    assert _refused(protocol_dir).field == "conditions[0].terrain"


def test_unknown_noise_model(protocol_dir):
    _edit_study(protocol_dir, lambda d: d.update(noise="loud"))
    err = _refused(protocol_dir)
    assert (err.field, err.rule) == ("noise", "unknown noise model")


@pytest.mark.parametrize("sessions", [1, 0, -3])
def test_sessions_below_two(protocol_dir, sessions):
    _edit_study(protocol_dir, lambda d: d.update(sessions=sessions))
    err = _refused(protocol_dir)
    assert err.field == "sessions" and ">= 2" in err.rule and str(sessions) in err.detail


def test_repetitions_below_one(protocol_dir):
    _edit_study(protocol_dir, lambda d: d.update(pairs_per_session=0))
    err = _refused(protocol_dir)
    assert err.field == "pairs_per_session" and ">= 1" in err.rule


def test_duplicate_arm(protocol_dir):
    _edit_study(protocol_dir, lambda d: d["arms"].append(dict(d["arms"][0])))
    err = _refused(protocol_dir)
    assert err.field == "arms[0].id" and err.rule == "duplicate id"


def test_contrast_arm_not_in_study(protocol_dir):
    edit_yaml(protocol_dir / "claims" / "ci_static.yaml",
              lambda d: d["contrasts"][0].update(arm_a="dart"))
    err = _refused(protocol_dir)
    assert err.file.endswith("claims/ci_static.yaml")
    assert (err.field, err.rule) == ("contrasts[0].arm_a", "unknown arm")


def test_contrast_condition_not_in_study(protocol_dir):
    edit_yaml(protocol_dir / "claims" / "ci_static.yaml",
              lambda d: d["contrasts"][0].update(condition="a40_v13"))
    assert _refused(protocol_dir).field == "contrasts[0].condition"


def _weighted(weights, **extra):
    """Turn ci_static's contrast into a weights contrast (arm_a/arm_b dropped)."""
    def change(contrast):
        contrast.pop("arm_a"), contrast.pop("arm_b")
        contrast.update(weights=weights, **extra)
    return change


@pytest.mark.parametrize(("change", "field", "rule", "detail"), [
    (lambda c: c.update(weights={"nose_up": 1, "neutral": -1}),
     "contrasts[0].weights", "schema rule 'not'", "either arm_a and arm_b or weights"),
    (_weighted({"nose_up": 1, "neutral": -1}, arm_a="nose_up"),
     "contrasts[0].arm_a", "schema rule 'not'", "either arm_a and arm_b or weights"),
    (_weighted({"nose_up": 1, "dart": -1}),
     "contrasts[0].weights.dart", "unknown arm", "'dart' is not an arm of study 'ci_static'"),
    (_weighted({"nose_up": 1, "neutral": -0.5}),
     "contrasts[0].weights", "weights must sum to zero", "sum is 0.5"),
    (_weighted({"nose_up": 1}),
     "contrasts[0].weights", "schema rule 'minProperties'", "does not have enough properties"),
    (_weighted({"nose_up": 1, "neutral": 0}),
     "contrasts[0].weights.neutral", "schema rule 'not'", "nonzero; leave the arm out (got 0)"),
    (_weighted({"nose_up": True, "neutral": -1}),
     "contrasts[0].weights.nose_up", "schema rule 'type'", "not of type 'number'"),
    (lambda c: c.pop("arm_b"),
     "contrasts[0].arm_b", "schema rule 'required'", "'arm_b' is a required property"),
], ids=["both", "weights_and_arm_a", "unknown_arm", "sum", "one_arm", "zero", "bool",
        "arm_b_missing"])
def test_bad_weights_contrast_names_the_field(protocol_dir, change, field, rule, detail):
    _assert_contrast_refused(protocol_dir, change, field, rule, detail)


def _assert_contrast_refused(protocol_dir, change, field, rule, detail):
    """``change`` the first contrast of claims/ci_static.yaml; the load names the field."""
    edit_yaml(protocol_dir / "claims" / "ci_static.yaml",
              lambda d: change(d["contrasts"][0]))
    err = _refused(protocol_dir)
    assert err.file.endswith("claims/ci_static.yaml")
    assert (err.field, err.rule) == (field, rule)
    assert detail in err.detail


def test_weights_summing_to_zero_within_rounding_are_accepted(protocol_dir):
    edit_yaml(protocol_dir / "studies" / "ci_static.yaml",
              lambda d: d["arms"].append({"id": "nose_down", "controller": "static_nose_down"}))
    weights = {"nose_up": 0.1, "nose_down": 0.2, "neutral": -0.3}   # float sum 5.6e-17
    edit_yaml(protocol_dir / "claims" / "ci_static.yaml",
              lambda d: _weighted(weights)(d["contrasts"][0]))
    (spec,) = protocol.load("ci", protocol_dir).contrasts("ci_static")
    assert spec["weights"] == weights and "arm_a" not in spec


def test_family_study_not_in_profile(protocol_dir):
    edit_yaml(protocol_dir / "claims" / "ci_static.yaml",
              lambda d: d.update(study="first_contact_35_13"))
    err = _refused(protocol_dir)
    assert (err.field, err.rule) == ("study", "unknown study")


def test_unknown_endpoint(protocol_dir):
    edit_yaml(protocol_dir / "claims" / "ci_static.yaml",
              lambda d: d["contrasts"][0].update(endpoint="happiness"))
    assert _refused(protocol_dir).field == "contrasts[0].endpoint"


def test_bad_distribution(protocol_dir):
    edit_yaml(protocol_dir / "noise.yaml",
              lambda d: d["models"]["static"]["session"].update(
                  friction_scale={"dist": "normal", "mean": 1.0}))
    err = _refused(protocol_dir)
    assert err.file.endswith("noise.yaml")
    assert err.field.startswith("models.static.session.friction_scale")


def test_study_id_must_match_file_name(protocol_dir):
    _edit_study(protocol_dir, lambda d: d.update(study="other_name"))
    err = _refused(protocol_dir)
    assert err.field == "study" and "file name" in err.rule


def test_unknown_profile(protocol_dir):
    err = _refused(protocol_dir, profile="nonexistent")
    assert "unknown protocol profile" in err.rule and "ci" in err.detail


def test_cli_reports_file_and_field(protocol_dir, tmp_path):
    _edit_study(protocol_dir, lambda d: d.update(pairs_per_session=0))
    done = subprocess.run([sys.executable, "-m", "pipeline", "--protocol-dir", str(protocol_dir),
                           "check", "--profile", "ci", "--out", str(tmp_path / "c.json")],
                          cwd=REPO, capture_output=True, text=True)
    assert done.returncode == 2
    assert "studies/ci_static.yaml: field 'pairs_per_session'" in done.stderr
    assert not (tmp_path / "c.json").exists()


def test_terrain_override_is_checked_against_the_terrain_schema(protocol_dir):
    edit_yaml(protocol_dir / "studies" / "ci_jump.yaml",
              lambda d: d["conditions"][0]["terrain_overrides"].update(rise_m="high"))
    err = _refused(protocol_dir)
    assert err.file.endswith("studies/ci_jump.yaml")
    assert err.field == "conditions[0].terrain_overrides" and "rise_m" in err.detail


def test_vehicle_override_is_checked_against_the_vehicle_schema(protocol_dir):
    _edit_study(protocol_dir, lambda d: d.update(vehicle_overrides={"mass": {"scale": "big"}}))
    err = _refused(protocol_dir)
    assert err.field == "vehicle_overrides" and "mass.scale" in err.detail


def _two_conditions(protocol_dir):
    edit_yaml(protocol_dir / "studies" / "ci_static.yaml",
              lambda d: d["conditions"].append({"id": "flat_v1", "terrain": "flat",
                                                "entry_speed_mps": 1.0}))


def _across(conditions, **extra):
    """Turn ci_static's contrast into a condition-weighted one (condition dropped)."""
    def change(contrast):
        contrast.pop("condition")
        contrast.update(conditions=conditions, **extra)
    return change


@pytest.mark.parametrize(("change", "field", "rule", "detail"), [
    (lambda c: c.update(conditions={"flat_v0": 1, "flat_v1": -1}),
     "contrasts[0].conditions", "schema rule 'not'", "either condition or conditions"),
    (_across({"flat_v0": 1, "flat_v1": -1}, weights={"nose_up": 1, "neutral": -1}),
     "contrasts[0].weights", "schema rule 'not'", "takes arm_a and arm_b, not weights"),
    (_across({"flat_v0": 1, "flat_v9": -1}),
     "contrasts[0].conditions.flat_v9", "unknown condition",
     "'flat_v9' is not a condition of study 'ci_static'"),
    (_across({"flat_v0": 1, "flat_v1": -0.5}),
     "contrasts[0].conditions", "weights must sum to zero", "sum is 0.5"),
    (_across({"flat_v0": 1}),
     "contrasts[0].conditions", "schema rule 'minProperties'", "does not have enough"),
    (_across({"flat_v0": 1, "flat_v1": 0}),
     "contrasts[0].conditions.flat_v1", "schema rule 'not'", "nonzero; leave the condition out"),
    (_across({"flat_v0": 1, "flat_v1": -1}, arm_b="dart"),
     "contrasts[0].arm_b", "unknown arm", "'dart' is not an arm of study 'ci_static'"),
], ids=["both", "with_weights", "unknown_condition", "sum", "one_condition", "zero",
        "unknown_arm"])
def test_bad_condition_weighted_contrast_names_the_field(protocol_dir, change, field, rule,
                                                         detail):
    _two_conditions(protocol_dir)
    _assert_contrast_refused(protocol_dir, change, field, rule, detail)


def test_condition_weighted_contrast_reaches_the_spec(protocol_dir):
    _two_conditions(protocol_dir)
    edit_yaml(protocol_dir / "claims" / "ci_static.yaml",
              lambda d: _across({"flat_v1": 0.5, "flat_v0": -0.5})(d["contrasts"][0]))
    (spec,) = protocol.load("ci", protocol_dir).contrasts("ci_static")
    assert spec["conditions"] == {"flat_v1": 0.5, "flat_v0": -0.5} and "condition" not in spec
    assert (spec["arm_a"], spec["arm_b"]) == ("nose_up", "neutral")


CROSS = "claims/ci_cross_study.yaml"


def _cross(change):
    """``change(family)`` of claims/ci_cross_study.yaml (studies ci_ladder, ci_jump; one
    contrast with terms ci_ladder/a20_r1_v8 and ci_jump/a20_r1_v8, preset - natural)."""
    return lambda protocol_dir: edit_yaml(protocol_dir / CROSS, change)


def _term(k, **values):
    return _cross(lambda d: d["contrasts"][0]["terms"][k].update(values))


def _terms(change):
    return _cross(lambda d: change(d["contrasts"][0]["terms"]))


@pytest.mark.parametrize(("edit", "file", "field", "rule", "detail"), [
    (_cross(lambda d: d.update(study="ci_jump")), CROSS, "studies", "schema rule 'not'",
     "either study (one study) or studies"),
    (_cross(lambda d: d.update(studies=["ci_jump"])), CROSS, "studies",
     "schema rule 'minItems'", "is too short"),
    (_cross(lambda d: d["studies"].append("ci_nowhere")), CROSS, "studies[2]",
     "unknown study", "'ci_nowhere' is not a study of profile 'ci'"),
    (_cross(lambda d: d["studies"].append("ci_static")), CROSS, "studies[2]",
     "study used by no term", "'ci_static'"),
    (_term(0, study="ci_static"), CROSS, "contrasts[0].terms[0].study",
     "study not in the family", "'ci_static' is not in studies (ci_ladder, ci_jump)"),
    (_term(0, condition="a20_r1_v9"), CROSS, "contrasts[0].terms[0].condition",
     "unknown condition", "'a20_r1_v9' is not a condition of study 'ci_ladder'"),
    (_term(1, arm_b="dart"), CROSS, "contrasts[0].terms[1].arm_b", "unknown arm",
     "'dart' is not an arm of study 'ci_jump'"),
    (_term(1, arm_b="preset"), CROSS, "contrasts[0].terms[1].arm_b",
     "arms of a term must differ", "both are 'preset'"),
    (_term(1, weight=-0.5), CROSS, "contrasts[0].terms", "weights must sum to zero",
     "sum is 0.5 over terms[0]: 1, terms[1]: -0.5"),
    (_term(1, weight=0), CROSS, "contrasts[0].terms[1].weight", "schema rule 'not'",
     "nonzero; leave the term out"),
    (_term(1, study="ci_ladder"), CROSS, "contrasts[0].terms[1]", "duplicate term",
     "also terms[0]"),
    (_terms(lambda t: t[1].update(study="ci_ladder", condition="a20_r1_v7_5")), CROSS,
     "contrasts[0].terms", "a cross-study contrast spans at least two studies",
     "every term is of study 'ci_ladder'"),
    (_terms(lambda t: t.pop()), CROSS, "contrasts[0].terms", "schema rule 'minItems'",
     "is too short"),
    (_term(0, endpoint="takeoff_pitch_rad"), CROSS, "contrasts[0].terms[0].endpoint",
     "schema rule 'additionalProperties'", "'endpoint' was unexpected"),
    (_cross(lambda d: d["contrasts"][0].update(arm_a="preset")), CROSS,
     "contrasts[0].arm_a", "schema rule 'not'", "arms in each of its terms"),
    (_cross(lambda d: d["contrasts"][0].update(gates="strict")), CROSS,
     "contrasts[0].gates", "unknown gate set", "'strict'"),
    (_cross(lambda d: d["contrasts"].append(
        {"id": "ci_x_plain", "status": "descriptive", "condition": "a20_r1_v8",
         "arm_a": "preset", "arm_b": "natural", "endpoint": "takeoff_pitch_rad",
         "alternative": "two-sided", "gates": "descriptive"})), CROSS, "contrasts[1]",
     "a cross-study family holds cross-study contrasts", "contrast 'ci_x_plain' has no terms"),
    (_cross(lambda d: d["contrasts"][0].update(id="ci_takeoff_pitch_preset_vs_natural")),
     CROSS, "contrasts[0].id", "duplicate contrast id", "claims/ci_jump.yaml"),
], ids=["study_and_studies", "one_study", "unknown_study", "unused_study",
        "term_study_not_in_family", "unknown_condition", "unknown_arm", "same_arms", "sum",
        "zero", "duplicate_term", "one_study_in_terms", "one_term",
        "endpoint_in_term", "arm_beside_terms", "unknown_gates", "plain_contrast",
        "duplicate_id"])
def test_bad_cross_study_family_names_the_field(protocol_dir, edit, file, field, rule,
                                                detail):
    edit(protocol_dir)
    err = _refused(protocol_dir)
    assert err.file.endswith(file)
    assert (err.field, err.rule) == (field, rule)
    assert detail in err.detail


def test_cross_study_term_at_a_located_condition_is_refused(protocol_dir):
    edit_yaml(protocol_dir / CROSS, lambda d: (
        d.update(studies=["ci_stage2", "ci_jump"]),
        d["contrasts"][0]["terms"][0].update(study="ci_stage2", condition="located_gap",
                                             arm_a="static_dart", arm_b="dart")))
    err = _refused(protocol_dir)
    assert (err.field, err.rule) == ("contrasts[0].terms[0].condition",
                                     "a cross-study term needs a fixed condition")
    assert "'located_gap' of study 'ci_stage2' is located from stage 1" in err.detail


def test_terms_in_a_family_of_one_study_are_refused(protocol_dir):
    def to_terms(d):
        contrast = d["contrasts"][0]
        for key in ("condition", "arm_a", "arm_b"):
            contrast.pop(key)
        contrast["terms"] = [
            {"study": "ci_jump", "condition": "a20_r1_v8", "arm_a": "preset",
             "arm_b": "natural", "weight": 1},
            {"study": "ci_ladder", "condition": "a20_r1_v8", "arm_a": "preset",
             "arm_b": "natural", "weight": -1}]
    edit_yaml(protocol_dir / "claims" / "ci_jump.yaml", to_terms)
    err = _refused(protocol_dir)
    assert err.file.endswith("claims/ci_jump.yaml")
    assert (err.field, err.rule) == ("contrasts[0].terms", "terms need a cross-study family")


def test_cross_study_contrast_reaches_the_spec():
    proto = protocol.load("ci", TEST_PROTOCOL)
    assert proto.cross_study_families == ["ci_cross_study"]
    (spec,) = proto.cross_study_contrasts("ci_cross_study")
    assert spec["family"] == "ci_cross_study" and spec["gates"] == proto.gate_sets["descriptive"]
    assert [(t["study"], t["weight"]) for t in spec["terms"]] == [("ci_ladder", 1),
                                                                   ("ci_jump", -1)]
    assert all(s["id"] != spec["id"] for study in proto.studies
               for s in proto.contrasts(study))
