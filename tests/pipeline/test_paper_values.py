"""The paper's reference values (pipeline/report/paper_values.py) against the protocol.

Each check is a function returning its problems (one line each), run on the module's data
and, in the self-tests at the end, on small bad records, so that each is known to be able
to fail:

1. every key of EFFECTS, every contrast of RATES and of SERIES is a contrast id of
   protocol/claims/*.yaml (parsed with ``yaml.safe_load``);
2. units agree with the contrast's endpoint suffix (``_rad`` deg, ``_radps`` deg/s, ``_g``
   g, ``_s`` s, ``_mps`` m/s, binary a difference of proportions), a relative percent only
   for an endpoint protocol/paper.yaml lists as ``relative_endpoints`` of a claim with that
   contrast;
3. low <= value <= high and ci_low <= value <= ci_high where present; a binary effect within
   the bounds its weights allow;
4. 0 <= k <= n for every count, which is the arm (arm_a / arm_b / weighted arm) at the
   condition of each contrast it names;
5. for a binary contrast whose every arm has a count, the effect is Σ w k/n (k_a/n_a −
   k_b/n_b for two arms) up to the paper's rounding to three decimals.
"""

from pathlib import Path

import pytest
import yaml

from pipeline.report import paper_values as pv

REPO = Path(__file__).resolve().parents[2]
CLAIMS = REPO / "protocol" / "claims"
PAPER = REPO / "protocol" / "paper.yaml"
MODULE = REPO / "pipeline" / "report" / "paper_values.py"

ROUNDING = 5e-4
"""The paper states proportions to three decimals (+0.417 for 10/24)."""


def load_contrasts() -> dict[str, dict]:
    """Every contrast of protocol/claims/*.yaml by id."""
    out: dict[str, dict] = {}
    for path in sorted(CLAIMS.glob("*.yaml")):
        for c in yaml.safe_load(path.read_text(encoding="utf-8")).get("contrasts", []):
            assert c["id"] not in out, f"contrast {c['id']} defined twice"
            out[c["id"]] = c
    return out


def load_relative() -> dict[str, set[str]]:
    """contrast id -> the relative_endpoints of the paper.yaml claims listing it."""
    out: dict[str, set[str]] = {}
    for claim in yaml.safe_load(PAPER.read_text(encoding="utf-8"))["claims"]:
        for cid in [*claim.get("contrasts", []), *claim.get("located_contrasts", [])]:
            out.setdefault(cid, set()).update(claim.get("relative_endpoints", []))
    return out


@pytest.fixture(scope="module")
def contrasts() -> dict[str, dict]:
    return load_contrasts()


@pytest.fixture(scope="module")
def relative() -> dict[str, set[str]]:
    return load_relative()


def is_binary(endpoint: str) -> bool:
    return endpoint.endswith("_ok") or endpoint == "preset_done_before_fillet"


def expected_unit(endpoint: str) -> str:
    """The display unit of ``endpoint`` by its suffix (independent of the module's)."""
    if is_binary(endpoint):
        return "difference of proportions"
    for suffix, unit in (("_radps", "deg/s"), ("_rad", "deg"), ("_g", "g"), ("_mps", "m/s"),
                         ("_s", "s")):
        if endpoint.endswith(suffix):
            return unit
    raise AssertionError(f"no unit rule for endpoint {endpoint}")


def arm_weights(contrast: dict) -> dict[str, float]:
    """Arm -> weight of a contrast at one condition (arm_a +1, arm_b -1, or ``weights``)."""
    if "weights" in contrast:
        return {arm: float(w) for arm, w in contrast["weights"].items()}
    if "arm_a" in contrast and "arm_b" in contrast:
        return {contrast["arm_a"]: 1.0, contrast["arm_b"]: -1.0}
    return {}


# --------------------------------------------------------------------------- checks


