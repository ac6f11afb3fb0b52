# The preset raises takeoff pitch at every angle (paper: +2.2 ... +3.4 deg), one-sided; Holm
# over the five angles.
family: cross_geometry_takeoff
description: >
  preset takeoff-pitch bias at 13 m/s across five ramp angles
study: cross_geometry_13
contrasts:
  - {id: cg_takeoff_pitch_preset_vs_natural_a20, status: confirmatory, condition: a20_v13, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: greater, gates: confirmatory}
  - {id: cg_takeoff_pitch_preset_vs_natural_a25, status: confirmatory, condition: a25_v13, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: greater, gates: confirmatory}
  - {id: cg_takeoff_pitch_preset_vs_natural_a30, status: confirmatory, condition: a30_v13, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: greater, gates: confirmatory}
  - {id: cg_takeoff_pitch_preset_vs_natural_a35, status: confirmatory, condition: a35_v13, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: greater, gates: confirmatory}
  - {id: cg_takeoff_pitch_preset_vs_natural_a40, status: confirmatory, condition: a40_v13, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: greater, gates: confirmatory}
