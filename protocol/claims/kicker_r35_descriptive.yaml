# Takeoff pitch, first-contact pitch, front-to-rear lift-off window and mean takeoff wheel spin
# per speed, descriptive.
family: kicker_r35_descriptive
description: >
  R = 35 m kicker ladder: takeoff pitch, landing, lift-off window, wheel spin
study: kicker_r35_ladder
contrasts:
  - {id: kr35_takeoff_pitch_preset_vs_natural_v13, status: descriptive, condition: k_v13, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: greater, gates: descriptive}
  - {id: kr35_takeoff_pitch_preset_vs_natural_v15, status: descriptive, condition: k_v15, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: greater, gates: descriptive}
  - {id: kr35_takeoff_pitch_preset_vs_natural_v16_5, status: descriptive, condition: k_v16_5, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: greater, gates: descriptive}
  - {id: kr35_takeoff_pitch_preset_vs_natural_v18, status: descriptive, condition: k_v18, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: greater, gates: descriptive}
  - {id: kr35_takeoff_pitch_preset_vs_natural_v19_5, status: descriptive, condition: k_v19_5, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: greater, gates: descriptive}
  - {id: kr35_contact_pitch_preset_vs_natural_v13, status: descriptive, condition: k_v13, arm_a: preset, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: kr35_contact_pitch_preset_vs_natural_v15, status: descriptive, condition: k_v15, arm_a: preset, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: kr35_contact_pitch_preset_vs_natural_v16_5, status: descriptive, condition: k_v16_5, arm_a: preset, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: kr35_contact_pitch_preset_vs_natural_v18, status: descriptive, condition: k_v18, arm_a: preset, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: kr35_contact_pitch_preset_vs_natural_v19_5, status: descriptive, condition: k_v19_5, arm_a: preset, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: kr35_liftoff_window_preset_vs_natural_v13, status: descriptive, condition: k_v13, arm_a: preset, arm_b: natural,
     endpoint: liftoff_window_s, alternative: two-sided, gates: descriptive}
  - {id: kr35_liftoff_window_preset_vs_natural_v15, status: descriptive, condition: k_v15, arm_a: preset, arm_b: natural,
     endpoint: liftoff_window_s, alternative: two-sided, gates: descriptive}
  - {id: kr35_liftoff_window_preset_vs_natural_v16_5, status: descriptive, condition: k_v16_5, arm_a: preset, arm_b: natural,
     endpoint: liftoff_window_s, alternative: two-sided, gates: descriptive}
  - {id: kr35_liftoff_window_preset_vs_natural_v18, status: descriptive, condition: k_v18, arm_a: preset, arm_b: natural,
     endpoint: liftoff_window_s, alternative: two-sided, gates: descriptive}
  - {id: kr35_liftoff_window_preset_vs_natural_v19_5, status: descriptive, condition: k_v19_5, arm_a: preset, arm_b: natural,
     endpoint: liftoff_window_s, alternative: two-sided, gates: descriptive}
  - {id: kr35_wheel_spin_preset_vs_natural_v13, status: descriptive, condition: k_v13, arm_a: preset, arm_b: natural,
     endpoint: takeoff_wheel_speed_mean_radps, alternative: two-sided, gates: descriptive}
  - {id: kr35_wheel_spin_preset_vs_natural_v15, status: descriptive, condition: k_v15, arm_a: preset, arm_b: natural,
     endpoint: takeoff_wheel_speed_mean_radps, alternative: two-sided, gates: descriptive}
  - {id: kr35_wheel_spin_preset_vs_natural_v16_5, status: descriptive, condition: k_v16_5, arm_a: preset, arm_b: natural,
     endpoint: takeoff_wheel_speed_mean_radps, alternative: two-sided, gates: descriptive}
  - {id: kr35_wheel_spin_preset_vs_natural_v18, status: descriptive, condition: k_v18, arm_a: preset, arm_b: natural,
     endpoint: takeoff_wheel_speed_mean_radps, alternative: two-sided, gates: descriptive}
  - {id: kr35_wheel_spin_preset_vs_natural_v19_5, status: descriptive, condition: k_v19_5, arm_a: preset, arm_b: natural,
     endpoint: takeoff_wheel_speed_mean_radps, alternative: two-sided, gates: descriptive}
