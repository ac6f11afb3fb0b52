"""Boundary-scan studies (stage 1; docs/protocol.md, boundary location): validation messages
and grid points."""

from types import SimpleNamespace

import pytest

from pipeline import boundary, protocol
from pipeline.protocol.errors import ProtocolError
from pipeline.protocol.points import scan_points

from .conftest import REPO, TEST_PROTOCOL, edit_yaml

STUDY = "ci_boundary"


def _refused(protocol_dir):
    with pytest.raises(ProtocolError) as info:
        protocol.load("ci", protocol_dir)
    return info.value


@pytest.mark.parametrize(("change", "field", "rule"), [
    (lambda b: b.update(baseline_arm="natural"), "boundary.baseline_arm", "unknown arm"),
    (lambda b: b.update(treatment_arm="preset"), "boundary.treatment_arm", "unknown arm"),
    (lambda b: b.update(treatment_arm="dart"), "boundary.treatment_arm",
     "baseline and treatment arms must differ"),
    (lambda b: b.update(endpoint="peak_decel_g"), "boundary.endpoint",
     "a grid scan counts a binary success endpoint"),
    (lambda b: b.pop("endpoint"), "boundary.endpoint", "schema rule 'required'"),
    (lambda b: b.update(baseline="dart"), "boundary.baseline",
     "schema rule 'additionalProperties'"),
    (lambda b: b["selection"].update(kind="largest_gap"), "boundary.selection.kind",
     "must be one of ['largest_success_gap', 'most_negative_effect']"),
    (lambda b: b["selection"].update(max_baseline_rate=1.5),
     "boundary.selection.max_baseline_rate", "must be a rate in [0, 1]"),
    (lambda b: b["selection"].pop("min_treatment_rate"),
     "boundary.selection.min_treatment_rate", "must be a rate in [0, 1]"),
    (lambda b: b["selection"].update(tie_break="angle"), "boundary.selection.tie_break",
     "not a field of rule largest_success_gap"),
    (lambda b: b.update(selection={"kind": "most_negative_effect"}),
     "boundary.endpoint", "a speed ladder takes a continuous contrast endpoint"),
], ids=["unknown-baseline", "unknown-treatment", "same-arm", "continuous-endpoint",
        "missing-endpoint", "misspelt-key", "unknown-rule", "rate-range", "rate-missing",
        "extra-rule-field", "ladder-rule"])
def test_malformed_boundary_block_names_the_field(protocol_dir, change, field, rule):
    edit_yaml(protocol_dir / "studies" / f"{STUDY}.yaml", lambda d: change(d["boundary"]))
    err = _refused(protocol_dir)
    assert err.file.endswith(f"studies/{STUDY}.yaml")
    assert (err.field, err.rule) == (field, rule)
    assert f"{STUDY}.yaml: field '{field}'" in str(err)


@pytest.mark.parametrize(("change", "field", "rule"), [
    (lambda d: d["conditions"][1].update(terrain="tabletop_25"), "conditions",
     "a speed ladder runs on one ramp"),
    (lambda d: d["conditions"][1].update(entry_speed_mps=7.5), "conditions[1]",
     "duplicate ladder speed"),
    (lambda d: d["boundary"].update(endpoint="post_touchdown_ok"), "boundary.endpoint",
     "a speed ladder takes a continuous contrast endpoint"),
], ids=["two-ramps", "duplicate-speed", "binary-endpoint"])
def test_malformed_speed_ladder_names_the_field(protocol_dir, change, field, rule):
    edit_yaml(protocol_dir / "studies" / "ci_ladder.yaml", change)
    with pytest.raises(ProtocolError) as info:
        protocol.load("ci", protocol_dir)
    assert info.value.file.endswith("studies/ci_ladder.yaml")
    assert (info.value.field, info.value.rule) == (field, rule)


def test_duplicate_grid_point_is_refused(protocol_dir):
    edit_yaml(protocol_dir / "studies" / f"{STUDY}.yaml",
              lambda d: d["conditions"][1].update(entry_speed_mps=7.5))
    err = _refused(protocol_dir)
    assert (err.field, err.rule) == ("conditions[1]", "duplicate grid point")


def test_grid_point_needs_a_ramp_angle(protocol_dir):
    def flat(d):
        d["conditions"][0].update(terrain="flat")
        d["conditions"][0].pop("terrain_overrides")

    edit_yaml(protocol_dir / "studies" / f"{STUDY}.yaml", flat)
    err = _refused(protocol_dir)
    assert (err.field, err.rule) == ("conditions[0].terrain",
                                     "a boundary grid point needs a ramp angle")


def test_design_points_are_designed_angle_and_entry_speed():
    proto = protocol.load("ci", TEST_PROTOCOL)
    assert proto.boundary_studies == [STUDY, "ci_ladder"]
    assert scan_points(proto, STUDY) == {
        "a20_r1_v7_5": (20.0, 7.5), "a20_r1_v8_5": (20.0, 8.5),
        "a25_r1_v7_5": (25.0, 7.5), "a25_r1_v8_5": (25.0, 8.5)}
    assert protocol.load("default", REPO / "protocol").boundary_studies == \
        ["boundary_scan_stage1"]


def _scan(chosen):
    import pandas as pd

    from pipeline.boundary.selection import largest_success_gap, scan_summary

    runs = pd.DataFrame(
        [{"condition": c, "arm": arm, "ok": ok}
         for c, (ka, kb) in {"p1": (0, 2), "p2": (2, 2)}.items()
         for arm, k in (("dart", ka), ("static_dart", kb)) for ok in (True,) * k
         + (False,) * (2 - k)])
    rule = boundary.SelectionRule("largest_success_gap", {"max_baseline_rate": 0.25,
                                                          "min_treatment_rate": 0.75})
    points = {"p1": (20.0, 7.5), "p2": (25.0, 7.5)} if chosen else {"p2": (25.0, 7.5)}
    selection = largest_success_gap(scan_summary(runs, points, "dart", "static_dart", "ok"),
                                    rule)
    frame = selection.table.assign(chosen=selection.table["condition"]
                                   == (selection.chosen or {}).get("condition"))
    frame.attrs.update(selection=selection.as_record(), arms=("dart", "static_dart"),
                       endpoint="ok")
    return frame


@pytest.mark.parametrize("chosen", [True, False], ids=["found", "none"])
def test_report_section_and_heat_map(tmp_path, chosen):
    from pipeline.report.build import boundary_blocks
    from pipeline.report.render import figures
    from pipeline.report.render.document import Table, Text

    scans = {"scan": _scan(chosen)}
    no_stage2 = SimpleNamespace(located={})
    blocks = boundary_blocks(no_stage2, scans,
                             lambda frame, name, caption: Table(frame, caption))
    text = " ".join(b.text for b in blocks if isinstance(b, Text))
    if chosen:
        assert "chosen: condition `p1` (angle 20 deg, speed 7.5 m/s, gap 1)" in text
    else:
        assert "**no boundary found in the scanned envelope**: no point has" in text
    assert boundary_blocks(no_stage2, {}, None) == []
    data = figures.FigureInputs(None, {}, None, None, scans)
    spec = next(f for f in figures.FIGURES if f.name == "boundary_scan")
    spec.draw(spec.prepare(data), data, tmp_path / "b.png")
    assert (tmp_path / "b.png").read_bytes()[:4] == b"\x89PNG"
    assert spec.prepare(figures.FigureInputs(None, {}, None, None)) is None
