# Calibration of the 3 m tabletop class for the full profile's selector studies (paper Sec.
# III-B, III-C; docs/selector.md, a DART-S study in the pipeline; the paper audits 21 calibrated conditions):
# 35 deg at 10 ... 16.5 m/s (the speed ladder, the timing point 11.5 and brackets of 15 and
# 16 m/s), 30/40 deg at 12.5/13/13.5 m/s and 20/25/45 deg at 13 m/s, so the support box
# covers alpha-hat +- 0.5 deg and the measured v-hat +- 0.2 m/s at 35/15, 35/16, 40/13 and
# the held-out points (35/10.5, 35/14), which are not calibration points. The washboard
# run-up is classed with the tabletop (same ramp; the selector abstains on its roughness
# flag). 2 x 3 per point (n = 6 pairs, the outcome rule of calibration_tabletop).
study: calibration_full
description: >
  DART, static preset + DART and timed preset + DART at 21 points of the 3 m tabletop class; 2 sessions x 3 pairs.
seed: 2015
noise: standard
sessions: 2
pairs_per_session: 3
timeout_s: 30.0
physics_dt_s: 0.001
calibration:
  profile_classes: {tabletop_20: tabletop, tabletop_25: tabletop, tabletop_30: tabletop,
                    tabletop_35: tabletop, tabletop_40: tabletop, tabletop_45: tabletop,
                    washboard_35: tabletop}
  outcome_rule: {min_success_difference: 2, min_preset_rate: 0.8}
  # Selector perturbation audit (paper Sec. V after Table I; pipeline/audits/perturbation.py):
  # the dart_s decision at every point above with angle- and speed-estimate errors over
  # this grid, against the error-free decision. The grid is ours: the paper reports 3465
  # queries at 21 conditions (165 per condition) without the grid; 165 = 11 x 15 is
  # 11 angle errors (-2.5 ... 2.5 deg, step 0.5) x 15 speed errors (-0.35 ... 0.35 m/s,
  # step 0.05), which covers the paper's +-0.5 deg / +-0.2 m/s box, its +-2.5 deg angle
  # error and its speed errors >= 0.25 m/s.
  perturbation_audit:
    controller: dart_s
    angle_error_deg: [-2.5, -2.0, -1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5, 2.0, 2.5]
    speed_error_mps: [-0.35, -0.3, -0.25, -0.2, -0.15, -0.1, -0.05, 0.0, 0.05, 0.1, 0.15,
                      0.2, 0.25, 0.3, 0.35]
  # Selector branch-fidelity audit (pipeline/audits/branch_fidelity.py): the dart_s decision at
  # the suite's queries (15 speed midpoints, the 21 points, 4 boundary queries half the
  # bound inside the support-box edges) against the branch the tables specify; our rules
  # (the paper gives 48 positive, 24 negative and 24 boundary branches, not their placement).
  branch_fidelity:
    controller: dart_s
    boundary_inset: 0.5
conditions:
  - {id: a35_v10, terrain: tabletop_35, entry_speed_mps: 10.0}
  - {id: a35_v11, terrain: tabletop_35, entry_speed_mps: 11.0}
  - {id: a35_v11_5, terrain: tabletop_35, entry_speed_mps: 11.5}
  - {id: a35_v12, terrain: tabletop_35, entry_speed_mps: 12.0}
  - {id: a35_v12_5, terrain: tabletop_35, entry_speed_mps: 12.5}
  - {id: a35_v13, terrain: tabletop_35, entry_speed_mps: 13.0}
  - {id: a35_v13_5, terrain: tabletop_35, entry_speed_mps: 13.5}
  - {id: a35_v14_5, terrain: tabletop_35, entry_speed_mps: 14.5}
  - {id: a35_v15, terrain: tabletop_35, entry_speed_mps: 15.0}
  - {id: a35_v15_5, terrain: tabletop_35, entry_speed_mps: 15.5}
  - {id: a35_v16, terrain: tabletop_35, entry_speed_mps: 16.0}
  - {id: a35_v16_5, terrain: tabletop_35, entry_speed_mps: 16.5}
  - {id: a40_v12_5, terrain: tabletop_40, entry_speed_mps: 12.5}
  - {id: a40_v13, terrain: tabletop_40, entry_speed_mps: 13.0}
  - {id: a40_v13_5, terrain: tabletop_40, entry_speed_mps: 13.5}
  - {id: a30_v12_5, terrain: tabletop_30, entry_speed_mps: 12.5}
  - {id: a30_v13, terrain: tabletop_30, entry_speed_mps: 13.0}
  - {id: a30_v13_5, terrain: tabletop_30, entry_speed_mps: 13.5}
  - {id: a45_v13, terrain: tabletop_45, entry_speed_mps: 13.0}
  - {id: a25_v13, terrain: tabletop_25, entry_speed_mps: 13.0}
  - {id: a20_v13, terrain: tabletop_20, entry_speed_mps: 13.0}
arms:
  - {id: dart, controller: dart}
  - {id: static_dart, controller: static_dart}
  - {id: timed_dart, controller: timed_dart}
