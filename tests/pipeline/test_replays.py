"""The profile's `replays:` list: validation messages name the field and the rule."""

import pytest

from pipeline import protocol, replays
from pipeline.protocol.errors import ProtocolError
from pipeline.protocol.model import Replay

from .conftest import edit_yaml, repository_protocol


def _with_replay(protocol_dir, **change):
    def edit(doc):
        doc["replays"][0].update(change)
    edit_yaml(protocol_dir / "profiles" / "ci.yaml", edit)
    with pytest.raises(ProtocolError) as info:
        protocol.load("ci", protocol_dir)
    return info.value


@pytest.mark.parametrize("profile, studies", [
    ("ci", {"ci_selector": "a20_r1_v8"}),
    ("default", {"dart_s_35_13": "a35_v13", "boundary_40_13": "a40_v13"}),
])
def test_repository_profiles_replay_dart_and_dart_s(profile, studies):
    """The default profile also draws the paper's boundary condition (40 deg / 13 m/s)."""
    entries = replays.entries(protocol.load(profile, repository_protocol(profile)))
    assert entries == [Replay(study, condition, ("dart", "dart_s"), 1, 1)
                       for study, condition in studies.items()]
    assert [replays.path_of(e) for e in entries] == [
        f"results/replays/{study}/{condition}_s1_p1.png"
        for study, condition in studies.items()]


@pytest.mark.parametrize("change, field, rule", [
    ({"study": "nope"}, "replays[0].study", "unknown study"),
    ({"condition": "nope"}, "replays[0].condition", "unknown condition"),
    ({"arms": ["dart", "natural"]}, "replays[0].arms[1]", "unknown arm"),
    ({"session": 3}, "replays[0].session", "session out of range"),
    ({"pair": 2}, "replays[0].pair", "pair out of range"),
])
def test_bad_replay_is_refused_at_its_field(protocol_dir, change, field, rule):
    err = _with_replay(protocol_dir, **change)
    assert err.file.endswith("profiles/ci.yaml")
    assert (err.field, err.rule) == (field, rule)


@pytest.mark.parametrize("change, field, rule", [
    ({"arms": []}, "replays[0].arms", "schema rule 'minItems'"),
    ({"frames": 4}, "replays[0].frames", "schema rule 'additionalProperties'"),
    ({"session": 0}, "replays[0].session", "schema rule 'minimum'"),
])
def test_replay_schema_errors(protocol_dir, change, field, rule):
    err = _with_replay(protocol_dir, **change)
    assert (err.field, err.rule) == (field, rule)


def test_duplicate_replay_is_refused(protocol_dir):
    edit_yaml(protocol_dir / "profiles" / "ci.yaml",
              lambda d: d["replays"].append(dict(d["replays"][0], arms=["dart"])))
    with pytest.raises(ProtocolError) as info:
        protocol.load("ci", protocol_dir)
    assert (info.value.field, info.value.rule) == ("replays[1]", "duplicate replay")


def test_a_profile_without_replays_is_valid(protocol_dir):
    edit_yaml(protocol_dir / "profiles" / "ci.yaml", lambda d: d.pop("replays"))
    assert replays.entries(protocol.load("ci", protocol_dir)) == []
