# CI: one family over the fixed and the located conditions, so Holm covers all three
# (descriptive: S = 2 cannot reach alpha).
family: ci_stage2
description: static preset + DART versus DART at the fixed and the located conditions
study: ci_stage2
contrasts:
  - {id: ci_s2_ok_a20_r1_v8, status: descriptive, condition: a20_r1_v8, arm_a: static_dart,
     arm_b: dart, endpoint: post_touchdown_ok, alternative: two-sided, gates: descriptive}
  - {id: ci_s2_ok_located_gap, status: descriptive, condition: located_gap, arm_a: static_dart,
     arm_b: dart, endpoint: post_touchdown_ok, alternative: two-sided, gates: descriptive}
  - {id: ci_s2_ok_located_valley, status: descriptive, condition: located_valley,
     arm_a: static_dart, arm_b: dart, endpoint: post_touchdown_ok, alternative: two-sided,
     gates: descriptive}
