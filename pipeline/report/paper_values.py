"""The paper's stated numbers, as typed reference data for the report's figures.

Each record is a number the paper states in its text, Table I or a figure caption, or one
computed by unambiguous arithmetic from stated numbers (e.g. 24/24 versus 0/24 is a
difference of proportions of +1.00); such a record names its arithmetic in
``derivation``. Nothing here is read off a plot: where the paper states no number for a
contrast (e.g. the Fig. 3 points other than 30°), there is no record. Where the paper gives
a range over several conditions (e.g. "+2.2…+3.4° over five ramp angles"), each contrast of
those conditions carries the range (``low``, ``high``) and no point ``value``.

These values are for drawing the paper's number beside ours only; the claim verdicts are
made from protocol/paper.yaml and the protocol's contrasts (pipeline/report/sections/
claims.py), never from this module. Every contrast id is one of protocol/claims/*.yaml
(checked by tests/pipeline/test_paper_values.py).

Units are display units (:func:`display_unit`): degrees for ``*_rad`` endpoints, deg/s for
``*_radps``, g for ``*_g``, seconds for ``*_s``, m/s for ``*_mps``, and for binary endpoints
(success indicators) a difference of proportions in −1…1, arm A minus arm B. The one
exception is the landing-end peak deceleration, which the paper states relative to the
reference arm (``RELATIVE_PERCENT``; protocol/paper.yaml ``relative_endpoints``).

The paper's statistic is the one its sentence names (a median, a session-equal effect, a
gain); ours is the protocol's (docs/statistics.md), so the two are comparable in sign and
size, not estimator for estimator. Sources cite the paper as "the paper, Sec. V-A" etc.
"""

from dataclasses import dataclass

DEG = "deg"
DEG_PER_S = "deg/s"
G = "g"
SECONDS = "s"
M_PER_S = "m/s"
PROPORTION_DIFF = "difference of proportions"
"""Unit of an effect on a binary endpoint: k_a/n_a − k_b/n_b (or Σ w k/n), in −1…1."""
RELATIVE_PERCENT = "% of arm-B mean"
"""Unit of an effect the paper states relative to the reference arm (100 θ / ȳ_B)."""

BINARY_ENDPOINTS = frozenset({"post_touchdown_ok", "first_contact_ok",
                              "preset_done_before_fillet"})
"""The success-indicator endpoints of protocol/claims/*.yaml."""


def display_unit(endpoint: str) -> str:
    """The display unit of an effect on ``endpoint`` (see the module docstring)."""
    if endpoint in BINARY_ENDPOINTS:
        return PROPORTION_DIFF
    for suffix, unit in (("_radps", DEG_PER_S), ("_rad", DEG), ("_g", G), ("_mps", M_PER_S),
                         ("_s", SECONDS)):
        if endpoint.endswith(suffix):
            return unit
    raise ValueError(f"no display unit for endpoint {endpoint!r}")


@dataclass(frozen=True)
class PaperEffect:
    """The paper's value of one contrast of protocol/claims/*.yaml, in display units.

    Attributes
    ----------
    contrast
        The contrast id.
    value
        The point value the paper states (or its arithmetic, see ``derivation``); None
        when the paper gives only a range.
    low, high
        A range the paper states for the value, e.g. over several conditions ("+2.2…+3.4°
        over five ramp angles") or as a bound ("at most 0.6°"); None when it gives a point
        only.
    unit
        Display unit (:func:`display_unit` of the contrast's endpoint, or
        ``RELATIVE_PERCENT``).
    source
        Where in the paper: section, and table or figure.
    quote
        The sentence or table cell the number comes from (LaTeX rendered as text).
    ci_low, ci_high
        The interval the paper states around ``value`` (its bootstrap 95 % CI or cluster
        interval), when it states one; not a range of the value.
    derivation
        The arithmetic, when the value is computed from stated numbers rather than stated
        itself (e.g. "23/24 − 0/24"); None for a stated value.
    """

    contrast: str
    value: float | None
    low: float | None
    high: float | None
    unit: str
    source: str
    quote: str
    ci_low: float | None = None
    ci_high: float | None = None
    derivation: str | None = None


