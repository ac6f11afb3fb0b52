"""Seeds, nuisance and pairing of the design expansion."""

import hashlib

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from pipeline import protocol
from pipeline.sessions import expand, seeds

from .conftest import REPO, edit_yaml

STUDY, CONDITION = "first_contact_35_13", "a35_v13"


@pytest.fixture(scope="module")
def default():
    return protocol.load("default", REPO / "protocol")


def _spec(proto, study=STUDY, condition=CONDITION, session=1):
    return expand.session_spec(proto, study, condition, session, {"protocol_sha256": "x"})


def test_entropy_encoding_is_as_documented(default):
    study = default.studies[STUDY]
    entropy = seeds.session_entropy(study.seed, default.sha256, STUDY, CONDITION, 4)
    digest = [int.from_bytes(hashlib.sha256(s.encode()).digest(), "big")
              for s in (STUDY, CONDITION)]
    assert entropy == [study.seed, int(default.sha256, 16), *digest, 4]
    expected = np.random.SeedSequence(entropy).generate_state(1, dtype=np.uint64)[0] >> 1
    assert _spec(default, session=4)["session"]["seed"] == int(expected)


def test_same_protocol_same_spec(default):
    again = protocol.load("default", REPO / "protocol")
    assert _spec(default, session=3) == _spec(again, session=3)


def test_session_condition_study_change_seeds_and_nuisance(default):
    specs = [_spec(default, session=1), _spec(default, session=2),
             _spec(default, study="post_touchdown_35_13", session=1)]
    assert len({s["session"]["seed"] for s in specs}) == 3
    assert len({s["session"]["nuisance"]["friction_scale"] for s in specs}) == 3


def test_condition_enters_the_seed(default):
    study = default.studies[STUDY]
    a = seeds.session_entropy(study.seed, default.sha256, STUDY, "a35_v13", 1)
    b = seeds.session_entropy(study.seed, default.sha256, STUDY, "a35_v14", 1)
    assert seeds.session_seed(a) != seeds.session_seed(b)


def test_protocol_hash_enters_the_seed(protocol_dir, default):
    edit_yaml(protocol_dir / "analysis.yaml", lambda d: d.update(alpha=0.049))
    edited = protocol.load("default", protocol_dir)
    assert edited.sha256 != default.sha256
    assert _spec(edited)["session"]["seed"] != _spec(default)["session"]["seed"]


def test_pairs_share_pair_level_nuisance_across_arms(default):
    runs = _spec(default, session=2)["runs"]
    study = default.studies[STUDY]
    by_pair = {}
    for run in runs:
        by_pair.setdefault(run["meta"]["pair"], []).append(run)
    assert sorted(by_pair) == list(range(1, study.pairs_per_session + 1))
    offsets = set()
    for pair_runs in by_pair.values():
        assert sorted(r["meta"]["arm"] for r in pair_runs) == sorted(study.arm_ids)
        assert len({tuple(sorted(r["nuisance"].items())) for r in pair_runs}) == 1
        offsets.add(pair_runs[0]["nuisance"]["entry_speed_offset_mps"])
    assert len(offsets) == len(by_pair)
    assert len({r["nuisance"]["friction_scale"] for r in runs}) == 1


def test_order_is_a_recorded_permutation_and_varies(default):
    seen = set()
    for session in range(1, 9):
        runs = _spec(default, session=session)["runs"]
        for pair in {r["meta"]["pair"] for r in runs}:
            pair_runs = [r for r in runs if r["meta"]["pair"] == pair]
            assert [r["meta"]["order"] for r in pair_runs] == list(range(len(pair_runs)))
            seen.add(tuple(r["meta"]["arm"] for r in pair_runs))
    assert seen == {("natural", "preset"), ("preset", "natural")}


def test_listing_order_of_arms_and_variables_does_not_matter():
    """Given one hash, the draws do not depend on how arms or variables are listed.

    (Reordering a YAML list changes the parsed content, hence the hash and all seeds.)
    """
    entropy = seeds.session_entropy(1, "cd" * 32, "s", "c", 2)
    arms = ["dart", "neutral", "preset"]
    assert seeds.arm_order(arms, entropy, 3) == seeds.arm_order(arms[::-1], entropy, 3)
    model = {"pair": {"start_offset_m": {"dist": "uniform", "low": -1, "high": 1},
                      "entry_speed_offset_mps": {"dist": "normal", "mean": 0, "sd": 1}}}
    flipped = {"pair": dict(reversed(list(model["pair"].items())))}
    assert seeds.pair_nuisance(model, entropy, 1) == seeds.pair_nuisance(flipped, entropy, 1)
    alone = {"pair": {"start_offset_m": model["pair"]["start_offset_m"]}}
    assert (seeds.pair_nuisance(alone, entropy, 1)["start_offset_m"]
            == seeds.pair_nuisance(model, entropy, 1)["start_offset_m"])


def test_run_ids_are_unique_and_carry_the_design(default):
    runs = _spec(default, session=7)["runs"]
    assert len({r["run_id"] for r in runs}) == len(runs)
    assert runs[0]["run_id"].startswith(f"{STUDY}/{CONDITION}/s07/p1/")


def test_constant_distribution_is_exact(default):
    runs = _spec(default, study="static_authority", condition="flat_v0")["runs"]
    assert {r["nuisance"]["entry_speed_offset_mps"] for r in runs} == {0.0}


@settings(max_examples=50, deadline=None)
@given(st.tuples(st.text(min_size=1, max_size=8), st.text(min_size=1, max_size=8),
                 st.integers(1, 99)),
       st.tuples(st.text(min_size=1, max_size=8), st.text(min_size=1, max_size=8),
                 st.integers(1, 99)))
def test_distinct_sessions_get_distinct_seeds(a, b):
    sha = "ab" * 32
    same = a == b
    sa = seeds.session_seed(seeds.session_entropy(7, sha, *a))
    sb = seeds.session_seed(seeds.session_entropy(7, sha, *b))
    assert (sa == sb) == same
