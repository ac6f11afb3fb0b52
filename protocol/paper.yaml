# Headline claims of the paper (/work/shared/paper/dart-s.tex, Sec. V, Table I, Figs. 3-6)
# and how this protocol tests them, schema workflow/schemas/paper.schema.yaml. The report
# (pipeline/report/sections/claims.py) gives each claim a verdict from the effects rows:
#   contrasts listed and present in the profile, one of them confirmatory:
#       "reproduced" if every present confirmatory contrast has claim_passes (and, with
#       expected_sign, an effect of that sign), else "not reproduced";
#   present but all descriptive, or a summary of a study in the profile: "descriptive only";
#   nothing present in the profile: "not run in this profile".
# expected_sign is the paper's sign of the effect of the listed contrasts (arm_a - arm_b,
# or the weighted sum of a weights contrast).
# Frozen with the rest of the protocol (a shared file): the mapping is preregistered.
claims:
  - id: boundary_40_13
    section: Sec. V-A, Fig. 5(a)
    claim: DART-S satisfies the post-touchdown criterion more often than DART at 40 deg / 13 m/s
    paper: 24/24 vs 0/24; session-equal effect +1.00, cluster CI [+1.00, +1.00]; Holm p = 0.0234
    contrasts: [bd_ok_dart_s_vs_dart_a40_v13, b4_ok_dart_s_vs_dart_a40_v13]
    located_contrasts: [bd_ok_dart_s_vs_dart_located, b4_ok_dart_s_vs_dart_located]
    expected_sign: 1
  - id: boundary_35_15_16
    section: Sec. V-A, Fig. 5(a)
    claim: similar post-touchdown gains of DART-S over DART at 35 deg / 15 and 16 m/s (descriptive)
    paper: 23/24 and 24/24 additional successes over DART; speed-match gates fail
    contrasts: [bd_ok_dart_s_vs_dart_a35_v15, bd_ok_dart_s_vs_dart_a35_v16]
    expected_sign: 1
  - id: guard_hard_limit
    section: Sec. V-A, Sec. V-D
    claim: the 200 rad/s guard keeps every DART-controlled trajectory within the 221.2 rad/s limit
    paper: 0 of 600 trajectories beyond 221.2 rad/s (60/240 strategy runs beyond 200 rad/s)
    contrasts: []
    summary: {kind: hard_limit_audit, airborne: [dart]}
  - id: static_ride_height
    section: Sec. V-B, Table I (static authority)
    claim: full lift and full drop move the settled ride height
    paper: +8.3 cm (full lift) and -6.3 cm (full drop)
    contrasts: []
    summary: {kind: static_authority, quantity: ride_height_change_cm,
              controllers: [static_full_lift, static_full_drop]}
  - id: static_pitch
    section: Sec. V-B, Table I (static authority)
    claim: the front-up/rear-down preset and its mirror shift the settled static pitch
    paper: +3.5 deg (nose-up preset) and -3.6 deg (nose-down mirror)
    contrasts: []
    summary: {kind: static_authority, quantity: pitch_change_deg,
              controllers: [static_nose_up, static_nose_down]}
  - id: cross_geometry_takeoff_pitch
    section: Sec. V-B, Fig. 3
    claim: the nose-up preset raises takeoff pitch at 13 m/s across ramp angles
    paper: +2.2 ... +3.4 deg over five ramp angles (takeoff-rate shift 0 ... +7 deg/s)
    contrasts:
      - fc_takeoff_pitch_preset_vs_natural
      - cg_takeoff_pitch_preset_vs_natural_a20
      - cg_takeoff_pitch_preset_vs_natural_a25
      - cg_takeoff_pitch_preset_vs_natural_a30
      - cg_takeoff_pitch_preset_vs_natural_a35
      - cg_takeoff_pitch_preset_vs_natural_a40
    expected_sign: 1
  - id: landing_gain_35_13
    section: Sec. V-C, Fig. 4; Table I (takeoff vs both ends)
    claim: the nose-up preset raises landing (first-contact) pitch on the 35 deg tabletop at 13 m/s
    paper: median +13.25 deg at 13 m/s (Fig. 4); +8.6 deg takeoff end, +13.0 deg both ends (Table I)
    contrasts:
      - fc_contact_pitch_preset_vs_natural
      - en35_contact_pitch_both_vs_natural
      - cg_contact_pitch_preset_vs_natural_a35
    expected_sign: 1
  - id: release_rate_13
    section: Sec. V-C
    claim: the preset's release-rate (takeoff pitch-rate) contribution at 35 deg / 13 m/s
    paper: +6.0 deg/s at 13 m/s (+9.0 at 10, +0.5 / 0.0 at 11.5 / 12 m/s)
    contrasts:
      - fc_takeoff_rate_preset_vs_natural
      - sl_takeoff_rate_preset_vs_natural_v13
      - cg_takeoff_rate_preset_vs_natural_a35
  - id: speed_ladder_valley
    section: Sec. V-C, Fig. 4
    claim: an 11.5-12 m/s valley in the preset's landing response on the 35 deg tabletop
    paper: global valley -14.93 deg (CI -16.46 ... -13.34), Holm Wilcoxon p = 1.86e-9; local -1.84 deg (CI -3.52 ... -0.13), p = 0.0303
    contrasts: [sl_valley_global, sl_valley_local]
    expected_sign: -1
  - id: timing_11_5
    section: Sec. V-C
    claim: the 0.35 s timing action beats the static preset at 11.5 m/s (post-touchdown)
    paper: 23/24 vs 0/24; cluster CI [+0.833, +1.000]; Holm p = 0.0156
    contrasts: [tm_ok_t035_vs_static]
    located_contrasts: [tm_ok_t035_vs_static_located]
    expected_sign: 1
  - id: stroke_scaling
    section: Sec. V-C, Table I
    claim: takeoff-pitch and landing authority grow monotonically with stroke ratio 10/15/20 %
    paper: delta theta_0 = +2.5/+3.3/+4.0 deg; delta_land = +2.8/+7.4/+8.2 deg (N = 30)
    contrasts:
      - st10_takeoff_pitch_preset_vs_natural
      - st10_contact_pitch_preset_vs_natural
      - en20_takeoff_pitch_both_vs_natural
      - en20_contact_pitch_both_vs_natural
      - st20_takeoff_pitch_preset_vs_natural
      - st20_contact_pitch_preset_vs_natural
      - sm_takeoff_pitch_r15_vs_r10
      - sm_takeoff_pitch_r20_vs_r15
      - sm_contact_pitch_r15_vs_r10
      - sm_contact_pitch_r20_vs_r15
    expected_sign: 1
  - id: platform_robustness
    section: Sec. V-C, Table I
    claim: the landing gain persists under mass +-20 % and a forward CoG shift
    paper: delta_land +6.5 ... +7.5 deg (all p < 1e-4) vs +7.4 deg nominal
    contrasts:
      - rb_mass_lo_contact_pitch_preset_vs_natural
      - rb_mass_hi_contact_pitch_preset_vs_natural
      - rb_cog_fwd_contact_pitch_preset_vs_natural
      - rn_contact_pitch_mass_lo_vs_nominal
      - rn_contact_pitch_mass_hi_vs_nominal
      - rn_contact_pitch_cog_fwd_vs_nominal
    expected_sign: 1
  - id: landing_end_variants
    section: Sec. V-C, Table I
    claim: landing-end suspension variants barely change landing pitch and load
    paper: pitch change at most 0.6 deg; peak deceleration within +-4.8 % (N = 30)
    # the variants are ours (protocol/studies/landing_end_20_13.yaml); the paper's load
    # change is a percent, so the report adds effect / reference-arm mean for that endpoint
    contrasts:
      - le_contact_pitch_lift_vs_takeoff
      - le_contact_pitch_drop_vs_takeoff
      - le_contact_pitch_nose_down_vs_takeoff
      - le_peak_decel_lift_vs_takeoff
      - le_peak_decel_drop_vs_takeoff
      - le_peak_decel_nose_down_vs_takeoff
    relative_endpoints: [peak_decel_cfc10_g]
  - id: selector_execution
    section: Sec. V-C, Table I
    claim: the selector passes through, refuses and prepares as specified
    paper: 30/30 decisions; 30/30 stopped (median margin 7.3 m); prepare 28/30 vs reference 0/115
    contrasts: []
    summary: {kind: selector_execution}
  - id: branch_fidelity
    section: Sec. V (after Table I)
    claim: the prespecified selector executes its positive interpolation, negative and uncertainty-boundary branches as specified
    paper: 48/48 positive interpolation, 24/24 negative and 24/24 uncertainty-boundary branches as specified; realized interval audit accepts 42/48 positive selected actions
    contrasts: []
    summary: {kind: branch_fidelity}
  - id: selector_lead_time
    section: Sec. V-C, Table I (selector timing)
    claim: a 2.0 s latch lead lets the preset finish before the fillet more often than 0.8 s
    paper: prepare success 28/30 (lead 2.0 s) vs 21/30 (lead 0.8 s)
    contrasts: [ld_prepared_lead_2_0_vs_0_8]
    expected_sign: 1
  - id: washboard
    section: Sec. V-C
    claim: DART, selector fallback and forced preset on the washboard run-up
    paper: 24/24 each; selector-versus-forced contrast zero
    # the paper's finding is a zero selector-versus-forced effect; the verdict rule reads a
    # confirmatory row as reproduced only when it is significant, so the confirmatory
    # wb_ok_dart_s_vs_forced (claims/washboard.yaml) is not listed: the claim shows the
    # descriptive rows, and the contrast table shows the confirmatory one
    contrasts: [wb_ok_dart_s_vs_dart, wb_ok_forced_vs_dart]
  - id: factorial_35_16
    section: Sec. V-D, Fig. 5(b)
    claim: a positive preset x airborne interaction in the 35 deg / 16 m/s factorial
    paper: 0/24 neutral and DART, 14/24 preset-only, 24/24 outcome/budget/joint; interaction +0.417, CI [+0.125, +0.708], p = 0.0625 (not significant)
    contrasts: [fx_ok_interaction]
    expected_sign: 1
  - id: kicker_reversal
    section: Sec. V-D, Fig. 6(a)
    claim: adverse takeoff pitch-rate shifts of the preset near v* on the 20 deg R = 35 m kicker
    paper: -6.6 and -7.8 deg/s at 16.5 and 18 m/s (sign test p <= 0.002); none at 13, 15, 19.5 m/s; v* = 17.96 m/s
    contrasts:
      - kr35_takeoff_rate_preset_vs_natural_v16_5
      - kr35_takeoff_rate_preset_vs_natural_v18
    expected_sign: -1
  - id: liftoff_window_18
    section: Sec. V-D, Fig. 6(b)
    claim: the nose-up preset stretches the front-to-rear lift-off window at 18 m/s (R = 35 m)
    paper: 0.03-0.04 s neutral vs median 0.36 s preset; rate penalty -9.1 deg/s
    contrasts: [kr35_liftoff_window_preset_vs_natural_v18]
    expected_sign: 1
  - id: held_out_r22
    section: Sec. V-D, Fig. 6(a)
    claim: no adverse band on the held-out R = 22 m ladder
    paper: +6.3 and +4.3 deg/s at 12 and 13 m/s (p <= 0.04); v* = 14.2 m/s
    contrasts:
      - kr22_takeoff_rate_preset_vs_natural_v12
      - kr22_takeoff_rate_preset_vs_natural_v13
    expected_sign: 1
  - id: landing_loads
    section: Sec. V-D
    claim: CFC 10 landing loads at the boundary condition (historical, guarded)
    paper: median about 33 g (DART) and 43 g (DART-S)
    contrasts: [ll_peak_decel_dart_s_vs_dart_a40_v13]
  - id: takeoff_vs_both_ends
    section: Sec. V-C, Table I (takeoff vs both ends)
    claim: holding the preset through landing adds to the takeoff-only landing gain
    paper: +7.0 deg (takeoff only) versus +7.4 deg (both ends) at 20 deg; +8.6 versus +13.0 deg at 35 deg
    contrasts:
      - en20_contact_pitch_takeoff_vs_natural
      - en35_contact_pitch_takeoff_vs_natural
      - en20_contact_pitch_both_vs_takeoff
      - en35_contact_pitch_both_vs_takeoff
    expected_sign: 1
  - id: nose_down_mirror
    section: Sec. V-B (Fig. 3, 20 deg point)
    claim: the mirrored (nose-down) command degrades landing pitch at 20 deg / 13 m/s
    paper: 6.7 deg landing-pitch degradation; first-contact pass rate 1.0 -> 0.067
    contrasts: [nd_contact_pitch_nose_down_vs_natural, nd_takeoff_pitch_nose_down_vs_natural]
    expected_sign: -1
  - id: throttle_cut_counterfactual
    section: Sec. V-B (torque bias, not plotted in Fig. 3)
    claim: a matched-v0 pre-lip throttle cut removes most of the torque-bias landing gain at 30 and 35 deg
    paper: torque-bias landing gains +4.8 / +7.0 deg (30 / 35 deg) fall to +1.6 / +2.0 deg with the cut
    contrasts:
      - cut_contact_pitch_bias_vs_natural_a30
      - cut_contact_pitch_bias_vs_natural_cut_a30
      - cut_contact_pitch_cut_interaction_a30
      - cut_contact_pitch_bias_vs_natural_a35
      - cut_contact_pitch_bias_vs_natural_cut_a35
      - cut_contact_pitch_cut_interaction_a35
  - id: timing_confirmation
    section: Sec. IV (timing calibration)
    claim: the confirmed 0.35 s schedule shifts first-contact pitch against static and natural at 11.5 m/s (N = 30)
    paper: best and worst schedules confirmed against neutral and static presets at N = 30 (no numbers given)
    contrasts: [tc_contact_pitch_t035_vs_static, tc_contact_pitch_t035_vs_natural]
  - id: guard_ablation
    section: Sec. V-D
    claim: unguarded DART trajectories cross the drivetrain limit the guarded ones respect
    paper: guarded trajectories stay below 221.2 rad/s; unguarded trials frequently cross it (historical)
    contrasts: [ga_max_wheel_dart_unguarded_vs_dart, ga_max_wheel_preset_unguarded_vs_guarded]
    expected_sign: 1
