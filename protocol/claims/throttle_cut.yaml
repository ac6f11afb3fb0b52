# Matched-v0 throttle-cut counterfactual (paper Sec. V-B; design in
# studies/throttle_cut_13.yaml): per angle the torque-bias landing gain without the cut,
# with it (the matched-v0 gain), their difference (the within-pair interaction
# torque_bias_cut - natural_cut - torque_bias + natural; the paper: the cut reduces the gain,
# +4.8 -> +1.6 deg at 30, +7.0 -> +2.0 deg at 35) and the takeoff-speed match of the cut
# arms. All two-sided and descriptive: the paper reports the gains, no test.
family: throttle_cut
description: >
  torque-bias landing gain with and without a 1 m pre-lip throttle cut, and its reduction
study: throttle_cut_13
contrasts:
  - {id: cut_contact_pitch_bias_vs_natural_a30, status: descriptive, condition: a30_v13, arm_a: torque_bias, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: cut_contact_pitch_bias_vs_natural_cut_a30, status: descriptive, condition: a30_v13, arm_a: torque_bias_cut, arm_b: natural_cut,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - id: cut_contact_pitch_cut_interaction_a30
    status: descriptive
    condition: a30_v13
    weights: {torque_bias_cut: 1, natural_cut: -1, torque_bias: -1, natural: 1}
    endpoint: first_contact_pitch_rad
    alternative: two-sided
    gates: descriptive
  - {id: cut_takeoff_v_bias_vs_natural_cut_a30, status: descriptive, condition: a30_v13, arm_a: torque_bias_cut, arm_b: natural_cut,
     endpoint: takeoff_v_mps, alternative: two-sided, gates: descriptive}
  - {id: cut_contact_pitch_bias_vs_natural_a35, status: descriptive, condition: a35_v13, arm_a: torque_bias, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: cut_contact_pitch_bias_vs_natural_cut_a35, status: descriptive, condition: a35_v13, arm_a: torque_bias_cut, arm_b: natural_cut,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - id: cut_contact_pitch_cut_interaction_a35
    status: descriptive
    condition: a35_v13
    weights: {torque_bias_cut: 1, natural_cut: -1, torque_bias: -1, natural: 1}
    endpoint: first_contact_pitch_rad
    alternative: two-sided
    gates: descriptive
  - {id: cut_takeoff_v_bias_vs_natural_cut_a35, status: descriptive, condition: a35_v13, arm_a: torque_bias_cut, arm_b: natural_cut,
     endpoint: takeoff_v_mps, alternative: two-sided, gates: descriptive}