def effect_problems(effects: dict, contrasts: dict, relative: dict) -> list[str]:
    out = []
    for key, e in effects.items():
        where = f"EFFECTS[{key}]"
        if key != e.contrast:
            out.append(f"{where}: keyed by {key} but is contrast {e.contrast}")
        c = contrasts.get(e.contrast)
        if c is None:
            out.append(f"{where}: no contrast {e.contrast} in protocol/claims")
            continue
        endpoint = c["endpoint"]
        if not (e.unit == expected_unit(endpoint) or (
                e.unit == pv.RELATIVE_PERCENT and endpoint in relative.get(e.contrast, ()))):
            out.append(f"{where}: unit {e.unit!r} for endpoint {endpoint}")
        if (e.low is None) != (e.high is None):
            out.append(f"{where}: a range needs both low and high")
        if e.value is None and e.low is None:
            out.append(f"{where}: neither a value nor a range")
        if e.low is not None and e.high is not None and not e.low <= e.high:
            out.append(f"{where}: low {e.low} > high {e.high}")
        if e.value is not None and e.low is not None and not e.low <= e.value <= e.high:
            out.append(f"{where}: value {e.value} outside [{e.low}, {e.high}]")
        if (e.ci_low is None) != (e.ci_high is None):
            out.append(f"{where}: an interval needs both ci_low and ci_high")
        if e.ci_low is not None:
            if e.value is None:
                out.append(f"{where}: an interval without a value")
            elif not e.ci_low <= e.value <= e.ci_high:
                out.append(f"{where}: value {e.value} outside [{e.ci_low}, {e.ci_high}]")
        if is_binary(endpoint):
            bound = sum(w for w in arm_weights(c).values() if w > 0) or 1.0
            numbers = [x for x in (e.value, e.low, e.high, e.ci_low, e.ci_high) if x is not None]
            if any(abs(x) > bound + 1e-12 for x in numbers):
                out.append(f"{where}: {numbers} outside ±{bound} for a binary contrast")
        if not e.source.startswith("the paper") or not e.quote.strip():
            out.append(f"{where}: source must cite 'the paper, ...' and quote must be given")
    return out


def rate_problems(rates, contrasts: dict) -> list[str]:
    out = []
    seen: set[tuple[str, str]] = set()
    for r in rates:
        where = f"rate {r.arm}@{r.condition}"
        if not (isinstance(r.k, int) and isinstance(r.n, int) and 0 <= r.k <= r.n and r.n > 0):
            out.append(f"{where}: k/n = {r.k}/{r.n}")
        if not r.contrasts:
            out.append(f"{where}: belongs to no contrast")
        for cid, role in r.contrasts:
            c = contrasts.get(cid)
            if c is None:
                out.append(f"{where}: no contrast {cid} in protocol/claims")
                continue
            if not is_binary(c["endpoint"]):
                out.append(f"{where}: {cid} has a non-binary endpoint {c['endpoint']}")
            if c.get("condition") != r.condition:
                out.append(f"{where}: {cid} is at condition {c.get('condition')}")
            if role in ("arm_a", "arm_b"):
                if c.get(role) != r.arm:
                    out.append(f"{where}: {role} of {cid} is {c.get(role)}")
            elif role == "weights":
                if r.arm not in c.get("weights", {}):
                    out.append(f"{where}: {cid} has no weight for arm {r.arm}")
            else:
                out.append(f"{where}: unknown role {role!r} in {cid}")
            if (cid, r.arm) in seen:
                out.append(f"{where}: a second count for arm {r.arm} of {cid}")
            seen.add((cid, r.arm))
        if not r.source.startswith("the paper") or not r.quote.strip():
            out.append(f"{where}: source must cite 'the paper, ...' and quote must be given")
    return out


def derived_problems(effects: dict, rates, contrasts: dict) -> list[str]:
    """Binary contrasts whose every arm has a count: the effect is Σ w k/n."""
    by_contrast: dict[str, dict[str, float]] = {}
    for r in rates:
        for cid, _ in r.contrasts:
            by_contrast.setdefault(cid, {})[r.arm] = r.k / r.n
    out = []
    for cid, props in sorted(by_contrast.items()):
        weights = arm_weights(contrasts.get(cid, {}))
        if not weights or set(weights) - set(props):
            continue
        expected = sum(w * props[arm] for arm, w in weights.items())
        e = effects.get(cid)
        if e is None or e.value is None:
            out.append(f"{cid}: counts give {expected:+.4f} but EFFECTS has no value")
        elif abs(e.value - expected) > ROUNDING:
            out.append(f"{cid}: EFFECTS {e.value:+.4f} but counts give {expected:+.4f}")
    return out