@dataclass(frozen=True)
class PaperRate:
    """The paper's success count k of n runs of one arm at one condition.

    Attributes
    ----------
    condition
        The protocol condition id of the arm's contrasts (e.g. ``a40_v13``).
    arm
        The protocol arm id (e.g. ``dart_s``).
    k, n
        Successes and runs.
    contrasts
        ``(contrast id, role)`` for every contrast of protocol/claims/*.yaml this count
        enters: role ``arm_a`` or ``arm_b`` of a two-arm contrast, or ``weights`` for a
        weighted contrast (the arm's weight is the contrast's).
    source, quote
        As for :class:`PaperEffect`.
    derivation
        The arithmetic, when the count is implied rather than stated (e.g. 24 additional
        successes of 24 imply 24/24 versus 0/24); None for a stated count.
    """

    condition: str
    arm: str
    k: int
    n: int
    contrasts: tuple[tuple[str, str], ...]
    source: str
    quote: str
    derivation: str | None = None

    @property
    def proportion(self) -> float:
        """k / n."""
        return self.k / self.n


@dataclass(frozen=True)
class PaperSeries:
    """A series the paper states numerically for one of its figures: y per x.

    Attributes
    ----------
    figure
        The figure (and panel), e.g. ``Fig. 4``, ``Fig. 6(a)``.
    quantity
        What y is (arm A minus arm B), e.g. "preset-minus-neutral landing pitch (median)".
    x_name, x_unit
        What x is, e.g. "entry speed", ``m/s``.
    x, y
        The stated values, in x order; y in ``y_unit`` (display units).
    contrasts
        The contrast of protocol/claims/*.yaml at each x (same length as x).
    source, quote
        As for :class:`PaperEffect`.
    """

    figure: str
    quantity: str
    x_name: str
    x_unit: str
    x: tuple[float, ...]
    y: tuple[float, ...]
    y_unit: str
    contrasts: tuple[str, ...]
    source: str
    quote: str


# --------------------------------------------------------------------------- quotes

Q_BOUNDARY = ("the session-equal effect is +1.00 with cluster interval [+1.00,+1.00] and "
              "boundary-family Holm-adjusted sign-flip p=0.0234")
Q_BOUNDARY_COUNTS = ("DART-S satisfies the post-touchdown attitude criterion in 24/24 runs at "
                     "40°/13 m/s, whereas DART satisfies it in 0/24")
Q_BREADTH = ("similarly large attitude-criterion gains at 35°/15 and 35°/16 (23/24 and 24/24 "
             "additional successes over DART)")
Q_CG_TAKEOFF = ("Across the five geometries, we observe a stable nose-up pitch bias of "
                "+2.2…+3.4° with takeoff-rate shifts of 0…+7°/s")
Q_CG_30 = ("At the plotted 30° points, this relaxation cancels the rate-free static shift "
           "(-0.8°, p=0.054), whereas the torque-bias configuration retains a +4.8° landing "
           "improvement")
Q_BIAS_TAKEOFF = "Torque bias has negligible, opposite-sign takeoff-angle authority (-0.2…-0.7°)"
Q_CUT = ("A separate matched-v0 throttle-cut counterfactual, not plotted in Fig. 3, reduces "
         "its 30°/35° landing gains from +4.8°/+7.0° to +1.6°/+2.0°")
Q_NOSE_DOWN = "the plotted 20° nose-down point shows a 6.7° landing-pitch degradation"
Q_NOSE_DOWN_OK = "companion outcome records show the pass rate falling from 1.0 to 0.067"
Q_LADDER = ("Median preset-minus-neutral landing-pitch changes are +13.20°, +2.85°, -1.35°, "
            "-3.00°, and +13.25° at 10, 11, 11.5, 12, and 13 m/s")
Q_LADDER_TAKEOFF = "Static takeoff-pitch authority remains +2.2…+3.1° throughout"
Q_LADDER_RATE = ("the release-rate contribution falls from +9.0°/s at 10 m/s to +0.5/0.0°/s "
                 "at 11.5/12 m/s and then recovers to +6.0°/s")
Q_VALLEY_GLOBAL = ("The prespecified global valley contrast is -14.93° (bootstrap 95% CI "
                   "-16.46…-13.34°, Holm-adjusted one-sided Wilcoxon p=1.86×10⁻⁹)")
Q_VALLEY_LOCAL = "the local contrast is -1.84° (95% CI -3.52…-0.13°, p=0.0303)"
Q_TIMING = ("the 0.35 s timing action satisfies the post-touchdown criterion in 23/24 runs "
            "versus 0/24 for the static preset; all session effects are positive (cluster "
            "interval [+0.833,+1.000], Holm-adjusted p=0.0156)")
Q_TIMING_015 = "The 0.15 s action also satisfies the criterion in 0/24"
Q_STROKE_TAKEOFF = ("stroke scaling | 33/50/67 mm (10/15/20%), N=30 | Δθ₀ = +2.5°/+3.3°/+4.0°; "
                    "monotonic takeoff authority")
