"""Run-table helpers: refusal of foreign data, failed runs, gate flags."""

import math

import pandas as pd
import pytest

from analysis.endpoints import ENDPOINT_COLUMNS, empty_trace_endpoints
from pipeline import protocol, provenance, tables
from pipeline.errors import ProtocolError

from .conftest import REPO


@pytest.fixture(scope="module")
def ci():
    return protocol.load("ci", REPO / "protocol")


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
