# CI: a descriptive contrast on the selector study (S = 2 cannot reach alpha).
family: ci_selector
description: descriptive only; the effects stage runs on a selector study
study: ci_selector
contrasts:
  - id: ci_ok_dart_s_vs_dart
    status: descriptive
    condition: a20_r1_v8
    arm_a: dart_s
    arm_b: dart
    endpoint: post_touchdown_ok
    alternative: two-sided
    gates: descriptive
