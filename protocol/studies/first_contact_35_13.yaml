# Natural vs static nose-up preset at the 35° tabletop, 13 m/s (a cross-geometry
# point; paper Sec. V-B, Fig. 3): does the preset raise takeoff and first-contact pitch?
study: first_contact_35_13
description: >
  35 deg tabletop fillet ramp, 3 m rise, 13 m/s: neutral (natural jump, no airborne
  control) versus the static nose-up preset, first-contact criterion; 8 sessions x 3 pairs.
seed: 1002
noise: standard
sessions: 8
pairs_per_session: 3
timeout_s: 30.0
physics_dt_s: 0.001
conditions:
  - {id: a35_v13, terrain: tabletop_35, entry_speed_mps: 13.0}
arms:
  - {id: natural, controller: neutral}
  - {id: preset, controller: static_nose_up}