Q_STROKE_LAND = "landing-gain stroke scaling | 33/50/67 mm (10/15/20%) | Δ_land = +2.8°/+7.4°/+8.2°"
Q_ENDS = ("takeoff vs both ends | 20° and 35° | +7.0° versus +7.4° at 20°; +8.6° versus +13.0° "
          "at 35°")
Q_ROBUST = ("platform robustness | mass ±20%; CoG-forward, N=30 | Δ_land between +6.5° and "
            "+7.5° (all p<10⁻⁴), versus +7.4° nominal")
Q_LANDING_END = ("landing-end variants | N=30 | pitch change at most 0.6°; peak-deceleration "
                 "change within ±4.8% (not an equivalence test)")
Q_LEAD = "selector timing | lead 2.0 vs 0.8 s | prepare success 28/30 vs 21/30"
Q_WASHBOARD = ("We also compare DART, selector fallback, and forced preset on the new washboard "
               "evaluation; each satisfies the attitude criterion in 24/24 runs. The "
               "prespecified selector-versus-forced contrast is therefore zero")
Q_FACTORIAL_COUNTS = ("the 35°/16 m/s factorial yields criterion-success counts of 0/24 for "
                      "neutral and DART, 14/24 for preset-only, and 24/24 for outcome-only, "
                      "budget-only, and joint DART-S")
Q_FACTORIAL = ("The session-equal factorial interaction is +0.417 with cluster interval "
               "[+0.125,+0.708], but the exact session-level test gives p=0.0625")
Q_LOADS = ("historical guarded CFC-10 medians are approximately 33 g for DART and 43 g for "
           "DART-S at this boundary condition")
Q_KICKER_PITCH = ("the nose-up preset retains +2.5…+4.5° of takeoff-pitch authority "
                  "(p<10⁻³)")
Q_KICKER_RATE = ("adverse shifts of -6.6 and -7.8°/s emerge at 16.5 and 18 m/s (sign-test "
                 "p≤0.002)")
Q_WINDOW = ("front-to-rear lift-off window 0.03–0.04 s ... stretching the window to a median "
            "0.36 s; Fig. 6(b) caption: the nose-up preset stretches the lift-off window from "
            "0.04 to 0.36 s")
Q_HELD_OUT = ("Δω_θ0 is positive at 12 and 13 m/s (+6.3 and +4.3°/s, p≤0.04), with no "
              "significant shift detected past v*")
Q_2X2 = ("the adverse shift persists on the short R=35 m arc (-10.0°/s, p=0.002), reappears "
         "on the long R=22 m arc (-6.4°/s, p=0.021)")

S_5A = "the paper, Sec. V-A, Fig. 5(a)"
S_3 = "the paper, Sec. V-B, Fig. 3"
S_CUT = "the paper, Sec. V-B (torque bias; not plotted in Fig. 3)"
S_4 = "the paper, Sec. V-C, Fig. 4"
S_TIMING = "the paper, Sec. V-C (timing intervention at 11.5 m/s)"
S_TABLE = "the paper, Table I"
S_5B = "the paper, Sec. V-D, Fig. 5(b)"
S_LOADS = "the paper, Sec. V-D"
S_6A = "the paper, Sec. V-D, Fig. 6(a)"
S_6B = "the paper, Sec. V-D, Fig. 6(b)"
S_WASHBOARD = "the paper, Sec. V-C (washboard)"

ANGLES = ("a20", "a25", "a30", "a35", "a40")
"""The five ramp angles of Fig. 3 (condition suffixes of cross_geometry_13)."""
LADDER_SPEEDS = ("v10", "v11", "v11_5", "v12", "v13")
"""The five speeds of the 35° tabletop ladder of Fig. 4 (speed_ladder_35)."""
KICKER_R35_SPEEDS = ("v13", "v15", "v16_5", "v18", "v19_5")
"""The five speeds of the R = 35 m kicker ladder of Fig. 6(a) (kicker_r35_ladder)."""


def _point(contrast: str, value: float, unit: str, source: str, quote: str,
           **extra) -> PaperEffect:
    return PaperEffect(contrast, value, None, None, unit, source, quote, **extra)


def _range(contrast: str, low: float, high: float, unit: str, source: str, quote: str,
           **extra) -> PaperEffect:
    return PaperEffect(contrast, None, low, high, unit, source, quote, **extra)


# --------------------------------------------------------------------------- effects

