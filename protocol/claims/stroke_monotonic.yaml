# Stroke scaling, monotonicity (paper Sec. V-C, Table I: stroke ratio 10/15/20 % raises
# the takeoff pitch, delta theta_0 = +2.5/+3.3/+4.0 deg, and the landing pitch, delta_land
# = +2.8/+7.4/+8.2 deg, "monotonically", N = 30 each). Each ratio is its own study (the
# stroke ratio is a vehicle value, overridable per study only): rho = 10 % is
# stroke_r10_20_13, 15 % is ends_20_13 (arms natural / preset_both, the nominal vehicle),
# 20 % is stroke_r20_20_13, all 20 deg tabletop, 13 m/s, 10 sessions x 3 pairs.
# Monotonic = both adjacent gain differences positive: (15 % gain) - (10 % gain) > 0 and
# (20 % gain) - (15 % gain) > 0, per endpoint; a gain is the session-equal preset-minus-
# natural effect of its study. One-sided `greater` cross-study contrasts (docs/statistics.md,
# contrasts across conditions and studies: exact Wilcoxon over the 10 session tuples, sessions of
# different studies being independent draws); smallest p 2^-10, Holm bound 4 x 2^-10 =
# 0.0039 in this family of four.
# Confirmatory (our call): the paper states monotonicity as a finding but gives point
# estimates only, no test; the claim stroke_scaling (protocol/paper.yaml) is reproduced
# only if these pass as well as the per-ratio gains. Requiring both adjacent differences
# is an intersection-union test, for which Holm over the family is conservative. The gate
# set `confirmatory` applies per term (speed match of the arms within each study) and over
# every run of the three studies (time base, complete windows, hard limit), LOSO over the
# sessions of every term.
family: stroke_monotonic
description: >
  the preset's takeoff-pitch and first-contact-pitch gains grow from stroke ratio 10 % to
  15 % to 20 % (differences of per-study gains)
studies: [stroke_r10_20_13, ends_20_13, stroke_r20_20_13]
contrasts:
  - id: sm_takeoff_pitch_r15_vs_r10
    status: confirmatory
    terms:
      - {study: ends_20_13, condition: a20_v13, arm_a: preset_both, arm_b: natural, weight: 1}
      - {study: stroke_r10_20_13, condition: a20_v13, arm_a: preset, arm_b: natural, weight: -1}
    endpoint: takeoff_pitch_rad
    alternative: greater
    gates: confirmatory
  - id: sm_takeoff_pitch_r20_vs_r15
    status: confirmatory
    terms:
      - {study: stroke_r20_20_13, condition: a20_v13, arm_a: preset, arm_b: natural, weight: 1}
      - {study: ends_20_13, condition: a20_v13, arm_a: preset_both, arm_b: natural, weight: -1}
    endpoint: takeoff_pitch_rad
    alternative: greater
    gates: confirmatory
  - id: sm_contact_pitch_r15_vs_r10
    status: confirmatory
    terms:
      - {study: ends_20_13, condition: a20_v13, arm_a: preset_both, arm_b: natural, weight: 1}
      - {study: stroke_r10_20_13, condition: a20_v13, arm_a: preset, arm_b: natural, weight: -1}
    endpoint: first_contact_pitch_rad
    alternative: greater
    gates: confirmatory
  - id: sm_contact_pitch_r20_vs_r15
    status: confirmatory
    terms:
      - {study: stroke_r20_20_13, condition: a20_v13, arm_a: preset, arm_b: natural, weight: 1}
      - {study: ends_20_13, condition: a20_v13, arm_a: preset_both, arm_b: natural, weight: -1}
    endpoint: first_contact_pitch_rad
    alternative: greater
    gates: confirmatory
