# DART-S versus DART at the held-out conditions, post-touchdown, descriptive.
family: held_out_interpolation
description: >
  DART-S versus DART at held-out interpolation conditions
study: held_out_interpolation
contrasts:
  - {id: ho_ok_dart_s_vs_dart_a35_v10_5, status: descriptive, condition: a35_v10_5, arm_a: dart_s, arm_b: dart,
     endpoint: post_touchdown_ok, alternative: two-sided, gates: descriptive}
  - {id: ho_ok_dart_s_vs_dart_a35_v14, status: descriptive, condition: a35_v14, arm_a: dart_s, arm_b: dart,
     endpoint: post_touchdown_ok, alternative: two-sided, gates: descriptive}
