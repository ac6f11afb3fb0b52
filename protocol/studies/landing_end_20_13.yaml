# Landing-end suspension variants (paper Table I: "pitch change at most 0.6 deg; peak-
# deceleration change within +-4.8 %", N = 30; the paper does not say what the variants
# are: these are ours). Every arm shapes the takeoff the same way (nose-up preset from the
# latch, released to neutral at liftoff: the takeoff-only arm of ends_20_13); the variants
# add a landing-end command, controller.params.landing_u, applied from the apex of the
# flight through the landing window (docs/platform.md). Chosen before any run of this study:
#   land_lift       (+1, +1, +1, +1)  full lift: the most bump travel at touchdown
#   land_drop       (-1, -1, -1, -1)  full drop: the least
#   land_nose_down  (-1, -1, +1, +1)  the preset's mirror: front retracted, rear extended; it
#                                     tilts the wheels nose-up against the body, towards level
#                                     in a nose-down landing
# the two ride-height extremes of the static-authority study and the pitch-authority command
# opposite to the takeoff preset. No natural arm: the takeoff gain over the natural jump is
# ends_20_13's; here only the landing end varies. 20 deg tabletop, 13 m/s, N = 30 = 10 x 3.
study: landing_end_20_13
description: >
  20 deg tabletop, 13 m/s: nose-up preset released at liftoff, alone and with a landing-end
  command from the apex (full lift, full drop, nose-down); 10 sessions x 3 pairs.
seed: 2041
noise: standard
sessions: 10
pairs_per_session: 3
timeout_s: 30.0
physics_dt_s: 0.001
conditions:
  - {id: a20_v13, terrain: tabletop_20, entry_speed_mps: 13.0}
arms:
  - {id: preset_takeoff, controller: static_nose_up, params: {airborne_u: [0.0, 0.0, 0.0, 0.0]}}
  - {id: land_lift, controller: static_nose_up,
     params: {airborne_u: [0.0, 0.0, 0.0, 0.0], landing_u: [1.0, 1.0, 1.0, 1.0]}}
  - {id: land_drop, controller: static_nose_up,
     params: {airborne_u: [0.0, 0.0, 0.0, 0.0], landing_u: [-1.0, -1.0, -1.0, -1.0]}}
  - {id: land_nose_down, controller: static_nose_up,
     params: {airborne_u: [0.0, 0.0, 0.0, 0.0], landing_u: [-1.0, -1.0, 1.0, 1.0]}}
