# Lift-off window and mean takeoff wheel spin per cell (the compensating spin channel: up to
# +95 rad/s on the tight lip), descriptive.
family: kicker_2x2_descriptive
description: >
  radius x arc cells: lift-off window and wheel spin
study: kicker_2x2
contrasts:
  - {id: k22_liftoff_window_preset_vs_natural_r35_arc305, status: descriptive, condition: r35_arc305, arm_a: preset, arm_b: natural,
     endpoint: liftoff_window_s, alternative: two-sided, gates: descriptive}
  - {id: k22_liftoff_window_preset_vs_natural_r35_arc489, status: descriptive, condition: r35_arc489, arm_a: preset, arm_b: natural,
     endpoint: liftoff_window_s, alternative: two-sided, gates: descriptive}
  - {id: k22_liftoff_window_preset_vs_natural_r22_arc305, status: descriptive, condition: r22_arc305, arm_a: preset, arm_b: natural,
     endpoint: liftoff_window_s, alternative: two-sided, gates: descriptive}
  - {id: k22_liftoff_window_preset_vs_natural_r22_arc489, status: descriptive, condition: r22_arc489, arm_a: preset, arm_b: natural,
     endpoint: liftoff_window_s, alternative: two-sided, gates: descriptive}
  - {id: k22_wheel_spin_preset_vs_natural_r35_arc305, status: descriptive, condition: r35_arc305, arm_a: preset, arm_b: natural,
     endpoint: takeoff_wheel_speed_mean_radps, alternative: two-sided, gates: descriptive}
  - {id: k22_wheel_spin_preset_vs_natural_r35_arc489, status: descriptive, condition: r35_arc489, arm_a: preset, arm_b: natural,
     endpoint: takeoff_wheel_speed_mean_radps, alternative: two-sided, gates: descriptive}
  - {id: k22_wheel_spin_preset_vs_natural_r22_arc305, status: descriptive, condition: r22_arc305, arm_a: preset, arm_b: natural,
     endpoint: takeoff_wheel_speed_mean_radps, alternative: two-sided, gates: descriptive}
  - {id: k22_wheel_spin_preset_vs_natural_r22_arc489, status: descriptive, condition: r22_arc489, arm_a: preset, arm_b: natural,
     endpoint: takeoff_wheel_speed_mean_radps, alternative: two-sided, gates: descriptive}
