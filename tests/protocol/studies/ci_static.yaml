# CI: two short settle runs per session on flat ground (workflow tests).
study: ci_static
description: tiny static-authority check (neutral vs nose-up), 2 sessions x 1 pair
seed: 9001
noise: static
sessions: 2
pairs_per_session: 1
timeout_s: 1.5
physics_dt_s: 0.001
conditions:
  - {id: flat_v0, terrain: flat, entry_speed_mps: 0.0}
arms:
  - {id: neutral, controller: neutral}
  - {id: nose_up, controller: static_nose_up}
