# Takeoff pitch, first-contact pitch, front-to-rear lift-off window and mean takeoff wheel spin
# per speed, descriptive.
family: kicker_r22_descriptive
description: >
  held-out R = 22 m kicker ladder: takeoff pitch, landing, lift-off window, wheel spin
study: kicker_r22_ladder
contrasts:
  - {id: kr22_takeoff_pitch_preset_vs_natural_v11, status: descriptive, condition: k_v11, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: greater, gates: descriptive}
  - {id: kr22_takeoff_pitch_preset_vs_natural_v12, status: descriptive, condition: k_v12, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: greater, gates: descriptive}
  - {id: kr22_takeoff_pitch_preset_vs_natural_v13, status: descriptive, condition: k_v13, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: greater, gates: descriptive}
  - {id: kr22_takeoff_pitch_preset_vs_natural_v14_2, status: descriptive, condition: k_v14_2, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: greater, gates: descriptive}
  - {id: kr22_takeoff_pitch_preset_vs_natural_v15_5, status: descriptive, condition: k_v15_5, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: greater, gates: descriptive}
  - {id: kr22_contact_pitch_preset_vs_natural_v11, status: descriptive, condition: k_v11, arm_a: preset, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: kr22_contact_pitch_preset_vs_natural_v12, status: descriptive, condition: k_v12, arm_a: preset, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: kr22_contact_pitch_preset_vs_natural_v13, status: descriptive, condition: k_v13, arm_a: preset, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: kr22_contact_pitch_preset_vs_natural_v14_2, status: descriptive, condition: k_v14_2, arm_a: preset, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: kr22_contact_pitch_preset_vs_natural_v15_5, status: descriptive, condition: k_v15_5, arm_a: preset, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: kr22_liftoff_window_preset_vs_natural_v11, status: descriptive, condition: k_v11, arm_a: preset, arm_b: natural,
     endpoint: liftoff_window_s, alternative: two-sided, gates: descriptive}
  - {id: kr22_liftoff_window_preset_vs_natural_v12, status: descriptive, condition: k_v12, arm_a: preset, arm_b: natural,
     endpoint: liftoff_window_s, alternative: two-sided, gates: descriptive}
  - {id: kr22_liftoff_window_preset_vs_natural_v13, status: descriptive, condition: k_v13, arm_a: preset, arm_b: natural,
     endpoint: liftoff_window_s, alternative: two-sided, gates: descriptive}
  - {id: kr22_liftoff_window_preset_vs_natural_v14_2, status: descriptive, condition: k_v14_2, arm_a: preset, arm_b: natural,
     endpoint: liftoff_window_s, alternative: two-sided, gates: descriptive}
  - {id: kr22_liftoff_window_preset_vs_natural_v15_5, status: descriptive, condition: k_v15_5, arm_a: preset, arm_b: natural,
     endpoint: liftoff_window_s, alternative: two-sided, gates: descriptive}
  - {id: kr22_wheel_spin_preset_vs_natural_v11, status: descriptive, condition: k_v11, arm_a: preset, arm_b: natural,
     endpoint: takeoff_wheel_speed_mean_radps, alternative: two-sided, gates: descriptive}
  - {id: kr22_wheel_spin_preset_vs_natural_v12, status: descriptive, condition: k_v12, arm_a: preset, arm_b: natural,
     endpoint: takeoff_wheel_speed_mean_radps, alternative: two-sided, gates: descriptive}
  - {id: kr22_wheel_spin_preset_vs_natural_v13, status: descriptive, condition: k_v13, arm_a: preset, arm_b: natural,
     endpoint: takeoff_wheel_speed_mean_radps, alternative: two-sided, gates: descriptive}
  - {id: kr22_wheel_spin_preset_vs_natural_v14_2, status: descriptive, condition: k_v14_2, arm_a: preset, arm_b: natural,
     endpoint: takeoff_wheel_speed_mean_radps, alternative: two-sided, gates: descriptive}
  - {id: kr22_wheel_spin_preset_vs_natural_v15_5, status: descriptive, condition: k_v15_5, arm_a: preset, arm_b: natural,
     endpoint: takeoff_wheel_speed_mean_radps, alternative: two-sided, gates: descriptive}
