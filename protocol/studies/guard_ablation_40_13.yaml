# Guard ablation (paper Sec. V-D: guarded trajectories stay below the 221.2 rad/s limit,
# unguarded ones frequently cross it): DART and static preset + DART, each guarded (200 rad/s
# spin guard) and unguarded, at the boundary condition 40 deg / 13 m/s, 8 x 3. The contrasts use
# the `audit` gate set (no hard-limit gate: crossing it is the measured quantity).
study: guard_ablation_40_13
description: >
  40 deg tabletop, 13 m/s: DART and static preset + DART, guarded and unguarded; 8 sessions x 3 pairs.
seed: 2023
noise: standard
sessions: 8
pairs_per_session: 3
timeout_s: 30.0
physics_dt_s: 0.001
conditions:
  - {id: a40_v13, terrain: tabletop_40, entry_speed_mps: 13.0}
arms:
  - {id: dart, controller: dart}
  - {id: dart_unguarded, controller: dart_unguarded}
  - {id: preset_dart, controller: static_dart}
  - {id: preset_dart_unguarded, controller: static_dart_unguarded}
