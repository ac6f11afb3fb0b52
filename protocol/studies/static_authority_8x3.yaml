# Static authority on flat ground at the paper's design (Sec. V-B, Table I: every
# condition 8 sessions x 3 paired repetitions). Descriptive: the report computes ride height
# and static pitch per arm from the settle traces (docs/pipeline.md, report); no run-table
# endpoint exists for a contrast (docs/protocol.md, the studies and where they read the
# paper: not expressible).
study: static_authority_8x3
description: >
  Neutral, nose-up, nose-down, full lift and full drop settled on flat ground; 8 sessions x 3 pairs.
seed: 2001
noise: static
sessions: 8
pairs_per_session: 3
timeout_s: 4.0
physics_dt_s: 0.001
conditions:
  - {id: flat_v0, terrain: flat, entry_speed_mps: 0.0}
arms:
  - {id: neutral, controller: neutral}
  - {id: nose_up, controller: static_nose_up}
  - {id: nose_down, controller: static_nose_down}
  - {id: full_lift, controller: static_full_lift}
  - {id: full_drop, controller: static_full_drop}
