"""Located conditions, stage 2 of boundary location (docs/protocol.md, located conditions;
docs/pipeline.md, make run: two invocations): resolution from the stage-2 lock, refusals, seeds, and
contrasts that did not run."""

import json
import math

import pandas as pd
import pytest

from pipeline import layout, protocol, tables
from pipeline.protocol import freeze, located
from pipeline.protocol.errors import ProtocolError
from pipeline.protocol.model import Condition
from pipeline.sessions import expand

from .conftest import edit_yaml

PROFILE, STUDY = "ci", "ci_stage2"


def _lock(protocol_dir, **chosen):
    """Write the stage-2 lock (``_lock_path``) with a selection per boundary study of the ci
    profile:
    ``chosen[source]`` is a condition id, or None for "no point"."""
    sha = protocol.load(PROFILE, protocol_dir).sha256
    selections = {
        f"{PROFILE}/{source}": {
            "protocol_sha256": sha, "stage1_sha256": f"{source}-records",
            "rule": {"kind": "x"}, "reason": f"{source} reason",
            "chosen": None if condition is None else {"condition": condition}}
        for source, condition in chosen.items()}
    _lock_path(protocol_dir).write_text(json.dumps({"format": 1, "selections": selections}))


def _lock_path(protocol_dir):
    """Where a test's stage-2 lock lives: results/stage2.lock beside the protocol copy."""
    path = protocol_dir.parent / layout.STAGE2_LOCK
    path.parent.mkdir(parents=True, exist_ok=True)
    return path


def _load(protocol_dir):
    """The ci profile with its located conditions resolved from the test's lock."""
    return protocol.load(PROFILE, protocol_dir, stage2_lock=_lock_path(protocol_dir))


def _conditions(proto):
    return {c.id: c for c in proto.studies[STUDY].conditions}


def test_without_a_lock_the_located_conditions_are_pending(protocol_dir):
    proto = _load(protocol_dir)
    states = located.of_study(proto.located, STUDY)
    assert {c: s.status for c, s in states.items()} == {
        "located_gap": located.PENDING, "located_valley": located.PENDING}
    assert list(_conditions(proto)) == ["a20_r1_v8"]
    with pytest.raises(ProtocolError) as info:
        expand.session_spec(proto, STUDY, "located_gap", 1, {})
    assert info.value.rule == "located condition not run (pending)"
    with pytest.raises(ProtocolError, match="located condition pending"):
        tables.not_run_contrasts(proto, STUDY, proto.contrasts(STUDY))


def test_a_locked_choice_gives_the_stage1_terrain_and_speed(protocol_dir):
    _lock(protocol_dir, ci_boundary="a25_r1_v8_5", ci_ladder=None)
    proto = _load(protocol_dir)
    conditions = _conditions(proto)
    assert list(conditions) == ["a20_r1_v8", "located_gap"]
    source = proto.studies["ci_boundary"].condition("a25_r1_v8_5")
    assert conditions["located_gap"] == Condition(
        "located_gap", source.terrain, source.entry_speed_mps, source.terrain_overrides,
        located_from="ci_boundary", stage1_condition="a25_r1_v8_5")
    spec = expand.session_spec(proto, STUDY, "located_gap", 2, {})
    assert {r["entry_speed_mps"] for r in spec["runs"]} == {8.5}
    assert {r["terrain"]["angle_deg"] for r in spec["runs"]} == {25.0}
    assert proto.declared_studies[STUDY].conditions[1] == Condition(
        "located_gap", located_from="ci_boundary")
    assert tables.located_provenance(proto, STUDY)["located"]["located_gap"][
        "stage1_condition"] == "a25_r1_v8_5"


def test_no_point_drops_the_condition_and_its_contrasts_do_not_run(protocol_dir):
    _lock(protocol_dir, ci_boundary="a20_r1_v7_5", ci_ladder=None)
    proto = _load(protocol_dir)
    assert "located_valley" not in _conditions(proto)
    with pytest.raises(ProtocolError, match=r"located condition not run \(none\)"):
        expand.session_spec(proto, STUDY, "located_valley", 1, {})
    assert tables.not_run_contrasts(proto, STUDY, proto.contrasts(STUDY)) == {
        "ci_s2_ok_located_valley": "located from 'ci_ladder': ci_ladder reason"}


