# Descriptive companions of Fig. 3: the preset's takeoff-rate shift (paper 0 ... +7 deg/s),
# torque bias versus natural in takeoff pitch (paper -0.2 ... -0.7 deg) and landing pitch, and
# the entry-speed match (paper: within 1 %).
family: cross_geometry_descriptive
description: >
  takeoff-rate shift of the preset; torque-bias takeoff and landing shifts
study: cross_geometry_13
contrasts:
  - {id: cg_takeoff_rate_preset_vs_natural_a20, status: descriptive, condition: a20_v13, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rate_radps, alternative: two-sided, gates: descriptive}
  - {id: cg_takeoff_rate_preset_vs_natural_a25, status: descriptive, condition: a25_v13, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rate_radps, alternative: two-sided, gates: descriptive}
  - {id: cg_takeoff_rate_preset_vs_natural_a30, status: descriptive, condition: a30_v13, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rate_radps, alternative: two-sided, gates: descriptive}
  - {id: cg_takeoff_rate_preset_vs_natural_a35, status: descriptive, condition: a35_v13, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rate_radps, alternative: two-sided, gates: descriptive}
  - {id: cg_takeoff_rate_preset_vs_natural_a40, status: descriptive, condition: a40_v13, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rate_radps, alternative: two-sided, gates: descriptive}
  - {id: cg_takeoff_pitch_bias_vs_natural_a20, status: descriptive, condition: a20_v13, arm_a: torque_bias, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: cg_takeoff_pitch_bias_vs_natural_a25, status: descriptive, condition: a25_v13, arm_a: torque_bias, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: cg_takeoff_pitch_bias_vs_natural_a30, status: descriptive, condition: a30_v13, arm_a: torque_bias, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: cg_takeoff_pitch_bias_vs_natural_a35, status: descriptive, condition: a35_v13, arm_a: torque_bias, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: cg_takeoff_pitch_bias_vs_natural_a40, status: descriptive, condition: a40_v13, arm_a: torque_bias, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: cg_contact_pitch_bias_vs_natural_a20, status: descriptive, condition: a20_v13, arm_a: torque_bias, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: cg_contact_pitch_bias_vs_natural_a25, status: descriptive, condition: a25_v13, arm_a: torque_bias, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: cg_contact_pitch_bias_vs_natural_a30, status: descriptive, condition: a30_v13, arm_a: torque_bias, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: cg_contact_pitch_bias_vs_natural_a35, status: descriptive, condition: a35_v13, arm_a: torque_bias, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: cg_contact_pitch_bias_vs_natural_a40, status: descriptive, condition: a40_v13, arm_a: torque_bias, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: cg_flight_time_preset_vs_natural_a20, status: descriptive, condition: a20_v13, arm_a: preset, arm_b: natural,
     endpoint: flight_time_s, alternative: two-sided, gates: descriptive}
  - {id: cg_flight_time_preset_vs_natural_a25, status: descriptive, condition: a25_v13, arm_a: preset, arm_b: natural,
     endpoint: flight_time_s, alternative: two-sided, gates: descriptive}
  - {id: cg_flight_time_preset_vs_natural_a30, status: descriptive, condition: a30_v13, arm_a: preset, arm_b: natural,
     endpoint: flight_time_s, alternative: two-sided, gates: descriptive}
  - {id: cg_flight_time_preset_vs_natural_a35, status: descriptive, condition: a35_v13, arm_a: preset, arm_b: natural,
     endpoint: flight_time_s, alternative: two-sided, gates: descriptive}
  - {id: cg_flight_time_preset_vs_natural_a40, status: descriptive, condition: a40_v13, arm_a: preset, arm_b: natural,
     endpoint: flight_time_s, alternative: two-sided, gates: descriptive}
