# Matched-v0 throttle-cut counterfactual of the torque-bias baseline (paper Sec. V-B: "a
# separate matched-v0 throttle-cut counterfactual, not plotted in Fig. 3, reduces its
# 30/35 deg landing gains from +4.8/+7.0 deg to +1.6/+2.0 deg, identifying a launch-profile
# spin effect"). The paper gives the result, not the design; ours: at the two angles it
# names, 30 and 35 deg tabletops at 13 m/s, the natural jump and the torque-bias baseline
# each with and without a pre-lip zero-throttle distance of 1.0 m (controller.params
# throttle_cut_m; 1 m is the cut the paper's screening evaluates at N = 30, Sec. IV). The
# cut removes the drive torque, and with it the fore/aft split, over the last metre before
# the lip; "matched v0" is the comparison of the two cut arms, which lose the same drive
# and so launch at matched speed (the takeoff-speed contrast checks it). All four arms
# share every pair, so the reduction of the gain is a within-pair interaction.
# N = 30 = 10 x 3 per angle, descriptive (the paper reports no test).
study: throttle_cut_13
description: >
  30 and 35 deg tabletop, 13 m/s: natural and torque bias, each without and with a 1 m
  pre-lip throttle cut; 10 sessions x 3 pairs.
seed: 2032
noise: standard
sessions: 10
pairs_per_session: 3
timeout_s: 30.0
physics_dt_s: 0.001
conditions:
  - {id: a30_v13, terrain: tabletop_30, entry_speed_mps: 13.0}
  - {id: a35_v13, terrain: tabletop_35, entry_speed_mps: 13.0}
arms:
  - {id: natural, controller: neutral}
  - {id: torque_bias, controller: torque_bias}
  - {id: natural_cut, controller: neutral, params: {throttle_cut_m: 1.0}}
  - {id: torque_bias_cut, controller: torque_bias, params: {throttle_cut_m: 1.0}}
