"""Run-table helpers: refusal of foreign data, failed runs, gate flags."""

import math

import pandas as pd
import pyarrow.parquet as pq
import pytest

import provenance
from analysis.endpoints import ENDPOINT_COLUMNS, empty_trace_endpoints
from pipeline import protocol, tables
from pipeline.protocol import freeze
from pipeline.protocol.errors import ProtocolError

from .conftest import TEST_PROTOCOL, edit_yaml


@pytest.fixture(scope="module")
def ci():
    return protocol.load("ci", TEST_PROTOCOL)


def test_data_from_another_protocol_is_refused(ci, tmp_path):
    path = tmp_path / "runs.parquet"
    provenance.write_table(pd.DataFrame({"a": [1]}), path, {"protocol_sha256": "0" * 64})
    with pytest.raises(ProtocolError) as info:
        tables.check_same_protocol(path, ci)
    assert info.value.file == str(path)
    assert info.value.rule == "data collected under another protocol"
    assert "0" * 64 in info.value.detail and ci.sha256 in info.value.detail


def test_data_from_the_frozen_protocol_is_accepted(ci, tmp_path):
    path = tmp_path / "runs.parquet"
    provenance.write_table(pd.DataFrame({"a": [1]}), path, {"protocol_sha256": ci.sha256})
    assert tables.check_same_protocol(path, ci)["protocol_sha256"] == ci.sha256


def test_a_run_without_trace_is_a_failure_not_an_exclusion():
    out = empty_trace_endpoints()
    assert set(out) == set(ENDPOINT_COLUMNS)
    for key in ("liftoff", "first_contact_ok", "post_touchdown_ok", "window_complete"):
        assert out[key] is False
    assert math.isnan(out["first_contact_pitch_rad"])
    # kept in its pair as a failure: no gate excludes it
    assert tables.gate_flags(out) == {"gate_timebase_ok": True, "gate_window_complete": False,
                                      "gate_hard_limit_ok": True}


@pytest.mark.parametrize(("timebase", "window", "over", "expected"), [
    (True, True, False, (True, True, True)),
    (False, float("nan"), True, (False, False, False)),
    (None, 1, 0, (False, True, True)),
])
def test_gate_flags(timebase, window, over, expected):
    flags = tables.gate_flags({"timebase_ok": timebase, "window_complete": window,
                               "wheel_over_221_2": over})
    assert (flags["gate_timebase_ok"], flags["gate_window_complete"],
            flags["gate_hard_limit_ok"]) == expected


def test_contrast_specs_resolve_family_and_gates(ci):
    (spec,) = ci.contrasts("ci_static")
    assert spec["family"] == "ci_static"
    assert spec["gates"] == ci.gate_sets["descriptive"]
    assert ci.contrasts("ci_jump")[0]["id"] == "ci_takeoff_pitch_preset_vs_natural"


# per session (pairs 1, 2): successes of preset, nose_down, torque, natural
FOUR_ARM_OK = {1: ([1, 1], [0, 0], [0, 0], [0, 0]), 2: ([1, 0], [0, 0], [0, 0], [0, 0]),
               3: ([1, 1], [0, 0], [1, 0], [0, 0]), 4: ([1, 1], [1, 1], [0, 0], [1, 0])}
FOUR_ARMS = ("preset", "nose_down", "torque", "natural")


def _effects_row(protocol_dir, tmp_path, runs_frame: pd.DataFrame) -> dict:
    """Freeze the edited ci profile in the temp copy, run ``python -m pipeline effects`` on
    ``runs_frame`` and return the one effects row read back from Parquet."""
    from pipeline.__main__ import main

    freeze.freeze(protocol_dir, profiles=["ci"])
    proto = protocol.load("ci", protocol_dir)
    runs, out = tmp_path / "runs.parquet", tmp_path / "effects.parquet"
    provenance.write_table(runs_frame, runs, {"protocol_sha256": proto.sha256})
    assert main(["--protocol-dir", str(protocol_dir), "effects", "--profile", "ci",
                 "--study", "ci_jump", "--runs", str(runs), "--out", str(out)]) == 0
    (row,) = pq.read_table(out).to_pandas().assign(study="ci_jump").to_dict("records")
    return row


