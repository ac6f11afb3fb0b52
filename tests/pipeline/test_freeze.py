"""Preregistration lock: canonical hash, freeze, refusal of edits, deviation history."""

import json
import shutil
import subprocess
from pathlib import Path

import pytest

from pipeline import protocol
from pipeline.protocol import freeze
from pipeline.protocol.canonical import canonical_json, sha256_of
from pipeline.protocol.errors import ProtocolError

from .conftest import REPOSITORY_PROFILES, copy_protocol, edit_yaml, repository_protocol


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


# The deviation record: an append-only hash chain per profile, checked at every read.

CHAIN_FIELDS = ("entry_sha256", "previous_entry_sha256", "files_sha256")


def _lock(directory):
    return json.loads((directory / "prereg.lock").read_text())


def _write_lock(directory, lock):
    (directory / "prereg.lock").write_text(json.dumps(lock, indent=2, sort_keys=True) + "\n")


def _make_history(directory):
    """Freeze every profile (history[0..2]: ci, default, full), then re-freeze ci twice
    after an edit each (history[3], history[4]): ci has a first, a middle and a last entry.
    The identification profiles stay unfrozen: the lock of this directory freezes three."""
    freeze.freeze(directory, ["ci", "default", "full"])
    study = directory / "studies" / "ci_static.yaml"
    edit_yaml(study, lambda d: d.update(timeout_s=9.0))
    freeze.freeze(directory, ["ci"], reason="longer settle")
    edit_yaml(study, lambda d: d.update(seed=5))
    freeze.freeze(directory, ["ci"], reason="new seed")
    lock = _lock(directory)
    assert [(e["sequence"], e["profile"]) for e in lock["history"]] == \
        [(1, "ci"), (2, "default"), (3, "full"), (4, "ci"), (5, "ci")]
    return lock


@pytest.fixture(scope="module")
def _history_source(tmp_path_factory):
    """A protocol directory with :func:`_make_history` done, built once per worker."""
    directory = copy_protocol(tmp_path_factory.mktemp("history"))
    _make_history(directory)
    return directory


@pytest.fixture
def history_dir(protocol_dir, _history_source):
    """``protocol_dir`` holding the files and lock of :func:`_make_history`."""
    shutil.copytree(_history_source, protocol_dir, dirs_exist_ok=True)
    return protocol_dir


def _rehash(entry):
    entry["entry_sha256"] = freeze.entry_hash(entry)


def _swap(history, i, j):
    history[i], history[j] = history[j], history[i]


def _swap_renumbered(history, i, j):
    _swap(history, i, j)
    history[i]["sequence"], history[j]["sequence"] = \
        history[j]["sequence"], history[i]["sequence"]


TAMPERINGS = {
    "delete first entry of ci": (lambda lk: lk["history"].pop(0),
                                 "history[2].previous_entry_sha256"),
    "delete middle entry of ci": (lambda lk: lk["history"].pop(3),
                                  "history[3].previous_entry_sha256"),
    "delete last entry of ci": (lambda lk: lk["history"].pop(4), "profiles.ci.sequence"),
    "delete every entry of ci": (lambda lk: lk.update(history=lk["history"][1:3]),
                                 "profiles.ci"),
    "delete another profile's entry": (lambda lk: lk["history"].pop(1), "profiles.default"),
    "reorder across profiles": (lambda lk: _swap(lk["history"], 2, 3), "history[3].sequence"),
    "reorder within ci": (lambda lk: _swap(lk["history"], 3, 4),
                          "history[3].previous_entry_sha256"),
    "reorder and renumber": (lambda lk: _swap_renumbered(lk["history"], 3, 4),
                             "history[3].entry_sha256"),
    "edit a reason": (lambda lk: lk["history"][3].update(reason="rewritten"),
                      "history[3].entry_sha256"),
    "edit a protocol hash": (lambda lk: lk["history"][3].update(protocol_sha256="0" * 64),
                             "history[3].entry_sha256"),
    "edit a reason and rehash the entry": (
        lambda lk: (lk["history"][3].update(reason="rewritten"), _rehash(lk["history"][3])),
        "history[4].previous_entry_sha256"),
    "garble a per-file hash": (
        lambda lk: lk["profiles"]["ci"]["files"].update({"gates.yaml": "not-a-hash"}),
        "profiles.ci.files.gates.yaml"),
    "replace a per-file hash": (
        lambda lk: lk["profiles"]["ci"]["files"].update({"gates.yaml": "0" * 64}),
        "profiles.ci.files"),
    "drop history": (lambda lk: lk.pop("history"), "history"),
    "history not a list": (lambda lk: lk.update(history={}), "history"),
    "profiles disagree on the hash": (
        lambda lk: lk["profiles"]["ci"].update(
            protocol_sha256=lk["profiles"]["default"]["protocol_sha256"]),
        "profiles.ci.protocol_sha256"),
    "profiles disagree on the sequence": (lambda lk: lk["profiles"]["ci"].update(sequence=4),
                                          "profiles.ci.sequence"),
    "drop a profile entry": (lambda lk: lk["profiles"].pop("ci"), "profiles.ci"),
    "drop a chain field": (lambda lk: lk["history"][0].pop("entry_sha256"),
                           "history[0].entry_sha256"),
}