def series_problems(series, effects: dict, contrasts: dict) -> list[str]:
    out = []
    for s in series:
        where = f"series {s.figure} {s.quantity[:40]!r}"
        if not len(s.x) == len(s.y) == len(s.contrasts) or not s.x:
            out.append(f"{where}: x, y and contrasts differ in length or are empty")
        if list(s.x) != sorted(s.x):
            out.append(f"{where}: x not in order")
        for cid, y in zip(s.contrasts, s.y, strict=False):
            c = contrasts.get(cid)
            if c is None:
                out.append(f"{where}: no contrast {cid} in protocol/claims")
                continue
            if s.y_unit != expected_unit(c["endpoint"]):
                out.append(f"{where}: unit {s.y_unit} for endpoint {c['endpoint']}")
            e = effects.get(cid)
            if e is not None and e.value is not None and e.value != y:
                out.append(f"{where}: y {y} but EFFECTS[{cid}] is {e.value}")
    return out


# --------------------------------------------------------------------------- tests


def assert_clean(title: str, problems: list[str]) -> None:
    assert not problems, f"{title} ({len(problems)}):\n  " + "\n  ".join(problems)


def test_effects_match_the_protocol(contrasts, relative):
    assert pv.EFFECTS, "no paper values"
    assert_clean("paper effects", effect_problems(pv.EFFECTS, contrasts, relative))


def test_rates_match_the_protocol(contrasts):
    assert_clean("paper rates", rate_problems(pv.RATES, contrasts))


def test_effects_from_rates(contrasts):
    assert_clean("effects against their counts",
                 derived_problems(pv.EFFECTS, pv.RATES, contrasts))


def test_series_match_effects(contrasts):
    assert_clean("paper series", series_problems(pv.SERIES, pv.EFFECTS, contrasts))


def test_binary_endpoints_and_display_units(contrasts):
    endpoints = {c["endpoint"] for c in contrasts.values()}
    assert {e for e in endpoints if is_binary(e)} == pv.BINARY_ENDPOINTS
    for endpoint in endpoints:
        assert pv.display_unit(endpoint) == expected_unit(endpoint), endpoint


def test_paper_effect_lookup():
    assert pv.paper_effect("bd_ok_dart_s_vs_dart_a40_v13").value == 1.0
    assert pv.paper_effect("no_such_contrast") is None
    assert set(pv.paper_rates("tm_ok_t035_vs_static")) == {"timed_t035", "static"}
    assert pv.paper_rates("no_such_contrast") == {}


def test_module_cites_the_paper_not_a_path():
    text = MODULE.read_text(encoding="utf-8")
    assert "shared/" not in text and ".tex" not in text


# --------------------------------------------------------------------------- self-tests

FAKE = {
    "x_ok": {"id": "x_ok", "endpoint": "post_touchdown_ok", "condition": "c1",
             "arm_a": "a", "arm_b": "b"},
    "x_int": {"id": "x_int", "endpoint": "post_touchdown_ok", "condition": "c1",
              "weights": {"a": 1, "b": -1, "c": -1, "d": 1}},
    "x_pitch": {"id": "x_pitch", "endpoint": "takeoff_pitch_rad", "condition": "c1",
                "arm_a": "a", "arm_b": "b"},
    "x_decel": {"id": "x_decel", "endpoint": "peak_decel_cfc10_g", "condition": "c1",
                "arm_a": "a", "arm_b": "b"},
}


def effect(cid, value=None, low=None, high=None, unit="deg", **extra):
    return pv.PaperEffect(cid, value, low, high, unit, "the paper, Sec. X", "q", **extra)


def rate(arm, k, n, contrasts, condition="c1"):
    return pv.PaperRate(condition, arm, k, n, contrasts, "the paper, Sec. X", "q")


