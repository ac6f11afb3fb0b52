# 0.35 s timing versus static preset, post-touchdown success (two-sided, confirmatory); 0.15 s
# versus static, descriptive (the paper's failed its speed-match gate); the 0.35 s contrast
# again at the located valley speed, confirmatory, in the same family (Holm over three).
family: timing_11_5
description: >
  the 0.35 s timed preset beats the static preset at 11.5 m/s (post touchdown)
study: timing_11_5
contrasts:
  - {id: tm_ok_t035_vs_static, status: confirmatory, condition: a35_v11_5, arm_a: timed_t035, arm_b: static,
     endpoint: post_touchdown_ok, alternative: two-sided, gates: confirmatory}
  - {id: tm_ok_t015_vs_static, status: descriptive, condition: a35_v11_5, arm_a: timed_t015, arm_b: static,
     endpoint: post_touchdown_ok, alternative: two-sided, gates: descriptive}
  - {id: tm_ok_t035_vs_static_located, status: confirmatory, condition: located, arm_a: timed_t035,
     arm_b: static, endpoint: post_touchdown_ok, alternative: two-sided, gates: confirmatory}