def _four_arm_runs() -> pd.DataFrame:
    """A run table of ci_jump with four arms: ``first_contact_ok`` from FOUR_ARM_OK."""
    rows = []
    for session, per_arm in FOUR_ARM_OK.items():
        for arm, ok in zip(FOUR_ARMS, per_arm, strict=True):
            for pair, y in enumerate(ok, start=1):
                rows.append({"condition": "a20_r1_v8", "session": session, "pair": pair,
                             "arm": arm, "first_contact_ok": bool(y), "timebase_ok": True,
                             "complete": True, "window_complete": True,
                             "wheel_over_221_2": False, "entry_speed_mps": 8.0})
    return pd.DataFrame(rows)


def test_weights_contrast_round_trip_through_the_effects_cli(protocol_dir, tmp_path):
    """A weights contrast in a claims file (temp copy, frozen there) gives the effects row
    of a hand computation through ``python -m pipeline effects`` and the report rows."""
    from pipeline.report.sections import claims, contrasts

    def four_arms(study):
        study.update(sessions=4, pairs_per_session=2)
        study["arms"] += [{"id": "nose_down", "controller": "static_nose_down"},
                          {"id": "torque", "controller": "torque_bias"}]

    edit_yaml(protocol_dir / "studies" / "ci_jump.yaml", four_arms)
    edit_yaml(protocol_dir / "claims" / "ci_jump.yaml", lambda d: d.update(contrasts=[{
        "id": "ci_ok_interaction", "status": "descriptive", "condition": "a20_r1_v8",
        "weights": {"preset": 1, "nose_down": -1, "torque": -1, "natural": 1},
        "endpoint": "first_contact_ok", "alternative": "two-sided", "gates": "descriptive"}]))
    row = _effects_row(protocol_dir, tmp_path, _four_arm_runs())
    # d = preset - nose_down - torque + natural per pair: sessions [1, 1], [1, 0], [0, 1],
    # [1, 0] -> session effects 1, 0.5, 0.5, 0.5; theta = 0.625; all four positive, so the
    # two-sided sign-flip p is 2 / 2^4; one contrast in the family: Holm p = raw p
    assert row["arm_a"] is None and row["arm_b"] is None
    assert list(row["arms"]) == list(FOUR_ARMS) and list(row["weights"]) == [1, -1, -1, 1]
    assert list(row["k_by_arm"]) == [7, 2, 1, 1] and row["n_pairs"] == 8
    assert list(row["session_effects"]) == [1.0, 0.5, 0.5, 0.5]
    assert row["effect"] == pytest.approx(0.625)
    assert row["p_raw"] == pytest.approx(0.125) and row["p_holm"] == pytest.approx(0.125)
    assert row["gate_speed_match"] and row["gates_pass"]
    view = contrasts.contrast_rows(pd.DataFrame([row])).iloc[0]
    assert view["contrast"] == "preset - nose_down - torque + natural"
    assert view["k/n"] == "preset 7/8, nose_down 2/8, torque 1/8, natural 1/8"
    assert claims.describe_row(row).startswith(
        "ci_ok_interaction (descriptive, preset - nose_down - torque + natural): "
        "preset 7/8, nose_down 2/8, torque 1/8, natural 1/8; effect +0.625")


# per condition and session (pairs 1, 2): preset-minus-natural takeoff pitch
LADDER_D = {"a20_r1_v8": {1: [0.3, 0.1], 2: [0.2, 0.2], 3: [0.4, 0.0], 4: [0.1, 0.1]},
            "a20_r1_v9": {1: [0.0, 0.0], 2: [0.1, 0.3], 3: [0.1, 0.1], 4: [-0.1, 0.1]}}


def _ladder_runs(by_condition=LADDER_D) -> pd.DataFrame:
    """A ci_jump-like run table: per condition and session the preset-minus-natural
    takeoff pitch of its pairs (natural 0)."""
    rows = []
    for condition, sessions in by_condition.items():
        for session, ds in sessions.items():
            for pair, d in enumerate(ds, start=1):
                for arm, y in (("preset", d), ("natural", 0.0)):
                    rows.append({"condition": condition, "session": session, "pair": pair,
                                 "arm": arm, "takeoff_pitch_rad": y, "timebase_ok": True,
                                 "complete": True, "window_complete": True,
                                 "wheel_over_221_2": False, "entry_speed_mps": 8.0})
    return pd.DataFrame(rows)


