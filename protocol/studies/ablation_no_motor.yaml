# Physics-option ablation (effects a plain rigid-body car lacks; docs/platform.md, physics
# options and ablation): vehicle.yaml physics option `motor` off, the others on. Natural
# jump and static nose-up preset at 35 deg / 13 and 40 deg / 13 m/s; 2 x 2, standard
# nuisance. No contrasts: the report's "Physics-option ablation" section prints the median
# natural takeoff state, mean wheel spin and first-contact pitch per option set and
# condition, and the difference to ablation_all_on (pipeline/report/sections/ablation.py).
study: ablation_no_motor
description: >
  Physics ablation (no_motor): natural and static nose-up preset at 35 and 40 deg / 13 m/s; 2 sessions x 2 pairs.
seed: 3004
noise: standard
sessions: 2
pairs_per_session: 2
timeout_s: 30.0
physics_dt_s: 0.001
vehicle_overrides: {physics: {motor: {enabled: false}}}
conditions:
  - {id: a35_v13, terrain: tabletop_35, entry_speed_mps: 13.0}
  - {id: a40_v13, terrain: tabletop_40, entry_speed_mps: 13.0}
arms:
  - {id: natural, controller: neutral}
  - {id: preset, controller: static_nose_up}
