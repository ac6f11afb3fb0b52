# Two-arm rows of the factorial, post-touchdown success, two-sided, descriptive.
family: factorial_35_16
description: >
  factorial cells at 35 deg / 16 m/s (the interaction is not expressible yet)
study: factorial_35_16
contrasts:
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