def test_condition_weighted_contrast_round_trip_through_the_effects_cli(protocol_dir,
                                                                       tmp_path):
    """A condition-weighted contrast in a claims file (temp copy, frozen there) gives the
    effects row of a hand computation through ``python -m pipeline effects``, Parquet and
    the report rows."""
    from pipeline.report.sections import claims, contrasts

    def two_speeds(study):
        study.update(sessions=4, pairs_per_session=2)
        study["conditions"].append({**study["conditions"][0], "id": "a20_r1_v9",
                                    "entry_speed_mps": 9.0})

    edit_yaml(protocol_dir / "studies" / "ci_jump.yaml", two_speeds)
    edit_yaml(protocol_dir / "claims" / "ci_jump.yaml", lambda d: d.update(contrasts=[{
        "id": "ci_speed_contrast", "status": "descriptive",
        "conditions": {"a20_r1_v9": 1, "a20_r1_v8": -1}, "arm_a": "preset",
        "arm_b": "natural", "endpoint": "takeoff_pitch_rad", "alternative": "less",
        "gates": "descriptive"}]))
    row = _effects_row(protocol_dir, tmp_path, _ladder_runs())
    # session means v8: 0.2, 0.2, 0.2, 0.1 (theta 0.175); v9: 0, 0.2, 0.1, 0 (0.075);
    # tuples v9 - v8: -0.2, 0, -0.1, -0.1 -> zero dropped, ranks of 0.2, 0.1, 0.1: 3, 1.5,
    # 1.5, all negative: exact conditional W+ = 0 has probability 1/8
    assert row["condition"] is None and list(row["conditions"]) == ["a20_r1_v9", "a20_r1_v8"]
    assert list(row["condition_weights"]) == [1.0, -1.0]
    assert list(row["condition_effects"]) == pytest.approx([0.075, 0.175])
    assert list(row["session_effects"]) == pytest.approx([-0.2, 0.0, -0.1, -0.1])
    assert row["effect"] == pytest.approx(-0.1) and row["test"] == "wilcoxon-session-tuples"
    assert row["p_raw"] == pytest.approx(0.125) and row["p_holm"] == pytest.approx(0.125)
    assert row["n_pairs"] == 16 and row["gates_pass"]
    view = contrasts.contrast_rows(pd.DataFrame([row])).iloc[0]
    assert view["contrast"] == "[a20_r1_v9] - [a20_r1_v8] of (preset - natural)"
    assert view["condition"] == "a20_r1_v9, a20_r1_v8"
    assert claims.describe_row(row).startswith(
        "ci_speed_contrast (descriptive, [a20_r1_v9] - [a20_r1_v8] of (preset - natural)): "
        "effect -5.73 deg")


def _cross_runs(sessions: dict) -> pd.DataFrame:
    """A run table at a20_r1_v8 (:func:`_ladder_runs` of one condition)."""
    return _ladder_runs({"a20_r1_v8": sessions})


def _cross_effects(protocol_dir, tmp_path, frames: dict, family="ci_cross_study"):
    """Freeze the ci profile in the temp copy, write each run table with the provenance of a
    run table of its study, run ``python -m pipeline cross-effects``; the exit status and
    the output path."""
    from pipeline.__main__ import main

    freeze.freeze(protocol_dir, profiles=["ci"])
    proto = protocol.load("ci", protocol_dir)
    paths = []
    for study, frame in frames.items():
        path = tmp_path / f"{study}.parquet"
        seeds = {f"a20_r1_v8/{s}": 100 + s for s in sorted(set(frame["session"]))}
        provenance.write_table(frame, path, {"protocol_sha256": proto.sha256, "study": study,
                                             "session_seeds": seeds})
        paths.append(str(path))
    out = tmp_path / "effects.parquet"
    code = main(["--protocol-dir", str(protocol_dir), "cross-effects", "--profile", "ci",
                 "--family", family, "--runs", *paths, "--out", str(out)])
    return code, out


