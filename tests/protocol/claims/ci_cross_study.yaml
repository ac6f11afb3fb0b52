# CI: one cross-study contrast (docs/interfaces.md, contrast spec: cross-study), so
# the workflow tests build a cross-study effects table from two run tables and the report
# lists its row. ci_ladder's 8 m/s condition and ci_jump's only condition are the same
# ramp, speed and arms, run in different studies with their own sessions: the contrast is
# the difference of the preset's takeoff-pitch gain between the two studies (zero in
# expectation). Descriptive: 2 session tuples cannot reach alpha.
family: ci_cross_study
description: the preset's takeoff-pitch gain in ci_ladder at 8 m/s minus that in ci_jump
studies: [ci_ladder, ci_jump]
contrasts:
  - id: ci_x_takeoff_pitch_ladder_vs_jump
    status: descriptive
    terms:
      - {study: ci_ladder, condition: a20_r1_v8, arm_a: preset, arm_b: natural, weight: 1}
      - {study: ci_jump, condition: a20_r1_v8, arm_a: preset, arm_b: natural, weight: -1}
    endpoint: takeoff_pitch_rad
    alternative: two-sided
    gates: descriptive