_EFFECT_RECORDS: tuple[PaperEffect, ...] = (
    # Sec. V-A, Fig. 5(a): boundary confirmation (both boundary studies run 40°/13 m/s)
    *(_point(cid, 1.00, PROPORTION_DIFF, S_5A, Q_BOUNDARY, ci_low=1.00, ci_high=1.00)
      for cid in ("bd_ok_dart_s_vs_dart_a40_v13", "b4_ok_dart_s_vs_dart_a40_v13")),
    _point("bd_ok_dart_s_vs_dart_a35_v15", 23 / 24, PROPORTION_DIFF, S_5A, Q_BREADTH,
           derivation="23 additional successes of 24 runs: 23/24"),
    _point("bd_ok_dart_s_vs_dart_a35_v16", 24 / 24, PROPORTION_DIFF, S_5A, Q_BREADTH,
           derivation="24 additional successes of 24 runs: 24/24"),
    # Sec. V-B, Fig. 3: five ramp angles at 13 m/s (first_contact_35_13 is its 35° point)
    *(_range(f"cg_takeoff_pitch_preset_vs_natural_{a}", 2.2, 3.4, DEG, S_3, Q_CG_TAKEOFF)
      for a in ANGLES),
    _range("fc_takeoff_pitch_preset_vs_natural", 2.2, 3.4, DEG, S_3 + " (35° point)",
           Q_CG_TAKEOFF),
    *(_range(f"cg_takeoff_rate_preset_vs_natural_{a}", 0.0, 7.0, DEG_PER_S, S_3, Q_CG_TAKEOFF)
      for a in ANGLES),
    _range("fc_takeoff_rate_preset_vs_natural", 0.0, 7.0, DEG_PER_S, S_3 + " (35° point)",
           Q_CG_TAKEOFF),
    _point("cg_contact_pitch_preset_vs_natural_a30", -0.8, DEG, S_3, Q_CG_30),
    _point("cg_contact_pitch_bias_vs_natural_a30", 4.8, DEG, S_3, Q_CG_30),
    _point("cg_contact_pitch_bias_vs_natural_a35", 7.0, DEG, S_CUT, Q_CUT),
    *(_range(f"cg_takeoff_pitch_bias_vs_natural_{a}", -0.7, -0.2, DEG, S_3, Q_BIAS_TAKEOFF)
      for a in ANGLES),
    # Sec. V-B: matched-v0 throttle-cut counterfactual of the torque bias
    _point("cut_contact_pitch_bias_vs_natural_a30", 4.8, DEG, S_CUT, Q_CUT),
    _point("cut_contact_pitch_bias_vs_natural_cut_a30", 1.6, DEG, S_CUT, Q_CUT),
    _point("cut_contact_pitch_cut_interaction_a30", -3.2, DEG, S_CUT, Q_CUT,
           derivation="gain with the cut minus gain without it: +1.6 − (+4.8)"),
    _point("cut_contact_pitch_bias_vs_natural_a35", 7.0, DEG, S_CUT, Q_CUT),
    _point("cut_contact_pitch_bias_vs_natural_cut_a35", 2.0, DEG, S_CUT, Q_CUT),
    _point("cut_contact_pitch_cut_interaction_a35", -5.0, DEG, S_CUT, Q_CUT,
           derivation="gain with the cut minus gain without it: +2.0 − (+7.0)"),
    # Sec. V-B: nose-down mirror at 20°/13 m/s
    _point("nd_contact_pitch_nose_down_vs_natural", -6.7, DEG, S_3 + " (20° nose-down point)",
           Q_NOSE_DOWN, derivation="a 6.7° degradation of the action-minus-neutral landing "
           "pitch Fig. 3 plots (gains positive): −6.7"),
    _point("nd_ok_nose_down_vs_natural", 0.067 - 1.0, PROPORTION_DIFF,
           "the paper, Sec. V-B (nose-down mirror)", Q_NOSE_DOWN_OK,
           derivation="first-contact pass rate of the mirror minus that of neutral: "
           "0.067 − 1.0 (run counts not stated)"),
    # Sec. V-C, Fig. 4: 35° tabletop speed ladder
    *(_point(f"sl_contact_pitch_preset_vs_natural_{v}", m, DEG, S_4, Q_LADDER)
      for v, m in zip(LADDER_SPEEDS, (13.20, 2.85, -1.35, -3.00, 13.25), strict=True)),
    *(_range(f"sl_takeoff_pitch_preset_vs_natural_{v}", 2.2, 3.1, DEG, S_4, Q_LADDER_TAKEOFF)
      for v in LADDER_SPEEDS),
    *(_point(f"sl_takeoff_rate_preset_vs_natural_{v}", r, DEG_PER_S, S_4, Q_LADDER_RATE)
      for v, r in (("v10", 9.0), ("v11_5", 0.5), ("v12", 0.0), ("v13", 6.0))),
    _point("sl_valley_global", -14.93, DEG, S_4, Q_VALLEY_GLOBAL, ci_low=-16.46,
           ci_high=-13.34),
    _point("sl_valley_local", -1.84, DEG, S_4, Q_VALLEY_LOCAL, ci_low=-3.52, ci_high=-0.13),
    # Sec. V-C: timing intervention at 11.5 m/s (post-touchdown)
    _point("tm_ok_t035_vs_static", 23 / 24 - 0 / 24, PROPORTION_DIFF, S_TIMING, Q_TIMING,
           ci_low=0.833, ci_high=1.000, derivation="23/24 − 0/24"),
    _point("tm_ok_t015_vs_static", 0 / 24 - 0 / 24, PROPORTION_DIFF, S_TIMING, Q_TIMING_015,
           derivation="0/24 − 0/24 (the static preset's 0/24 of the same comparison)"),
    # Table I: stroke scaling 10/15/20 % (15 % is the nominal preset of ends_20_13)
    _point("st10_takeoff_pitch_preset_vs_natural", 2.5, DEG, S_TABLE + " (stroke scaling)",
           Q_STROKE_TAKEOFF),
    _point("en20_takeoff_pitch_both_vs_natural", 3.3, DEG,
           S_TABLE + " (stroke scaling, 15 %)", Q_STROKE_TAKEOFF),
    _point("st20_takeoff_pitch_preset_vs_natural", 4.0, DEG, S_TABLE + " (stroke scaling)",
           Q_STROKE_TAKEOFF),
    _point("st10_contact_pitch_preset_vs_natural", 2.8, DEG,
           S_TABLE + " (landing-gain stroke scaling)", Q_STROKE_LAND),
    _point("en20_contact_pitch_both_vs_natural", 7.4, DEG,
           S_TABLE + " (landing-gain stroke scaling, 15 %; takeoff vs both ends, 20°)",
           Q_STROKE_LAND),
    _point("st20_contact_pitch_preset_vs_natural", 8.2, DEG,
           S_TABLE + " (landing-gain stroke scaling)", Q_STROKE_LAND),
    _point("sm_takeoff_pitch_r15_vs_r10", 0.8, DEG, S_TABLE + " (stroke scaling)",
           Q_STROKE_TAKEOFF, derivation="+3.3 − (+2.5)"),
    _point("sm_takeoff_pitch_r20_vs_r15", 0.7, DEG, S_TABLE + " (stroke scaling)",
           Q_STROKE_TAKEOFF, derivation="+4.0 − (+3.3)"),
    _point("sm_contact_pitch_r15_vs_r10", 4.6, DEG, S_TABLE + " (landing-gain stroke scaling)",
           Q_STROKE_LAND, derivation="+7.4 − (+2.8)"),
    _point("sm_contact_pitch_r20_vs_r15", 0.8, DEG, S_TABLE + " (landing-gain stroke scaling)",
           Q_STROKE_LAND, derivation="+8.2 − (+7.4)"),
    # Table I: takeoff only versus both ends
    _point("en20_contact_pitch_takeoff_vs_natural", 7.0, DEG,
           S_TABLE + " (takeoff vs both ends)", Q_ENDS),
    _point("en20_contact_pitch_both_vs_takeoff", 0.4, DEG, S_TABLE + " (takeoff vs both ends)",
           Q_ENDS, derivation="both ends minus takeoff only: +7.4 − (+7.0)"),
    _point("en35_contact_pitch_takeoff_vs_natural", 8.6, DEG,
           S_TABLE + " (takeoff vs both ends)", Q_ENDS),
    _point("en35_contact_pitch_both_vs_natural", 13.0, DEG,
           S_TABLE + " (takeoff vs both ends)", Q_ENDS),
    _point("en35_contact_pitch_both_vs_takeoff", 4.4, DEG, S_TABLE + " (takeoff vs both ends)",
           Q_ENDS, derivation="both ends minus takeoff only: +13.0 − (+8.6)"),
    # Table I: platform robustness (mass ±20 %, CoG forward) against the +7.4° nominal
    *(_range(f"rb_{v}_contact_pitch_preset_vs_natural", 6.5, 7.5, DEG,
             S_TABLE + " (platform robustness)", Q_ROBUST)
      for v in ("mass_lo", "mass_hi", "cog_fwd")),
    *(_range(f"rn_contact_pitch_{v}_vs_nominal", -0.9, 0.1, DEG,
             S_TABLE + " (platform robustness)", Q_ROBUST,
             derivation="variant gain in +6.5…+7.5 minus the +7.4 nominal: −0.9…+0.1")
      for v in ("mass_lo", "mass_hi", "cog_fwd")),
    # Table I: landing-end variants against the takeoff-only preset
    *(_range(f"le_contact_pitch_{v}_vs_takeoff", -0.6, 0.6, DEG,
             S_TABLE + " (landing-end variants)", Q_LANDING_END,
             derivation="'at most 0.6°' in magnitude: −0.6…+0.6")
      for v in ("lift", "drop", "nose_down")),
    *(_range(f"le_peak_decel_{v}_vs_takeoff", -4.8, 4.8, RELATIVE_PERCENT,
             S_TABLE + " (landing-end variants)", Q_LANDING_END)
      for v in ("lift", "drop", "nose_down")),
    # Table I: selector timing (prepare success = preset finished before the fillet)
    _point("ld_prepared_lead_2_0_vs_0_8", 28 / 30 - 21 / 30, PROPORTION_DIFF,
           S_TABLE + " (selector timing)", Q_LEAD, derivation="28/30 − 21/30"),
    # Sec. V-C: washboard, post-touchdown
    _point("wb_ok_dart_s_vs_forced", 0.0, PROPORTION_DIFF, S_WASHBOARD, Q_WASHBOARD),
    _point("wb_ok_dart_s_vs_dart", 24 / 24 - 24 / 24, PROPORTION_DIFF, S_WASHBOARD,
           Q_WASHBOARD, derivation="24/24 − 24/24"),
    _point("wb_ok_forced_vs_dart", 24 / 24 - 24 / 24, PROPORTION_DIFF, S_WASHBOARD,
           Q_WASHBOARD, derivation="24/24 − 24/24"),
    # Sec. V-D, Fig. 5(b): 35°/16 m/s factorial, post-touchdown
    _point("fx_ok_interaction", 0.417, PROPORTION_DIFF, S_5B, Q_FACTORIAL, ci_low=0.125,
           ci_high=0.708),
    _point("fx_ok_preset_vs_neutral", 14 / 24 - 0 / 24, PROPORTION_DIFF, S_5B,
           Q_FACTORIAL_COUNTS, derivation="14/24 − 0/24"),
    _point("fx_ok_dart_vs_neutral", 0 / 24 - 0 / 24, PROPORTION_DIFF, S_5B,
           Q_FACTORIAL_COUNTS, derivation="0/24 − 0/24"),
    *(_point(f"fx_ok_{a}_vs_dart", 24 / 24 - 0 / 24, PROPORTION_DIFF, S_5B,
             Q_FACTORIAL_COUNTS, derivation="24/24 − 0/24")
      for a in ("joint", "outcome_only", "budget_only")),
    _point("fx_ok_joint_vs_preset", 24 / 24 - 14 / 24, PROPORTION_DIFF, S_5B,
           Q_FACTORIAL_COUNTS, derivation="24/24 − 14/24"),
    # Sec. V-D: historical guarded landing loads at 40°/13 m/s
    _point("ll_peak_decel_dart_s_vs_dart_a40_v13", 10.0, G, S_LOADS, Q_LOADS,
           derivation="difference of the two approximate historical medians: 43 − 33 g"),
    # Sec. V-D, Fig. 6(a): R = 35 m kicker ladder
    *(_range(f"kr35_takeoff_pitch_preset_vs_natural_{v}", 2.5, 4.5, DEG,
             S_6A + " (over the R = 35 m ladder; not stated per speed)", Q_KICKER_PITCH)
      for v in KICKER_R35_SPEEDS),
    _point("kr35_takeoff_rate_preset_vs_natural_v16_5", -6.6, DEG_PER_S, S_6A, Q_KICKER_RATE),
    _point("kr35_takeoff_rate_preset_vs_natural_v18", -7.8, DEG_PER_S, S_6A, Q_KICKER_RATE),
    # Sec. V-D, Fig. 6(b): lift-off window at 18 m/s, R = 35 m
    PaperEffect("kr35_liftoff_window_preset_vs_natural_v18", 0.32, 0.32, 0.33, SECONDS, S_6B,
                Q_WINDOW, derivation="preset median minus neutral window: 0.36 − 0.04 "
                "(caption); 0.36 − (0.03…0.04) (text)"),
    # Sec. V-D, Fig. 6(a): held-out R = 22 m ladder
    _point("kr22_takeoff_rate_preset_vs_natural_v12", 6.3, DEG_PER_S, S_6A, Q_HELD_OUT),
    _point("kr22_takeoff_rate_preset_vs_natural_v13", 4.3, DEG_PER_S, S_6A, Q_HELD_OUT),
    # Sec. V-D: 2 x 2 radius x arc at n ≈ 0 (short arc 3.05 m, long arc 4.89 m)
    _point("k22_takeoff_rate_preset_vs_natural_r35_arc305", -10.0, DEG_PER_S,
           "the paper, Sec. V-D (2×2 radius by arc length)", Q_2X2),
    _point("k22_takeoff_rate_preset_vs_natural_r22_arc489", -6.4, DEG_PER_S,
           "the paper, Sec. V-D (2×2 radius by arc length)", Q_2X2),
)