LADDER_V8 = {1: [0.3, 0.1], 2: [0.2, 0.2], 3: [0.4, 0.0], 4: [0.1, 0.1]}
JUMP_V8 = {1: [0.0, 0.0], 2: [0.1, 0.3], 3: [0.1, 0.1], 4: [-0.1, 0.1]}


def test_cross_study_contrast_round_trip_through_the_cross_effects_cli(protocol_dir,
                                                                      tmp_path):
    """ci_cross_study's contrast (ci_ladder minus ci_jump, preset - natural takeoff pitch)
    from two run tables through ``python -m pipeline cross-effects``, Parquet, provenance
    and the report rows, against a hand computation."""
    from pipeline.report.sections import claims, contrasts

    code, out = _cross_effects(protocol_dir, tmp_path, {"ci_jump": _cross_runs(JUMP_V8),
                                                        "ci_ladder": _cross_runs(LADDER_V8)})
    assert code == 0
    (row,) = pq.read_table(out).to_pandas().assign(study="ci_ladder, ci_jump").to_dict(
        "records")
    # session means ladder 0.2, 0.2, 0.2, 0.1 (theta 0.175); jump 0, 0.2, 0.1, 0 (0.075);
    # tuples ladder - jump: 0.2, 0, 0.1, 0.1 -> zero dropped, ranks 3, 1.5, 1.5, all
    # positive: exact two-sided p = 2 x 1/8
    assert list(row["term_studies"]) == ["ci_ladder", "ci_jump"]
    assert list(row["condition_effects"]) == pytest.approx([0.175, 0.075])
    assert list(row["session_effects"]) == pytest.approx([0.2, 0.0, 0.1, 0.1])
    assert row["effect"] == pytest.approx(0.1) and row["test"] == "wilcoxon-session-tuples"
    assert row["p_raw"] == pytest.approx(0.25) and row["p_holm"] == pytest.approx(0.25)
    assert row["n_pairs"] == 16 and row["gates_pass"] and row["family"] == "ci_cross_study"
    prov = provenance.read_provenance(out)
    assert (prov["family"], prov["studies"]) == ("ci_cross_study", ["ci_ladder", "ci_jump"])
    assert prov["session_seeds"]["ci_ladder/a20_r1_v8/4"] == 104
    assert len(prov["session_seeds"]) == 8 and "bootstrap" in prov and "alpha" in prov
    view = contrasts.contrast_rows(pd.DataFrame([row])).iloc[0]
    assert view["contrast"] == ("[ci_ladder/a20_r1_v8: preset - natural] - "
                                "[ci_jump/a20_r1_v8: preset - natural]")
    assert claims.describe_row(row).startswith(
        "ci_x_takeoff_pitch_ladder_vs_jump (descriptive, [ci_ladder/a20_r1_v8: preset - "
        "natural] - [ci_jump/a20_r1_v8: preset - natural]): effect +5.73 deg")


@pytest.mark.parametrize(("frames", "family", "message"), [
    ({"ci_jump": JUMP_V8}, "ci_cross_study",
     "claims/ci_cross_study.yaml: field 'studies': run table missing: no --runs table of "
     "ci_ladder"),
    ({"ci_jump": JUMP_V8, "ci_static": JUMP_V8}, "ci_cross_study",
     "ci_static.parquet: field 'dart_s.provenance.study': not one run table per study of "
     "the family"),
    ({"ci_jump": JUMP_V8, "ci_ladder": LADDER_V8}, "ci_jump",
     "claims/ci_jump.yaml: field 'studies': not a cross-study family"),
])
def test_cross_effects_refuses_the_wrong_run_tables(protocol_dir, tmp_path, capsys, frames,
                                                    family, message):
    frames = {study: _cross_runs(sessions) for study, sessions in frames.items()}
    code, out = _cross_effects(protocol_dir, tmp_path, frames, family)
    assert code == 2 and not out.exists()
    assert message in capsys.readouterr().err
