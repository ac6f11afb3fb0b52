# CI: a descriptive contrast, so the effects and report stages run on the ci profile.
family: ci_static
description: descriptive only (S = 2 cannot reach alpha)
study: ci_static
contrasts:
  - id: ci_wheel_speed_nose_up_vs_neutral
    status: descriptive
    condition: flat_v0
    arm_a: nose_up
    arm_b: neutral
    endpoint: max_abs_wheel_speed_radps
    alternative: two-sided
    gates: descriptive
