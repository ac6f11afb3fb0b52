# Preset-minus-natural takeoff pitch rate per speed, two-sided (the paper's sign tests), Holm
# over the ladder.
family: kicker_r35_rate
description: >
  R = 35 m kicker ladder: takeoff pitch-rate shift
study: kicker_r35_ladder
contrasts:
  - {id: kr35_takeoff_rate_preset_vs_natural_v13, status: confirmatory, condition: k_v13, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rate_radps, alternative: two-sided, gates: confirmatory}
  - {id: kr35_takeoff_rate_preset_vs_natural_v15, status: confirmatory, condition: k_v15, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rate_radps, alternative: two-sided, gates: confirmatory}
  - {id: kr35_takeoff_rate_preset_vs_natural_v16_5, status: confirmatory, condition: k_v16_5, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rate_radps, alternative: two-sided, gates: confirmatory}
  - {id: kr35_takeoff_rate_preset_vs_natural_v18, status: confirmatory, condition: k_v18, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rate_radps, alternative: two-sided, gates: confirmatory}
  - {id: kr35_takeoff_rate_preset_vs_natural_v19_5, status: confirmatory, condition: k_v19_5, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rate_radps, alternative: two-sided, gates: confirmatory}
