# The 35 deg / 16 m/s factorial, post-touchdown success, two-sided. fx_ok_interaction is
# the paper's preset x airborne interaction joint - preset - dart + neutral (Sec. V-D,
# Fig. 5(b): +0.417, CI [+0.125, +0.708], p = 0.0625, not significant). Status descriptive:
# the paper states that the speed-matched boundary (40/13) and timing (11.5 m/s)
# comparisons define the confirmatory scope and that additional conditions characterize
# response breadth (Sec. VI), so only those two are confirmatory here. The
# two-arm rows are descriptive cells.
family: factorial_35_16
description: >
  preset x airborne interaction and factorial cells at 35 deg / 16 m/s
study: factorial_35_16
contrasts:
  - id: fx_ok_interaction
    status: descriptive
    condition: a35_v16
    weights: {joint: 1, preset: -1, dart: -1, neutral: 1}
    endpoint: post_touchdown_ok
    alternative: two-sided
    gates: descriptive
  - {id: fx_ok_preset_vs_neutral, status: descriptive, condition: a35_v16, arm_a: preset, arm_b: neutral,
     endpoint: post_touchdown_ok, alternative: two-sided, gates: descriptive}
  - {id: fx_ok_dart_vs_neutral, status: descriptive, condition: a35_v16, arm_a: dart, arm_b: neutral,
     endpoint: post_touchdown_ok, alternative: two-sided, gates: descriptive}
  - {id: fx_ok_joint_vs_dart, status: descriptive, condition: a35_v16, arm_a: joint, arm_b: dart,
     endpoint: post_touchdown_ok, alternative: two-sided, gates: descriptive}
  - {id: fx_ok_outcome_only_vs_dart, status: descriptive, condition: a35_v16, arm_a: outcome_only, arm_b: dart,
     endpoint: post_touchdown_ok, alternative: two-sided, gates: descriptive}
  - {id: fx_ok_budget_only_vs_dart, status: descriptive, condition: a35_v16, arm_a: budget_only, arm_b: dart,
     endpoint: post_touchdown_ok, alternative: two-sided, gates: descriptive}
  - {id: fx_ok_joint_vs_preset, status: descriptive, condition: a35_v16, arm_a: joint, arm_b: preset,
     endpoint: post_touchdown_ok, alternative: two-sided, gates: descriptive}