def test_checker_finds_bad_effects():
    bad = {
        "x_pitch": effect("x_pitch", 2.0, unit="deg/s"),              # unit of a rate
        "nope": effect("nope", 1.0),                                  # no such contrast
        "x_ok": effect("x_ok", 1.5, unit="difference of proportions"),  # beyond ±1
        "x_decel": effect("x_decel", low=-4.8, high=4.8, unit=pv.RELATIVE_PERCENT),
    }
    problems = effect_problems(bad, FAKE, relative={})
    assert any("unit 'deg/s'" in p for p in problems)
    assert any("no contrast nope" in p for p in problems)
    assert any("outside ±1.0" in p for p in problems)
    assert any("EFFECTS[x_decel]: unit" in p for p in problems)   # relative not declared
    assert not effect_problems({"x_decel": bad["x_decel"]}, FAKE,
                               relative={"x_decel": {"peak_decel_cfc10_g"}})
    ranges = {"x_pitch": effect("x_pitch", 5.0, 2.0, 3.0, ci_low=4.0, ci_high=4.5)}
    problems = effect_problems(ranges, FAKE, relative={})
    assert any("outside [2.0, 3.0]" in p for p in problems)
    assert any("outside [4.0, 4.5]" in p for p in problems)
    assert any("low 3.0 > high 1.0" in p for p in effect_problems(
        {"x_pitch": effect("x_pitch", low=3.0, high=1.0)}, FAKE, relative={}))
    assert any("neither" in p for p in effect_problems(
        {"x_pitch": effect("x_pitch")}, FAKE, relative={}))


def test_checker_finds_bad_rates():
    bad = (
        rate("a", 25, 24, (("x_ok", "arm_a"),)),       # k > n
        rate("b", 0, 24, (("x_ok", "arm_a"),)),        # b is arm_b, not arm_a
        rate("a", 1, 24, (("x_ok", "arm_a"),), condition="c2"),   # wrong condition
        rate("e", 0, 24, (("x_int", "weights"),)),     # no weight for e
        rate("a", 3, 24, (("x_pitch", "arm_a"),)),     # not a binary endpoint
    )
    problems = rate_problems(bad, FAKE)
    assert any("k/n = 25/24" in p for p in problems)
    assert any("arm_a of x_ok is a" in p for p in problems)
    assert any("at condition c1" in p for p in problems)
    assert any("no weight for arm e" in p for p in problems)
    assert any("non-binary endpoint" in p for p in problems)
    assert any("second count" in p for p in problems)


def test_checker_finds_effects_disagreeing_with_counts():
    rates = (rate("a", 24, 24, (("x_ok", "arm_a"), ("x_int", "weights"))),
             rate("b", 0, 24, (("x_ok", "arm_b"), ("x_int", "weights"))),
             rate("c", 14, 24, (("x_int", "weights"),)),
             rate("d", 0, 24, (("x_int", "weights"),)))
    unit = "difference of proportions"
    good = {"x_ok": effect("x_ok", 1.0, unit=unit), "x_int": effect("x_int", 0.417, unit=unit)}
    assert not derived_problems(good, rates, FAKE)
    wrong = {"x_ok": effect("x_ok", 0.958, unit=unit), "x_int": effect("x_int", 0.5, unit=unit)}
    problems = derived_problems(wrong, rates, FAKE)
    assert len(problems) == 2
    assert derived_problems({}, rates, FAKE) == [
        "x_int: counts give +0.4167 but EFFECTS has no value",
        "x_ok: counts give +1.0000 but EFFECTS has no value"]


def test_checker_finds_bad_series():
    s = pv.PaperSeries("Fig. 9", "q", "speed", "m/s", (2.0, 1.0), (1.0,), "deg/s",
                       ("x_pitch", "nope"), "the paper, Sec. X", "q")
    problems = series_problems((s,), {"x_pitch": effect("x_pitch", 3.0)}, FAKE)
    assert any("differ in length" in p for p in problems)
    assert any("not in order" in p for p in problems)
    assert any("unit deg/s" in p for p in problems)
    assert any("EFFECTS[x_pitch] is 3.0" in p for p in problems)
