# CI: a three-speed ladder on the ci jump (20°, 1 m rise, 5 m fillet), natural versus
# static preset, with the timing-valley rule (stage 1 of the ladder;
# docs/protocol.md, located conditions): the
# speed where the preset's first-contact pitch effect is most negative, or none.
study: ci_ladder
description: speed ladder 7.5 / 8 / 8.5 m/s, natural vs static preset, 2 x 1 pair
seed: 9031
noise: standard
sessions: 2
pairs_per_session: 1
timeout_s: 10.0
physics_dt_s: 0.001
boundary:
  baseline_arm: natural
  treatment_arm: preset
  endpoint: first_contact_pitch_rad
  selection: {kind: most_negative_effect}
conditions:
  - id: a20_r1_v7_5
    terrain: tabletop_20
    terrain_overrides: {rise_m: 1.0, fillet_radius_m: 5.0, gap_m: 5.0}
    entry_speed_mps: 7.5
  - id: a20_r1_v8
    terrain: tabletop_20
    terrain_overrides: {rise_m: 1.0, fillet_radius_m: 5.0, gap_m: 5.0}
    entry_speed_mps: 8.0
  - id: a20_r1_v8_5
    terrain: tabletop_20
    terrain_overrides: {rise_m: 1.0, fillet_radius_m: 5.0, gap_m: 5.0}
    entry_speed_mps: 8.5
arms:
  - {id: natural, controller: neutral}
  - {id: preset, controller: static_nose_up}
