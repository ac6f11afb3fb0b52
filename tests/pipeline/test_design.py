"""Design check: minimum attainable sign-flip p times the Holm family size."""

import itertools

import numpy as np
import pytest

from pipeline import protocol
from pipeline.protocol import design
from pipeline.protocol.errors import ProtocolError

from .conftest import edit_yaml


@pytest.mark.parametrize("sessions", [2, 3, 5, 8])
def test_min_p_is_the_exact_sign_flip_minimum(sessions):
    """Enumerate all 2^S sign patterns for an all-positive effect vector."""
    effects = [1.0] * sessions
    total = sum(effects)
    flips = list(itertools.product([1, -1], repeat=sessions))
    two = sum(abs(sum(s * e for s, e in zip(f, effects, strict=True))) >= total for f in flips)
    one = sum(sum(s * e for s, e in zip(f, effects, strict=True)) >= total for f in flips)
    assert design.min_attainable_p(sessions, "two-sided") == two / 2**sessions
    assert design.min_attainable_p(sessions, "greater") == one / 2**sessions
    assert design.min_attainable_p(sessions, "less") == one / 2**sessions


def _confirmatory_ci(protocol_dir, sessions, alternative, extra_contrasts=0):
    edit_yaml(protocol_dir / "studies" / "ci_static.yaml", lambda d: d.update(sessions=sessions))

    def change(doc):
        first = doc["contrasts"][0]
        first.update(status="confirmatory", alternative=alternative, gates="confirmatory")
        for i in range(extra_contrasts):
            doc["contrasts"].append({**first, "id": f"extra_{i}", "status": "descriptive"})
    edit_yaml(protocol_dir / "claims" / "ci_static.yaml", change)
    return protocol.load("ci", protocol_dir)


def test_too_few_sessions_is_refused_with_the_number(protocol_dir):
    proto = _confirmatory_ci(protocol_dir, sessions=5, alternative="two-sided")
    with pytest.raises(ProtocolError) as info:
        design.check(proto)
    assert info.value.field == "contrasts[0]"
    assert info.value.rule == "design cannot reach alpha"
    assert "S = 5" in info.value.detail and "0.0625" in info.value.detail


def test_family_size_multiplies_the_bound(protocol_dir):
    proto = _confirmatory_ci(protocol_dir, sessions=6, alternative="two-sided")
    assert design.check(proto)[0]["holm_bound"] == pytest.approx(2 / 64)


def test_family_size_can_make_a_design_unreachable(protocol_dir):
    proto = _confirmatory_ci(protocol_dir, sessions=6, alternative="two-sided",
                             extra_contrasts=1)
    with pytest.raises(ProtocolError, match=r"m = 2 gives 0\.0625"):
        design.check(proto)


def test_one_sided_halves_the_bound(protocol_dir):
    proto = _confirmatory_ci(protocol_dir, sessions=5, alternative="greater")
    assert design.check(proto)[0]["holm_bound"] == pytest.approx(1 / 32)


def test_descriptive_contrasts_are_not_refused(protocol_dir):
    rows = design.check(protocol.load("ci", protocol_dir))
    assert rows[0]["reachable"] is False and rows[0]["status"] == "descriptive"


def test_default_profile_design_passes(protocol_dir):
    rows = design.check(protocol.load("default", protocol_dir))
    assert all(r["reachable"] for r in rows if r["status"] == "confirmatory")


@pytest.mark.parametrize("tuples", [3, 6, 10])
def test_min_p_is_the_exact_tuple_wilcoxon_minimum(tuples):
    """All J session-tuple values of one sign: scipy's exact Wilcoxon gives 2^-J."""
    from scipy import stats

    d = -np.arange(1.0, tuples + 1)
    assert stats.wilcoxon(d, alternative="less", method="exact").pvalue == pytest.approx(
        design.min_attainable_p(tuples, "less"), rel=1e-12)
    assert stats.wilcoxon(d, method="exact").pvalue == pytest.approx(
        design.min_attainable_p(tuples, "two-sided"), rel=1e-12)


def _condition_weighted_ci(protocol_dir, sessions):
    edit_yaml(protocol_dir / "studies" / "ci_static.yaml",
              lambda d: (d.update(sessions=sessions), d["conditions"].append(
                  {"id": "flat_v1", "terrain": "flat", "entry_speed_mps": 1.0})))

    def change(doc):
        first = doc["contrasts"][0]
        first.pop("condition")
        first.update(conditions={"flat_v1": 1, "flat_v0": -1}, status="confirmatory",
                     alternative="less", gates="confirmatory")
    edit_yaml(protocol_dir / "claims" / "ci_static.yaml", change)
    return protocol.load("ci", protocol_dir)


def test_condition_weighted_contrast_states_its_test_and_bound(protocol_dir):
    row = design.check(_condition_weighted_ci(protocol_dir, sessions=6))[0]
    assert row["test"] == "wilcoxon-session-tuples"
    assert row["p_min"] == 2.0 ** -6 and row["reachable"]


def test_condition_weighted_contrast_with_too_few_sessions_is_refused(protocol_dir):
    with pytest.raises(ProtocolError, match=r"\(wilcoxon-session-tuples\): S = 4"):
        design.check(_condition_weighted_ci(protocol_dir, sessions=4))


def _cross_study_ci(protocol_dir, ladder_sessions, jump_sessions, alternative):
    """ci_cross_study's contrast (terms in ci_ladder and ci_jump) made confirmatory, with
    the two studies at the given S."""
    for study, sessions in (("ci_ladder", ladder_sessions), ("ci_jump", jump_sessions)):
        edit_yaml(protocol_dir / "studies" / f"{study}.yaml",
                  lambda d, s=sessions: d.update(sessions=s))
    edit_yaml(protocol_dir / "claims" / "ci_cross_study.yaml",
              lambda d: d["contrasts"][0].update(status="confirmatory", gates="confirmatory",
                                                 alternative=alternative))
    return protocol.load("ci", protocol_dir)


def _cross_row(rows):
    return next(r for r in rows if r["contrast"] == "ci_x_takeoff_pitch_ladder_vs_jump")


def test_cross_study_contrast_counts_the_tuples_of_its_smallest_study(protocol_dir):
    """J = min S over the terms' studies (session labels 1..S in each): ci_ladder at 8,
    ci_jump at 6 give 6 tuples, one-sided p_min 2^-6."""
    row = _cross_row(design.check(_cross_study_ci(protocol_dir, 8, 6, "greater")))
    assert (row["test"], row["sessions"], row["family_size"]) == (
        "wilcoxon-session-tuples", 6, 1)
    assert row["p_min"] == 2.0 ** -6 and row["reachable"]


def test_cross_study_contrast_that_cannot_reach_alpha_is_refused(protocol_dir):
    """ci_ladder at 4 sessions caps the tuples at 4 whatever ci_jump has: two-sided p_min
    2/2^4 = 0.125."""
    proto = _cross_study_ci(protocol_dir, 4, 10, "two-sided")
    with pytest.raises(ProtocolError) as info:
        design.check(proto)
    assert info.value.file.endswith("claims/ci_cross_study.yaml")
    assert (info.value.field, info.value.rule) == ("contrasts[0]", "design cannot reach alpha")
    assert "(wilcoxon-session-tuples): S = 4 sessions" in info.value.detail
    assert "0.125" in info.value.detail
