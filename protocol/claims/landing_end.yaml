# Landing-end variants minus the takeoff-only reference (paper Table I: pitch change at most
# 0.6 deg, peak-deceleration change within +-4.8 %, "not an equivalence test"): first-contact
# pitch and CFC 10 peak deceleration, two-sided, descriptive (no equivalence margin is
# claimed, so nothing here is confirmatory). The report also gives the peak-deceleration
# effects relative to the reference-arm mean (protocol/paper.yaml relative_endpoints).
family: landing_end
description: >
  landing-end suspension variants against the preset released at liftoff (20 deg, 13 m/s)
study: landing_end_20_13
contrasts:
  - {id: le_contact_pitch_lift_vs_takeoff, status: descriptive, condition: a20_v13, arm_a: land_lift, arm_b: preset_takeoff,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: le_contact_pitch_drop_vs_takeoff, status: descriptive, condition: a20_v13, arm_a: land_drop, arm_b: preset_takeoff,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: le_contact_pitch_nose_down_vs_takeoff, status: descriptive, condition: a20_v13, arm_a: land_nose_down, arm_b: preset_takeoff,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: le_peak_decel_lift_vs_takeoff, status: descriptive, condition: a20_v13, arm_a: land_lift, arm_b: preset_takeoff,
     endpoint: peak_decel_cfc10_g, alternative: two-sided, gates: descriptive}
  - {id: le_peak_decel_drop_vs_takeoff, status: descriptive, condition: a20_v13, arm_a: land_drop, arm_b: preset_takeoff,
     endpoint: peak_decel_cfc10_g, alternative: two-sided, gates: descriptive}
  - {id: le_peak_decel_nose_down_vs_takeoff, status: descriptive, condition: a20_v13, arm_a: land_nose_down, arm_b: preset_takeoff,
     endpoint: peak_decel_cfc10_g, alternative: two-sided, gates: descriptive}
