# DART-S versus DART, post-touchdown success, two-sided: confirmatory at the paper's
# condition and at the located one; static preset + DART versus DART, descriptive, at both.
# Holm over the four rows (a located condition whose stage 1 found no point enters with
# p = 1).
family: boundary_40_13
description: >
  DART-S satisfies the post-touchdown criterion more often than DART at the paper's and the
  located boundary condition
study: boundary_40_13
contrasts:
  - {id: b4_ok_dart_s_vs_dart_a40_v13, status: confirmatory, condition: a40_v13, arm_a: dart_s,
     arm_b: dart, endpoint: post_touchdown_ok, alternative: two-sided, gates: confirmatory}
  - {id: b4_ok_dart_s_vs_dart_located, status: confirmatory, condition: located, arm_a: dart_s,
     arm_b: dart, endpoint: post_touchdown_ok, alternative: two-sided, gates: confirmatory}
  - {id: b4_ok_preset_vs_dart_a40_v13, status: descriptive, condition: a40_v13,
     arm_a: preset_dart, arm_b: dart, endpoint: post_touchdown_ok, alternative: two-sided,
     gates: descriptive}
  - {id: b4_ok_preset_vs_dart_located, status: descriptive, condition: located,
     arm_a: preset_dart, arm_b: dart, endpoint: post_touchdown_ok, alternative: two-sided,
     gates: descriptive}
