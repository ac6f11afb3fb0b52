# Preset-minus-natural takeoff pitch rate per cell, two-sided, Holm over the four cells.
family: kicker_2x2_rate
description: >
  radius x arc cells: takeoff pitch-rate shift
study: kicker_2x2
contrasts:
  - {id: k22_takeoff_rate_preset_vs_natural_r35_arc305, status: confirmatory, condition: r35_arc305, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rate_radps, alternative: two-sided, gates: confirmatory}
  - {id: k22_takeoff_rate_preset_vs_natural_r35_arc489, status: confirmatory, condition: r35_arc489, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rate_radps, alternative: two-sided, gates: confirmatory}
  - {id: k22_takeoff_rate_preset_vs_natural_r22_arc305, status: confirmatory, condition: r22_arc305, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rate_radps, alternative: two-sided, gates: confirmatory}
  - {id: k22_takeoff_rate_preset_vs_natural_r22_arc489, status: confirmatory, condition: r22_arc489, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rate_radps, alternative: two-sided, gates: confirmatory}