def _by_contrast(records: tuple[PaperEffect, ...]) -> dict[str, PaperEffect]:
    out: dict[str, PaperEffect] = {}
    for record in records:
        if record.contrast in out:
            raise ValueError(f"two paper values for contrast {record.contrast!r}")
        out[record.contrast] = record
    return out


EFFECTS: dict[str, PaperEffect] = _by_contrast(_EFFECT_RECORDS)
"""The paper's value of each contrast it states one for, by contrast id."""


# --------------------------------------------------------------------------- rates

_FX = "a35_v16"

RATES: tuple[PaperRate, ...] = (
    # Sec. V-A, Fig. 5(a): 40°/13 m/s (studies boundary and boundary_40_13)
    PaperRate("a40_v13", "dart_s", 24, 24,
              (("bd_ok_dart_s_vs_dart_a40_v13", "arm_a"),
               ("b4_ok_dart_s_vs_dart_a40_v13", "arm_a")), S_5A, Q_BOUNDARY_COUNTS),
    PaperRate("a40_v13", "dart", 0, 24,
              (("bd_ok_dart_s_vs_dart_a40_v13", "arm_b"),
               ("b4_ok_dart_s_vs_dart_a40_v13", "arm_b")), S_5A, Q_BOUNDARY_COUNTS),
    # 35°/16 m/s of the boundary study: 24 additional successes of 24 force 24/24 and 0/24
    PaperRate("a35_v16", "dart_s", 24, 24, (("bd_ok_dart_s_vs_dart_a35_v16", "arm_a"),),
              S_5A, Q_BREADTH, derivation="k_a − k_b = 24 with n = 24: k_a = 24"),
    PaperRate("a35_v16", "dart", 0, 24, (("bd_ok_dart_s_vs_dart_a35_v16", "arm_b"),),
              S_5A, Q_BREADTH, derivation="k_a − k_b = 24 with n = 24: k_b = 0"),
    # Sec. V-C: timing at 11.5 m/s
    PaperRate("a35_v11_5", "timed_t035", 23, 24, (("tm_ok_t035_vs_static", "arm_a"),),
              S_TIMING, Q_TIMING),
    PaperRate("a35_v11_5", "static", 0, 24,
              (("tm_ok_t035_vs_static", "arm_b"), ("tm_ok_t015_vs_static", "arm_b")),
              S_TIMING, Q_TIMING),
    PaperRate("a35_v11_5", "timed_t015", 0, 24, (("tm_ok_t015_vs_static", "arm_a"),),
              S_TIMING, Q_TIMING_015),
    # Table I: selector timing
    PaperRate("a35_v13", "lead_2_0", 28, 30, (("ld_prepared_lead_2_0_vs_0_8", "arm_a"),),
              S_TABLE + " (selector timing)", Q_LEAD),
    PaperRate("a35_v13", "lead_0_8", 21, 30, (("ld_prepared_lead_2_0_vs_0_8", "arm_b"),),
              S_TABLE + " (selector timing)", Q_LEAD),
    # Sec. V-C: washboard
    PaperRate("wb35_v13", "dart", 24, 24,
              (("wb_ok_dart_s_vs_dart", "arm_b"), ("wb_ok_forced_vs_dart", "arm_b")),
              S_WASHBOARD, Q_WASHBOARD),
    PaperRate("wb35_v13", "dart_s", 24, 24,
              (("wb_ok_dart_s_vs_forced", "arm_a"), ("wb_ok_dart_s_vs_dart", "arm_a")),
              S_WASHBOARD, Q_WASHBOARD),
    PaperRate("wb35_v13", "forced", 24, 24,
              (("wb_ok_dart_s_vs_forced", "arm_b"), ("wb_ok_forced_vs_dart", "arm_a")),
              S_WASHBOARD, Q_WASHBOARD),
    # Sec. V-D, Fig. 5(b): 35°/16 m/s factorial
    PaperRate(_FX, "neutral", 0, 24,
              (("fx_ok_interaction", "weights"), ("fx_ok_preset_vs_neutral", "arm_b"),
               ("fx_ok_dart_vs_neutral", "arm_b")), S_5B, Q_FACTORIAL_COUNTS),
    PaperRate(_FX, "dart", 0, 24,
              (("fx_ok_interaction", "weights"), ("fx_ok_dart_vs_neutral", "arm_a"),
               ("fx_ok_joint_vs_dart", "arm_b"), ("fx_ok_outcome_only_vs_dart", "arm_b"),
               ("fx_ok_budget_only_vs_dart", "arm_b")), S_5B, Q_FACTORIAL_COUNTS),
    PaperRate(_FX, "preset", 14, 24,
              (("fx_ok_interaction", "weights"), ("fx_ok_preset_vs_neutral", "arm_a"),
               ("fx_ok_joint_vs_preset", "arm_b")), S_5B, Q_FACTORIAL_COUNTS),
    PaperRate(_FX, "outcome_only", 24, 24, (("fx_ok_outcome_only_vs_dart", "arm_a"),),
              S_5B, Q_FACTORIAL_COUNTS),
    PaperRate(_FX, "budget_only", 24, 24, (("fx_ok_budget_only_vs_dart", "arm_a"),),
              S_5B, Q_FACTORIAL_COUNTS),
    PaperRate(_FX, "joint", 24, 24,
              (("fx_ok_interaction", "weights"), ("fx_ok_joint_vs_dart", "arm_a"),
               ("fx_ok_joint_vs_preset", "arm_a")), S_5B, Q_FACTORIAL_COUNTS),
)
"""The paper's success counts per arm and condition, with the contrasts they enter."""


