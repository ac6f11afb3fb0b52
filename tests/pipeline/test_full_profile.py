"""The `full` profile (docs/protocol.md, profiles and their closure): it loads, validates, is
frozen and passes the design check, without running anything."""

from pipeline import protocol
from pipeline.protocol import design, freeze
from pipeline.report.sections import claims

from .conftest import REPO

CONFIRMATORY_8X3 = {"boundary", "timing_11_5", "washboard"}


def test_full_profile_loads_validates_and_passes_the_design_check():
    proto = protocol.load("full", REPO / "protocol")
    freeze.verify(proto)
    rows = design.check(proto)
    alpha = proto.analysis["alpha"]
    assert all(r["holm_bound"] < alpha for r in rows if r["status"] == "confirmatory")
    assert {r["family"] for r in rows} == set(proto.families)
    # every study of the default profile is in full; seeds are distinct across the profile
    default = protocol.load("default", REPO / "protocol")
    assert set(default.studies) <= set(proto.studies)
    seeds = [s.seed for s in proto.studies.values()]
    assert len(seeds) == len(set(seeds))


def test_full_profile_runs_the_paper_n():
    """Confirmatory selector/timing/washboard studies at 8 x 3; N = 30 studies at 10 x 3;
    the Holm bound of the 40/13 boundary row is the paper's 3 x 2/2^8 = 0.0234."""
    proto = protocol.load("full", REPO / "protocol")
    for family in CONFIRMATORY_8X3:
        study = proto.studies[proto.families[family].study]
        assert (study.sessions, study.pairs_per_session) == (8, 3)
    for study_id in ("speed_ladder_35", "cross_geometry_13", "kicker_r35_ladder",
                     "kicker_r22_ladder", "kicker_2x2", "stroke_r10_20_13", "ends_35_13"):
        study = proto.studies[study_id]
        assert study.sessions * study.pairs_per_session == 30
    rows = {r["contrast"]: r for r in design.design_rows(proto)}
    # the paper's Holm families (3 and 2 rows) plus the located stage-2 row each
    assert rows["bd_ok_dart_s_vs_dart_a40_v13"]["holm_bound"] == 4 * 2 / 2**8
    assert rows["tm_ok_t035_vs_static"]["holm_bound"] == 3 * 2 / 2**8


def test_every_paper_contrast_is_defined_in_the_full_profile():
    proto = protocol.load("full", REPO / "protocol")
    defined = {c.id for f in proto.families.values() for c in f.contrasts}
    for claim in claims.paper_claims(proto):
        assert set(claim["contrasts"]) <= defined, claim["id"]


def test_factorial_interaction_is_the_papers_weighted_contrast():
    """Paper Sec. V-D, Fig. 5(b): joint - preset - dart + neutral, post-touchdown success,
    two-sided; descriptive (the paper's confirmatory scope is the 40/13 and timing rows)."""
    proto = protocol.load("full", REPO / "protocol")
    spec = next(s for s in proto.contrasts("factorial_35_16") if s["id"] == "fx_ok_interaction")
    assert spec["weights"] == {"joint": 1, "preset": -1, "dart": -1, "neutral": 1}
    assert (spec["status"], spec["endpoint"], spec["alternative"]) == (
        "descriptive", "post_touchdown_ok", "two-sided")
    claim = next(c for c in claims.paper_claims(proto) if c["id"] == "factorial_35_16")
    assert claim["contrasts"] == ["fx_ok_interaction"]


def test_valley_contrasts_are_the_condition_weighted_reading_of_the_paper():
    """Paper Sec. V-C, Fig. 4 (weights: our reading, protocol/claims/speed_ladder_valley.yaml):
    global = mean(11.5, 12) - mean(10, 13), local = 12 - 11.5 of preset - natural landing
    pitch, one-sided (valley below), confirmatory; Holm bound 2 x 2^-10 over 10 tuples."""
    proto = protocol.load("full", REPO / "protocol")
    specs = {s["id"]: s for s in proto.contrasts("speed_ladder_35")}
    assert specs["sl_valley_global"]["conditions"] == {"a35_v11_5": 0.5, "a35_v12": 0.5,
                                                       "a35_v10": -0.5, "a35_v13": -0.5}
    assert specs["sl_valley_local"]["conditions"] == {"a35_v12": 1, "a35_v11_5": -1}
    for cid in ("sl_valley_global", "sl_valley_local"):
        spec = specs[cid]
        assert (spec["arm_a"], spec["arm_b"], spec["endpoint"], spec["alternative"],
                spec["status"]) == ("preset", "natural", "first_contact_pitch_rad", "less",
                                    "confirmatory")
    rows = {r["contrast"]: r for r in design.design_rows(proto)}
    assert rows["sl_valley_global"]["test"] == "wilcoxon-session-tuples"
    assert rows["sl_valley_global"]["holm_bound"] == 2 / 2**10
    claim = next(c for c in claims.paper_claims(proto) if c["id"] == "speed_ladder_valley")
    assert claim["contrasts"] == ["sl_valley_global", "sl_valley_local"]
    assert claim["expected_sign"] == -1


def test_stroke_monotonicity_and_robustness_versus_nominal_are_cross_study_contrasts():
    """Paper Sec. V-C, Table I: the rho = 15 % point is ends_20_13's preset_both arm; the
    two adjacent gain differences per endpoint are one-sided and confirmatory (Holm bound
    4 x 2^-10 over 10 session tuples); each robustness variant minus the nominal gain is
    two-sided and descriptive; paper.yaml maps them to stroke_scaling and
    platform_robustness."""
    proto = protocol.load("full", REPO / "protocol")
    assert {"stroke_monotonic", "robust_vs_nominal"} <= set(proto.cross_study_families)
    rows = {r["contrast"]: r for r in design.design_rows(proto)}
    monotonic = {s["id"]: s for s in proto.cross_study_contrasts("stroke_monotonic")}
    nominal = {"study": "ends_20_13", "condition": "a20_v13", "arm_a": "preset_both",
               "arm_b": "natural"}
    for cid, spec in monotonic.items():
        assert (spec["status"], spec["alternative"]) == ("confirmatory", "greater")
        assert rows[cid]["holm_bound"] == 4 / 2**10
        weights = {t["study"]: t["weight"] for t in spec["terms"]}
        assert weights == ({"ends_20_13": 1, "stroke_r10_20_13": -1} if "r15_vs_r10" in cid
                           else {"stroke_r20_20_13": 1, "ends_20_13": -1})
        assert {k: v for k, v in next(t for t in spec["terms"]
                                      if t["study"] == "ends_20_13").items()
                if k != "weight"} == nominal
    for spec in proto.cross_study_contrasts("robust_vs_nominal"):
        assert (spec["status"], spec["alternative"], spec["endpoint"]) == (
            "descriptive", "two-sided", "first_contact_pitch_rad")
        assert [t["weight"] for t in spec["terms"]] == [1, -1]
        assert spec["terms"][0]["study"].startswith("robust_")
        assert {k: v for k, v in spec["terms"][1].items() if k != "weight"} == nominal
    claims_by_id = {c["id"]: c for c in claims.paper_claims(proto)}
    assert set(monotonic) <= set(claims_by_id["stroke_scaling"]["contrasts"])
    assert {s["id"] for s in proto.cross_study_contrasts("robust_vs_nominal")} <= set(
        claims_by_id["platform_robustness"]["contrasts"])
