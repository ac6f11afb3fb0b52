# Static authority on flat ground (paper Table I): the car settles in place
# (entry speed 0) under each preset; descriptive (ride height and static pitch per arm).
study: static_authority
description: >
  Neutral, nose-up, nose-down, full lift and full drop settled on flat ground; checks
  that the elements deliver +8.3/-6.3 cm ride height and +3.5/-3.6 deg static pitch.
seed: 1001
noise: static
sessions: 2
pairs_per_session: 2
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
