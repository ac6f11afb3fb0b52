# Selector (fallback) versus forced preset, post-touchdown, two-sided, confirmatory; each
# against DART, descriptive.
family: washboard
description: >
  DART, selector fallback and forced preset on the washboard
study: washboard_35_13
contrasts:
  - {id: wb_ok_dart_s_vs_forced, status: confirmatory, condition: wb35_v13, arm_a: dart_s, arm_b: forced,
     endpoint: post_touchdown_ok, alternative: two-sided, gates: confirmatory}
  - {id: wb_ok_dart_s_vs_dart, status: descriptive, condition: wb35_v13, arm_a: dart_s, arm_b: dart,
     endpoint: post_touchdown_ok, alternative: two-sided, gates: descriptive}
  - {id: wb_ok_forced_vs_dart, status: descriptive, condition: wb35_v13, arm_a: forced, arm_b: dart,
     endpoint: post_touchdown_ok, alternative: two-sided, gates: descriptive}
