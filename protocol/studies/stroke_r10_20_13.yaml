# Stroke scaling (paper Table I: rho = 10/15/20 %, N = 30): natural versus the
# static nose-up preset at rho = 10 % (vehicle override), 20 deg tabletop, 13 m/s. The paper
# states no condition for the stroke rows; its nominal Delta_land of +7.4 deg is the 20 deg
# both-ends value of the same table, so the stroke and robustness studies use 20 deg / 13 m/s.
# The rho = 15 % point is study ends_20_13 (arms natural / preset_both). N = 30 = 10 x 3.
# Monotonicity across the three studies: family stroke_monotonic (cross-study contrasts).
study: stroke_r10_20_13
description: >
  20 deg tabletop, 13 m/s, stroke ratio 0.10: natural versus static nose-up preset; 10 sessions x 3 pairs.
seed: 2002
noise: standard
sessions: 10
pairs_per_session: 3
timeout_s: 30.0
physics_dt_s: 0.001
vehicle_overrides: {suspension: {stroke_ratio: 0.10}}
conditions:
  - {id: a20_v13, terrain: tabletop_20, entry_speed_mps: 13.0}
arms:
  - {id: natural, controller: neutral}
  - {id: preset, controller: static_nose_up}
