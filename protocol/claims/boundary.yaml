# DART-S versus DART, post-touchdown success, two-sided: 40/13 and the located condition
# confirmatory, 35/15 and 35/16 descriptive; Holm over the four rows (a located condition
# whose stage 1 found no point enters with p = 1).
family: boundary
description: >
  DART-S satisfies the post-touchdown criterion more often than DART at the boundary
study: boundary
contrasts:
  - {id: bd_ok_dart_s_vs_dart_a40_v13, status: confirmatory, condition: a40_v13, arm_a: dart_s, arm_b: dart,
     endpoint: post_touchdown_ok, alternative: two-sided, gates: confirmatory}
  - {id: bd_ok_dart_s_vs_dart_a35_v15, status: descriptive, condition: a35_v15, arm_a: dart_s, arm_b: dart,
     endpoint: post_touchdown_ok, alternative: two-sided, gates: descriptive}
  - {id: bd_ok_dart_s_vs_dart_a35_v16, status: descriptive, condition: a35_v16, arm_a: dart_s, arm_b: dart,
     endpoint: post_touchdown_ok, alternative: two-sided, gates: descriptive}
  - {id: bd_ok_dart_s_vs_dart_located, status: confirmatory, condition: located, arm_a: dart_s, arm_b: dart,
     endpoint: post_touchdown_ok, alternative: two-sided, gates: confirmatory}
