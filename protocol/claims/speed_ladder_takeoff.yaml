# Static takeoff-pitch authority persists at every speed (paper +2.2 ... +3.1 deg), one-sided;
# Holm over the five speeds.
family: speed_ladder_takeoff
description: >
  preset takeoff-pitch authority along the 35 deg speed ladder
study: speed_ladder_35
contrasts:
  - {id: sl_takeoff_pitch_preset_vs_natural_v10, status: confirmatory, condition: a35_v10, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: greater, gates: confirmatory}
  - {id: sl_takeoff_pitch_preset_vs_natural_v11, status: confirmatory, condition: a35_v11, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: greater, gates: confirmatory}
  - {id: sl_takeoff_pitch_preset_vs_natural_v11_5, status: confirmatory, condition: a35_v11_5, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: greater, gates: confirmatory}
  - {id: sl_takeoff_pitch_preset_vs_natural_v12, status: confirmatory, condition: a35_v12, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: greater, gates: confirmatory}
  - {id: sl_takeoff_pitch_preset_vs_natural_v13, status: confirmatory, condition: a35_v13, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: greater, gates: confirmatory}
