# Platform robustness versus nominal (paper Sec. V-C, Table I: under mass +-20 % and a
# forward CoG shift delta_land stays +6.5 ... +7.5 deg "versus +7.4 deg nominal", N = 30).
# Each variant is its own study (robust_{mass_lo,mass_hi,cog_fwd}_20_13); the nominal is
# ends_20_13 (arms natural / preset_both), all 20 deg tabletop, 13 m/s, 10 x 3. Per
# variant: (variant first-contact gain) - (nominal first-contact gain), a cross-study
# contrast (docs/statistics.md, contrasts across conditions and studies), two-sided.
# Descriptive (our call): the paper's statement is one of closeness ("stays within"), for
# which a difference test is the wrong tool (a large p is not evidence of equivalence) and
# the paper gives no equivalence margin; the rows report the differences with their
# cluster-bootstrap intervals. The persistence of each variant's gain is tested by the
# confirmatory per-variant families robust_*. The three rows share the nominal term, so
# they are dependent; each row's test is exact on its own, and Holm holds under any
# dependence.
family: robust_vs_nominal
description: >
  the preset's first-contact-pitch gain under each robustness variant minus the nominal
  gain (mass -20 %, mass +20 %, COM 0.10 m forward)
studies: [robust_mass_lo_20_13, robust_mass_hi_20_13, robust_cog_fwd_20_13, ends_20_13]
contrasts:
  - id: rn_contact_pitch_mass_lo_vs_nominal
    status: descriptive
    terms:
      - {study: robust_mass_lo_20_13, condition: a20_v13, arm_a: preset, arm_b: natural, weight: 1}
      - {study: ends_20_13, condition: a20_v13, arm_a: preset_both, arm_b: natural, weight: -1}
    endpoint: first_contact_pitch_rad
    alternative: two-sided
    gates: descriptive
  - id: rn_contact_pitch_mass_hi_vs_nominal
    status: descriptive
    terms:
      - {study: robust_mass_hi_20_13, condition: a20_v13, arm_a: preset, arm_b: natural, weight: 1}
      - {study: ends_20_13, condition: a20_v13, arm_a: preset_both, arm_b: natural, weight: -1}
    endpoint: first_contact_pitch_rad
    alternative: two-sided
    gates: descriptive
  - id: rn_contact_pitch_cog_fwd_vs_nominal
    status: descriptive
    terms:
      - {study: robust_cog_fwd_20_13, condition: a20_v13, arm_a: preset, arm_b: natural, weight: 1}
      - {study: ends_20_13, condition: a20_v13, arm_a: preset_both, arm_b: natural, weight: -1}
    endpoint: first_contact_pitch_rad
    alternative: two-sided
    gates: descriptive
