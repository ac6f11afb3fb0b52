# CI: a small jump (20° face, 1 m rise) so the workflow tests exercise liftoff, first
# contact, the time-base check and a contrast on real endpoints, in about a second a run;
# preset_land adds a landing-end command (full lift from the apex, params.landing_u) to the
# preset, so the landing command runs end to end.
study: ci_jump
description: >
  small tabletop jump at 8 m/s, natural vs static preset, and the preset with a full-lift
  landing-end command, 2 sessions x 1 pair
seed: 9002
noise: standard
sessions: 2
pairs_per_session: 1
timeout_s: 10.0
physics_dt_s: 0.001
conditions:
  - id: a20_r1_v8
    terrain: tabletop_20
    terrain_overrides: {rise_m: 1.0, fillet_radius_m: 5.0, gap_m: 5.0}
    entry_speed_mps: 8.0
arms:
  - {id: natural, controller: neutral}
  - {id: preset, controller: static_nose_up}
  - {id: preset_land, controller: static_nose_up, params: {landing_u: [1.0, 1.0, 1.0, 1.0]}}
