# 35 deg tabletop speed ladder (paper Sec. V-C, Fig. 4: 10/11/11.5/12/13 m/s, 30 pairs
# each): natural versus static nose-up preset, 10 x 3 per speed. The paper's prespecified
# valley contrasts (global and local: weighted sums of the per-speed preset effects) are the
# condition-weighted contrasts of claims/speed_ladder_valley.yaml; the per-speed rows are in
# claims/speed_ladder_landing.yaml and claims/speed_ladder_takeoff.yaml.
study: speed_ladder_35
description: >
  35 deg tabletop at 10/11/11.5/12/13 m/s: natural versus static nose-up preset; 10 sessions x 3 pairs.
seed: 2011
noise: standard
sessions: 10
pairs_per_session: 3
timeout_s: 30.0
physics_dt_s: 0.001
# Stage 1 of the timing valley (docs/protocol.md, located conditions): the ladder speed
# where the preset's effect on first-contact (landing) pitch is most negative locates the
# second condition of timing_11_5 (results/stage2.lock); no negative effect is a legitimate
# outcome.
boundary:
  baseline_arm: natural
  treatment_arm: preset
  endpoint: first_contact_pitch_rad
  selection: {kind: most_negative_effect}
conditions:
  - {id: a35_v10, terrain: tabletop_35, entry_speed_mps: 10.0}
  - {id: a35_v11, terrain: tabletop_35, entry_speed_mps: 11.0}
  - {id: a35_v11_5, terrain: tabletop_35, entry_speed_mps: 11.5}
  - {id: a35_v12, terrain: tabletop_35, entry_speed_mps: 12.0}
  - {id: a35_v13, terrain: tabletop_35, entry_speed_mps: 13.0}
arms:
  - {id: natural, controller: neutral}
  - {id: preset, controller: static_nose_up}
