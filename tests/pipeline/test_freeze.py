"""Preregistration lock: canonical hash, freeze, refusal of edits, deviation history."""

import json

import pytest

from pipeline import protocol
from pipeline.protocol import freeze
from pipeline.protocol.canonical import canonical_json, sha256_of
from pipeline.protocol.errors import ProtocolError

from .conftest import REPOSITORY_PROFILES, edit_yaml, repository_protocol


def test_committed_lock_matches_committed_protocol():
    """The repository's prereg.lock freezes the current protocol (else: make freeze)."""
    for name in REPOSITORY_PROFILES:
        freeze.verify(protocol.load(name, repository_protocol(name)))


def test_canonical_form_ignores_key_order_not_values():
    assert canonical_json({"b": 1, "a": [1.0, "é"]}) == '{"a":[1.0,"é"],"b":1}'
    assert sha256_of({"a": 1}) != sha256_of({"a": 1.0})


def test_freeze_writes_hashes_code_version_and_history(protocol_dir):
    entries = freeze.freeze(protocol_dir)
    lock = json.loads((protocol_dir / "prereg.lock").read_text())
    assert {e["profile"] for e in entries} == set(protocol.available_profiles(protocol_dir))
    ci = protocol.load("ci", protocol_dir)
    assert lock["profiles"]["ci"]["protocol_sha256"] == ci.sha256
    assert lock["profiles"]["ci"]["files"] == ci.file_hashes
    assert set(lock["profiles"]["ci"]["code_version"]) == {"git_commit", "git_dirty"}
    assert all(e["previous_sha256"] is None for e in lock["history"])
    assert freeze.verify(ci)["protocol_sha256"] == ci.sha256
    assert freeze.deviations(protocol_dir, "ci") == []


def test_unfrozen_profile_is_refused(protocol_dir):
    with pytest.raises(ProtocolError, match="never frozen"):
        freeze.verify(protocol.load("ci", protocol_dir))


def test_edit_after_freeze_is_refused_naming_the_file(protocol_dir):
    freeze.freeze(protocol_dir)
    edit_yaml(protocol_dir / "studies" / "ci_static.yaml", lambda d: d.update(timeout_s=9.0))
    with pytest.raises(ProtocolError) as info:
        freeze.verify(protocol.load("ci", protocol_dir))
    assert info.value.file.endswith("prereg.lock")
    assert "modified: studies/ci_static.yaml" in info.value.detail
    assert "analysis.yaml" not in info.value.detail


def test_comments_and_layout_do_not_change_the_hash(protocol_dir):
    freeze.freeze(protocol_dir)
    path = protocol_dir / "analysis.yaml"
    text = path.read_text()
    path.write_text("# a new comment\n\n" + text.replace("alpha: 0.05", "alpha:    0.05  # x"))
    freeze.verify(protocol.load("ci", protocol_dir))


def test_shared_file_edit_refuses_every_profile(protocol_dir):
    freeze.freeze(protocol_dir)
    edit_yaml(protocol_dir / "gates.yaml",
              lambda d: d["gate_sets"]["descriptive"].update(speed_match_tol_mps=0.2))
    for name in ("ci", "default"):
        with pytest.raises(ProtocolError, match=r"modified: gates\.yaml"):
            freeze.verify(protocol.load(name, protocol_dir))


def test_study_edit_leaves_other_profiles_frozen(protocol_dir):
    freeze.freeze(protocol_dir)
    edit_yaml(protocol_dir / "studies" / "ci_static.yaml", lambda d: d.update(seed=1))
    freeze.verify(protocol.load("default", protocol_dir))


def test_refreeze_is_recorded_as_deviation(protocol_dir):
    freeze.freeze(protocol_dir)
    before = protocol.load("ci", protocol_dir).sha256
    edit_yaml(protocol_dir / "studies" / "ci_static.yaml", lambda d: d.update(timeout_s=9.0))
    entries = freeze.freeze(protocol_dir, reason="longer settle")
    assert [e["profile"] for e in entries] == ["ci"]
    (deviation,) = freeze.deviations(protocol_dir, "ci")
    assert deviation["previous_sha256"] == before
    assert deviation["changed"]["modified"] == ["studies/ci_static.yaml"]
    assert deviation["reason"] == "longer settle"
    freeze.verify(protocol.load("ci", protocol_dir))
    assert freeze.freeze(protocol_dir) == []


def test_invalid_profile_freezes_nothing(protocol_dir):
    edit_yaml(protocol_dir / "studies" / "ci_static.yaml", lambda d: d.update(sessions=1))
    with pytest.raises(ProtocolError, match="sessions"):
        freeze.freeze(protocol_dir)
    assert not (protocol_dir / "prereg.lock").exists()


def test_stamp_is_rewritten_only_when_the_hash_changes(protocol_dir, tmp_path):
    freeze.freeze(protocol_dir)
    stamp = tmp_path / "results" / "ci.check.json"
    assert freeze.refresh_stamp(protocol.load("ci", protocol_dir), stamp)
    first = stamp.stat().st_mtime_ns
    assert not freeze.refresh_stamp(protocol.load("ci", protocol_dir), stamp)
    assert stamp.stat().st_mtime_ns == first
    edit_yaml(protocol_dir / "studies" / "ci_static.yaml", lambda d: d.update(seed=5))
    freeze.freeze(protocol_dir)
    edited = protocol.load("ci", protocol_dir)
    assert freeze.refresh_stamp(edited, stamp)
    assert json.loads(stamp.read_text())["protocol_sha256"] == edited.sha256