# --------------------------------------------------------------------------- series

SERIES: tuple[PaperSeries, ...] = (
    PaperSeries("Fig. 4", "preset-minus-neutral landing (first-contact) pitch, median",
                "entry speed", M_PER_S, (10.0, 11.0, 11.5, 12.0, 13.0),
                (13.20, 2.85, -1.35, -3.00, 13.25), DEG,
                tuple(f"sl_contact_pitch_preset_vs_natural_{v}" for v in LADDER_SPEEDS),
                S_4, Q_LADDER),
    PaperSeries("Fig. 4", "preset-minus-neutral takeoff pitch rate (release-rate "
                "contribution); 11 m/s not stated", "entry speed", M_PER_S,
                (10.0, 11.5, 12.0, 13.0), (9.0, 0.5, 0.0, 6.0), DEG_PER_S,
                tuple(f"sl_takeoff_rate_preset_vs_natural_{v}"
                      for v in ("v10", "v11_5", "v12", "v13")),
                "the paper, Sec. V-C (text on the Fig. 4 ladder)", Q_LADDER_RATE),
    PaperSeries("Fig. 6(a)", "preset-minus-neutral takeoff pitch rate, R = 35 m; 13, 15 and "
                "19.5 m/s stated only as not detected", "entry speed", M_PER_S, (16.5, 18.0),
                (-6.6, -7.8), DEG_PER_S,
                ("kr35_takeoff_rate_preset_vs_natural_v16_5",
                 "kr35_takeoff_rate_preset_vs_natural_v18"), S_6A, Q_KICKER_RATE),
    PaperSeries("Fig. 6(a)", "preset-minus-neutral takeoff pitch rate, held-out R = 22 m; "
                "past v* stated only as not significant", "entry speed", M_PER_S,
                (12.0, 13.0), (6.3, 4.3), DEG_PER_S,
                ("kr22_takeoff_rate_preset_vs_natural_v12",
                 "kr22_takeoff_rate_preset_vs_natural_v13"), S_6A, Q_HELD_OUT),
)
"""The series the paper states numerically for its Figs. 3-6 (Fig. 3 states only its 30°
points and ranges over the angles, Fig. 5 only counts: see EFFECTS and RATES)."""


def paper_effect(contrast_id: str) -> PaperEffect | None:
    """The paper's value of contrast ``contrast_id``; None if the paper states none."""
    return EFFECTS.get(contrast_id)


def paper_rates(contrast_id: str) -> dict[str, PaperRate]:
    """The paper's counts entering ``contrast_id``, by arm id (empty if none stated)."""
    return {r.arm: r for r in RATES if any(c == contrast_id for c, _ in r.contrasts)}
