# Per-speed landing-pitch difference (paper medians +13.20/+2.85/-1.35/-3.00/+13.25 deg) and
# release-rate contribution (+9.0 ... +0.5/0.0 ... +6.0 deg/s): descriptive (the confirmatory
# tests are the valley contrasts, claims/speed_ladder_valley.yaml).
family: speed_ladder_landing
description: >
  per-speed landing-pitch and takeoff-rate differences on the 35 deg ladder
study: speed_ladder_35
contrasts:
  - {id: sl_contact_pitch_preset_vs_natural_v10, status: descriptive, condition: a35_v10, arm_a: preset, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: sl_contact_pitch_preset_vs_natural_v11, status: descriptive, condition: a35_v11, arm_a: preset, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: sl_contact_pitch_preset_vs_natural_v11_5, status: descriptive, condition: a35_v11_5, arm_a: preset, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: sl_contact_pitch_preset_vs_natural_v12, status: descriptive, condition: a35_v12, arm_a: preset, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: sl_contact_pitch_preset_vs_natural_v13, status: descriptive, condition: a35_v13, arm_a: preset, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: sl_takeoff_rate_preset_vs_natural_v10, status: descriptive, condition: a35_v10, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rate_radps, alternative: two-sided, gates: descriptive}
  - {id: sl_takeoff_rate_preset_vs_natural_v11, status: descriptive, condition: a35_v11, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rate_radps, alternative: two-sided, gates: descriptive}
  - {id: sl_takeoff_rate_preset_vs_natural_v11_5, status: descriptive, condition: a35_v11_5, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rate_radps, alternative: two-sided, gates: descriptive}
  - {id: sl_takeoff_rate_preset_vs_natural_v12, status: descriptive, condition: a35_v12, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rate_radps, alternative: two-sided, gates: descriptive}
  - {id: sl_takeoff_rate_preset_vs_natural_v13, status: descriptive, condition: a35_v13, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rate_radps, alternative: two-sided, gates: descriptive}