def test_the_choice_does_not_steer_seeds(protocol_dir):
    _lock(protocol_dir, ci_boundary="a20_r1_v7_5", ci_ladder=None)
    first = expand.session_spec(_load(protocol_dir), STUDY, "located_gap", 1,
                                {})
    _lock(protocol_dir, ci_boundary="a25_r1_v8_5", ci_ladder=None)
    second = expand.session_spec(_load(protocol_dir), STUDY, "located_gap",
                                 1, {})
    assert first["session"]["seed"] == second["session"]["seed"]
    assert [r["nuisance"] for r in first["runs"]] == [r["nuisance"] for r in second["runs"]]
    assert first["runs"][0]["entry_speed_mps"] != second["runs"][0]["entry_speed_mps"]


def test_a_lock_of_another_protocol_hash_is_refused_at_load(protocol_dir):
    _lock(protocol_dir, ci_boundary="a20_r1_v7_5")
    edit_yaml(protocol_dir / "studies" / "ci_jump.yaml", lambda d: d.update(seed=9999))
    with pytest.raises(ProtocolError) as info:
        _load(protocol_dir)
    assert info.value.file.endswith("stage2.lock")
    assert info.value.field == "selections.ci/ci_boundary.protocol_sha256"
    assert info.value.rule == "protocol re-frozen after the stage-2 lock"


def test_an_unfrozen_edit_is_named_before_the_lock_is_blamed(protocol_dir):
    """With a stage-2 lock present, an edit that was not re-frozen is refused as the edit
    (naming the file), not as a protocol re-frozen after the lock."""
    _lock(protocol_dir, ci_boundary="a20_r1_v7_5", ci_ladder=None)
    freeze.freeze(protocol_dir, ["ci"])
    _load(protocol_dir)   # frozen and locked: loads
    _lock(protocol_dir, ci_boundary="a20_r1_v7_5", ci_ladder=None)   # under the frozen hash
    edit_yaml(protocol_dir / "studies" / "ci_jump.yaml", lambda d: d.update(seed=9003))
    with pytest.raises(ProtocolError) as info:
        freeze.load_frozen(PROFILE, protocol_dir, stage2_lock=_lock_path(protocol_dir))
    assert info.value.rule == "protocol differs from the frozen one"
    assert "modified: studies/ci_jump.yaml" in info.value.detail


def test_a_lock_naming_an_unknown_condition_is_refused(protocol_dir):
    _lock(protocol_dir, ci_boundary="a99_v1")
    with pytest.raises(ProtocolError) as info:
        _load(protocol_dir)
    assert (info.value.field, info.value.rule) == (
        "selections.ci/ci_boundary.chosen.condition", "unknown condition")


@pytest.mark.parametrize(("source", "rule"), [
    ("ci_nowhere", "unknown study"),
    ("ci_jump", "not a boundary study"),
    (STUDY, "a study cannot be located from itself"),
], ids=["unknown", "not-boundary", "itself"])
def test_a_bad_source_names_the_field(protocol_dir, source, rule):
    edit_yaml(protocol_dir / "studies" / f"{STUDY}.yaml",
              lambda d: d["conditions"][1].update(located_from=source))
    with pytest.raises(ProtocolError) as info:
        _load(protocol_dir)
    assert info.value.file.endswith(f"studies/{STUDY}.yaml")
    assert (info.value.field, info.value.rule) == ("conditions[1].located_from", rule)


@pytest.mark.parametrize("study", ["ci_boundary", "ci_calibration"])
def test_fixed_point_studies_take_no_located_condition(protocol_dir, study):
    edit_yaml(protocol_dir / "studies" / f"{study}.yaml", lambda d: d["conditions"].append(
        {"id": "located", "located_from": "ci_ladder"}))
    with pytest.raises(ProtocolError) as info:
        _load(protocol_dir)
    assert info.value.field.endswith(".located_from")
    assert "has no located conditions" in info.value.rule


def test_a_located_condition_with_extra_fields_is_a_schema_error(protocol_dir):
    edit_yaml(protocol_dir / "studies" / f"{STUDY}.yaml",
              lambda d: d["conditions"][1].update(entry_speed_mps=9.0))
    with pytest.raises(ProtocolError) as info:
        _load(protocol_dir)
    assert info.value.field.startswith("conditions[1]")
    assert info.value.rule.startswith("schema rule")


def test_a_selector_study_needs_every_stage1_terrain_classed(protocol_dir):
    """ci_calibration classes tabletop_20 only; ci_boundary also scans tabletop_25."""
    edit_yaml(protocol_dir / "studies" / "ci_selector.yaml", lambda d: d["conditions"].append(
        {"id": "located", "located_from": "ci_boundary"}))
    with pytest.raises(ProtocolError) as info:
        _load(protocol_dir)
    assert info.value.file.endswith("studies/ci_selector.yaml")
    assert info.value.field == "conditions[1].located_from"
    assert "'tabletop_25' (condition 'a25_r1_v7_5' of boundary study 'ci_boundary'" in \
        info.value.detail


