# Unguarded minus guarded peak wheel speed (one-sided) and post-touchdown success (two-sided),
# descriptive (the paper's are historical).
family: guard_ablation
description: >
  what the 200 rad/s spin guard changes
study: guard_ablation_40_13
contrasts:
  - {id: ga_max_wheel_dart_unguarded_vs_dart, status: descriptive, condition: a40_v13, arm_a: dart_unguarded, arm_b: dart,
     endpoint: max_abs_wheel_speed_radps, alternative: greater, gates: audit}
  - {id: ga_max_wheel_preset_unguarded_vs_guarded, status: descriptive, condition: a40_v13, arm_a: preset_dart_unguarded, arm_b: preset_dart,
     endpoint: max_abs_wheel_speed_radps, alternative: greater, gates: audit}
  - {id: ga_ok_dart_unguarded_vs_dart, status: descriptive, condition: a40_v13, arm_a: dart_unguarded, arm_b: dart,
     endpoint: post_touchdown_ok, alternative: two-sided, gates: audit}
  - {id: ga_ok_preset_unguarded_vs_guarded, status: descriptive, condition: a40_v13, arm_a: preset_dart_unguarded, arm_b: preset_dart,
     endpoint: post_touchdown_ok, alternative: two-sided, gates: audit}