@pytest.mark.case("altered deviation records")
@pytest.mark.parametrize("kind", sorted(TAMPERINGS))
def test_altered_deviation_record_is_refused_naming_lock_and_field(history_dir, kind):
    lock = _lock(history_dir)
    freeze.verify(protocol.load("ci", history_dir))
    tamper, field = TAMPERINGS[kind]
    tamper(lock)
    _write_lock(history_dir, lock)
    with pytest.raises(ProtocolError) as info:
        freeze.verify(protocol.load("ci", history_dir))
    assert info.value.file == str(history_dir / "prereg.lock")
    assert info.value.field == field


def test_freeze_refuses_an_altered_record_and_writes_nothing(protocol_dir):
    lock = _make_history(protocol_dir)
    lock["history"].pop(3)
    _write_lock(protocol_dir, lock)
    before = (protocol_dir / "prereg.lock").read_bytes()
    edit_yaml(protocol_dir / "studies" / "ci_static.yaml", lambda d: d.update(seed=6))
    with pytest.raises(ProtocolError, match="deviation record altered"):
        freeze.freeze(protocol_dir, ["ci"])
    assert (protocol_dir / "prereg.lock").read_bytes() == before


def test_clean_refreeze_chains_and_verifies(protocol_dir):
    lock = _make_history(protocol_dir)
    first, middle, last = (lock["history"][i] for i in (0, 3, 4))
    assert first["previous_entry_sha256"] is None and first["previous_sha256"] is None
    assert middle["previous_entry_sha256"] == first["entry_sha256"]
    assert last["previous_entry_sha256"] == middle["entry_sha256"]
    assert last["previous_sha256"] == middle["protocol_sha256"]
    assert all(e["entry_sha256"] == freeze.entry_hash(e) for e in lock["history"])
    assert last["files_sha256"] == freeze.files_hash(lock["profiles"]["ci"]["files"])
    assert lock["history"][1]["previous_entry_sha256"] is None  # default chains on its own
    ci = protocol.load("ci", protocol_dir)
    assert freeze.verify(ci)["sequence"] == 5
    assert [d["reason"] for d in freeze.deviations(protocol_dir, "ci")] == \
        ["longer settle", "new seed"]
    freeze.verify(protocol.load("default", protocol_dir))


def test_new_sequence_follows_the_highest_despite_gaps(protocol_dir):
    """The repository's ci lock has gaps in its sequences (1, 4, ...): a re-freeze takes
    the highest plus one, not the count plus one."""
    (protocol_dir / "prereg.lock").write_bytes(
        (repository_protocol("ci") / "prereg.lock").read_bytes())
    history = _lock(repository_protocol("ci"))["history"]
    highest = max(e["sequence"] for e in history)
    assert highest > len(history)                   # the gaps this test is about
    freeze.verify(protocol.load("ci", protocol_dir))
    edit_yaml(protocol_dir / "studies" / "ci_static.yaml", lambda d: d.update(seed=7))
    (entry,) = freeze.freeze(protocol_dir, ["ci"], reason="r")
    assert entry["sequence"] == highest + 1
    last_ci = [e for e in history if e["profile"] == "ci"][-1]
    assert entry["previous_entry_sha256"] == last_ci["entry_sha256"]
    freeze.verify(protocol.load("ci", protocol_dir))


def _legacy(lock):
    """``lock`` as written before the chain fields."""
    return {**lock, "history": [{k: v for k, v in e.items() if k not in CHAIN_FIELDS}
                                for e in lock["history"]]}


