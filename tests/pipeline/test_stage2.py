"""The stage-2 lock refuses a changed stage-1 result (docs/protocol.md, the stage-2 lock)."""

import json

import pandas as pd
import pytest

from pipeline.boundary.selection import SelectionRule, largest_success_gap
from pipeline.boundary.stage2 import lock_selection, records_sha256
from pipeline.protocol.errors import ProtocolError

RULE = SelectionRule("largest_success_gap", {"max_baseline_rate": 0.25,
                                             "min_treatment_rate": 0.75})
SUMMARY = pd.DataFrame({"condition": ["a40_v13"], "angle_deg": [40.0], "speed_mps": [13.0],
                        "k_a": [0], "n_a": [8], "k_b": [8], "n_b": [8]})



def LOCK(directory):
    """The stage-2 lock a test writes in ``directory``."""
    return directory / "stage2.lock"

def stage1(flip=False):
    ok = [False, True, True, False]
    if flip:
        ok[0] = True
    return {"boundary_scan": pd.DataFrame({"run_id": ["r1", "r2", "r3", "r4"],
                                           "post_touchdown_ok": ok,
                                           "takeoff_pitch_rad": [0.1, float("nan"), 0.3,
                                                                 0.4]})}


def test_records_hash_ignores_row_and_column_order_not_values():
    base = records_sha256(stage1())
    shuffled = {k: v.iloc[::-1][v.columns[::-1]] for k, v in stage1().items()}
    assert records_sha256(shuffled) == base
    assert records_sha256(stage1(flip=True)) != base


def test_first_lock_is_written_and_then_idempotent(tmp_path):
    selection = largest_success_gap(SUMMARY, RULE)
    entry = lock_selection(LOCK(tmp_path), "default/boundary", "p" * 64, records_sha256(stage1()),
                           selection)
    assert entry["chosen"]["condition"] == "a40_v13"
    on_disk = json.loads(LOCK(tmp_path).read_text())
    assert on_disk["selections"]["default/boundary"]["stage1_sha256"] == entry["stage1_sha256"]
    again = lock_selection(LOCK(tmp_path), "default/boundary", "p" * 64, records_sha256(stage1()),
                           selection)
    assert again == entry


def test_changed_stage1_result_is_refused(tmp_path):
    selection = largest_success_gap(SUMMARY, RULE)
    lock_selection(LOCK(tmp_path), "default/boundary", "p" * 64, records_sha256(stage1()),
                   selection)
    before = LOCK(tmp_path).read_text()
    with pytest.raises(ProtocolError) as err:
        lock_selection(LOCK(tmp_path), "default/boundary", "p" * 64,
                       records_sha256(stage1(flip=True)), selection)
    assert err.value.rule == "stage-1 result changed after the stage-2 lock"
    assert err.value.field == "selections.default/boundary.stage1_sha256"
    assert LOCK(tmp_path).read_text() == before


def test_changed_rule_or_protocol_is_refused(tmp_path):
    selection = largest_success_gap(SUMMARY, RULE)
    digest = records_sha256(stage1())
    lock_selection(LOCK(tmp_path), "k", "p" * 64, digest, selection)
    looser = SelectionRule("largest_success_gap", {"max_baseline_rate": 0.5,
                                                   "min_treatment_rate": 0.5})
    with pytest.raises(ProtocolError, match="selection rule changed"):
        lock_selection(LOCK(tmp_path), "k", "p" * 64, digest, largest_success_gap(SUMMARY, looser))
    with pytest.raises(ProtocolError, match="protocol re-frozen"):
        lock_selection(LOCK(tmp_path), "k", "q" * 64, digest, selection)


def test_no_boundary_is_locked_too(tmp_path):
    none = largest_success_gap(SUMMARY.assign(k_a=8), RULE)
    entry = lock_selection(LOCK(tmp_path), "k", "p" * 64, records_sha256(stage1()), none)
    assert entry["chosen"] is None and entry["reason"].startswith("no boundary found")