def test_a_replay_needs_a_fixed_condition(protocol_dir):
    edit_yaml(protocol_dir / "profiles" / "ci.yaml", lambda d: d["replays"].append(
        {"study": STUDY, "condition": "located_gap", "arms": ["dart"], "session": 1,
         "pair": 1}))
    with pytest.raises(ProtocolError) as info:
        _load(protocol_dir)
    assert (info.value.field, info.value.rule) == ("replays[1].condition",
                                                  "a replay needs a fixed condition")


def _runs():
    """Two sessions x two pairs of arms a and b at condition c (b - a = +1 in session 1,
    +0.5 in session 2) on a continuous endpoint."""
    rows = []
    for session, gain in ((1, 1.0), (2, 0.5)):
        for pair in (1, 2):
            for arm, y in (("a", 0.0), ("b", gain)):
                rows.append({"study": "s", "condition": "c", "session": session,
                             "pair": pair, "arm": arm, "timebase_ok": True,
                             "complete": True, "window_complete": True, "y": y})
    return pd.DataFrame(rows)


def test_a_not_run_contrast_counts_in_holm_with_p_one():
    from analysis.contrasts import contrast_table
    from analysis.stats import holm

    specs = [{"id": cid, "family": "f", "status": "confirmatory", "condition": cond,
              "arm_a": "b", "arm_b": "a", "endpoint": "y", "alternative": "two-sided"}
             for cid, cond in (("ran", "c"), ("located", "located"))]
    table = contrast_table(_runs(), specs, n_resamples=200,
                           not_run={"located": "located from 'scan': no point"})
    ran, not_run = table.iloc[0], table.iloc[1]
    assert not_run["note"] == "not run: located from 'scan': no point"
    assert not_run["n_pairs"] == 0 and math.isnan(not_run["p_raw"])
    assert not not_run["gates_pass"] and not not_run["claim_passes"]
    assert ran["p_holm"] == pytest.approx(holm([ran["p_raw"], 1.0])[0])
    alone = contrast_table(_runs(), specs[:1], n_resamples=200)
    assert alone.iloc[0]["p_holm"] == alone.iloc[0]["p_raw"] < ran["p_holm"]
    with pytest.raises(ValueError, match="not in the specs"):
        contrast_table(_runs(), specs[:1], not_run={"other": "x"})


def test_ladder_effects_pick_the_most_negative_speed():
    from pipeline import boundary

    slow = _runs()
    fast = _runs().assign(condition="d", y=lambda f: -f["y"])   # b - a = -1, -0.5
    effects = boundary.ladder_effects(pd.concat([slow, fast]), {"c": (35.0, 10.0),
                                                                "d": (35.0, 11.5)},
                                      "a", "b", "y", {"n_resamples": 200, "seed": 0})
    assert list(effects.columns) == list(boundary.LADDER_COLUMNS[:-1])
    assert effects["effect"].tolist() == pytest.approx([0.75, -0.75])
    rule = boundary.SelectionRule(boundary.LADDER_RULE, {})
    selection = boundary.most_negative_effect(effects, rule)
    assert selection.chosen == {"condition": "d", "angle_deg": 35.0, "speed_mps": 11.5,
                                "effect": pytest.approx(-0.75)}
    none = boundary.most_negative_effect(effects.iloc[:1], rule)
    assert none.chosen is None and none.reason == boundary.NO_VALLEY


def _claim_rows(*rows):
    """Effects rows (id, status, claim_passes, effect, note) for the claims verdict."""
    return pd.DataFrame([{"id": i, "status": "confirmatory", "claim_passes": ok,
                          "effect": 1.0, "note": note} for i, ok, note in rows],
                        columns=["id", "status", "claim_passes", "effect", "note"])


@pytest.mark.parametrize(("paper", "located_rows", "expected"), [
    (True, [("l", True, "")], "reproduced at the paper's and the located condition"),
    (True, [("l", False, "")], "reproduced at the paper's condition"),
    (False, [("l", True, "")], "reproduced at the located condition"),
    (False, [("l", False, "")], "not reproduced"),
    (True, [("l", False, "not run: located from 's': no boundary")],
     "reproduced at the paper's condition"),
    (False, [("l", False, "not run: located from 's': no boundary")], "not reproduced"),
], ids=["both", "paper", "located", "neither", "paper-located-not-run", "none-not-run"])
def test_located_claims_are_judged_per_condition(paper, located_rows, expected):
    from pipeline.report.sections import claims

    verdict = claims.located_verdict(_claim_rows(("p", paper, "")), _claim_rows(*located_rows),
                                     expected_sign=1)
    assert verdict == expected
