# Cross-geometry at 13 m/s (paper Sec. V-B, Fig. 3, N >= 30 per condition): natural,
# static nose-up preset and the same-hardware torque-bias baseline (fore/aft drive split on the
# ramp face, vehicle.yaml torque_split_front) over five tabletop angles 20/25/30/35/40 deg
# (the paper does not list its five angles; these are the terrain.yaml tabletops it names or
# brackets). 10 x 3 per condition. The nose-down mirror at 20 deg is study nose_down_20_13.
study: cross_geometry_13
description: >
  Tabletop 20/25/30/35/40 deg at 13 m/s: natural, static nose-up preset, torque bias; 10 sessions x 3 pairs.
seed: 2009
noise: standard
sessions: 10
pairs_per_session: 3
timeout_s: 30.0
physics_dt_s: 0.001
conditions:
  - {id: a20_v13, terrain: tabletop_20, entry_speed_mps: 13.0}
  - {id: a25_v13, terrain: tabletop_25, entry_speed_mps: 13.0}
  - {id: a30_v13, terrain: tabletop_30, entry_speed_mps: 13.0}
  - {id: a35_v13, terrain: tabletop_35, entry_speed_mps: 13.0}
  - {id: a40_v13, terrain: tabletop_40, entry_speed_mps: 13.0}
arms:
  - {id: natural, controller: neutral}
  - {id: preset, controller: static_nose_up}
  - {id: torque_bias, controller: torque_bias}