MIGRATED = Path(__file__).parent / "reference" / "prereg_at_migration"
"""The repository's locks as the one-off chain migration (2026-12-17, 50b3f8c) wrote them."""


@pytest.mark.parametrize("profile", ["ci", "default"])
def test_repository_locks_are_the_migration_of_their_legacy_form(profile):
    """Migration added the chain fields and changed nothing else, and the result checks;
    the committed lock extends that history (later freezes only append)."""
    path = repository_protocol(profile) / "prereg.lock"
    migrated = json.loads((MIGRATED / f"{profile}.lock").read_text())
    freeze.check_lock(migrated, path)
    assert freeze.migrate_to_chain(_legacy(migrated), path) == migrated
    committed = json.loads(path.read_text())
    freeze.check_lock(committed, path)
    assert committed["history"][:len(migrated["history"])] == migrated["history"]


def test_migration_refuses_a_broken_or_migrated_lock(protocol_dir):
    lock = _make_history(protocol_dir)
    path = protocol_dir / "prereg.lock"
    with pytest.raises(ProtocolError, match="already migrated"):
        freeze.migrate_to_chain(lock, path)
    migrated = freeze.migrate_to_chain(_legacy(lock), path)
    assert [e["files_sha256"] is None for e in migrated["history"]] == \
        [True, False, False, True, False]
    freeze.check_lock(migrated, path)
    broken = _legacy(lock)
    broken["history"].pop(3)
    with pytest.raises(ProtocolError) as info:
        freeze.migrate_to_chain(broken, path)
    assert info.value.field == "history[3].previous_sha256"


def test_migrate_lock_file_rewrites_a_legacy_lock_that_then_verifies(protocol_dir):
    _write_lock(protocol_dir, _legacy(_make_history(protocol_dir)))
    with pytest.raises(ProtocolError, match="lock field missing"):
        freeze.verify(protocol.load("ci", protocol_dir))
    freeze.migrate_lock_file(protocol_dir / "prereg.lock")
    freeze.verify(protocol.load("ci", protocol_dir))


def _commit(directory):
    """Make ``directory`` a git checkout with everything committed."""
    git = ["git", "-C", str(directory), "-c", "user.name=test", "-c",
           "user.email=test@localhost"]
    for args in (["init", "-q"], ["add", "-A"], ["commit", "-q", "-m", "frozen"]):
        subprocess.run([*git, *args], check=True, capture_output=True)


@pytest.mark.case("altered deviation records")
def test_a_consistent_rewrite_of_the_committed_history_is_refused(history_dir):
    """The last entry's reason rewritten and the entry rehashed: the chain still holds
    (nothing after it, and profiles do not record entry hashes), so only the committed
    lock can tell; it does, naming the entry."""
    _commit(history_dir)
    lock = _lock(history_dir)
    lock["history"][4]["reason"] = "a better story"
    _rehash(lock["history"][4])
    freeze.check_lock(lock, "prereg.lock")        # a consistent chain
    _write_lock(history_dir, lock)
    with pytest.raises(ProtocolError) as info:
        freeze.verify(protocol.load("ci", history_dir))
    assert (info.value.file, info.value.field) == (str(history_dir / "prereg.lock"),
                                                   "history[4]")
    assert info.value.rule == freeze.ALTERED
    assert "committed history was rewritten" in info.value.detail


def test_a_freeze_appended_to_the_committed_history_is_accepted(history_dir):
    _commit(history_dir)
    edit_yaml(history_dir / "studies" / "ci_static.yaml", lambda d: d.update(seed=6))
    assert len(freeze.freeze(history_dir, ["ci"], reason="appended")) == 1
    freeze.verify(protocol.load("ci", history_dir))
    lock = _lock(history_dir)
    lock["history"] = lock["history"][:5]                # the appended entry dropped again
    lock["profiles"]["ci"] = json.loads(subprocess.run(
        ["git", "-C", str(history_dir), "show", "HEAD:./prereg.lock"], check=True,
        capture_output=True).stdout)["profiles"]["ci"]
    _write_lock(history_dir, lock)
    edit_yaml(history_dir / "studies" / "ci_static.yaml", lambda d: d.update(seed=5))
    freeze.verify(protocol.load("ci", history_dir))      # back to the committed lock
