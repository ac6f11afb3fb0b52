# Calibration of the 3 m tabletop class for DART-S (paper Sec. III-B, III-C;
# docs/selector.md, a DART-S study in the pipeline): the deployment point 35°/13 m/s; 35°/12.5 and 35°/13.5,
# between which the baseline interpolates the natural state over v̂ ± δv (v̂ is the measured
# latch speed, 13 ± 0.1); 30°/13 and 40°/13, which make the class's support box span α̂ ± δα
# = 35° ± 0.5°. Each point: the DART arm (neutral + DART) and the static and timed presets +
# DART, paired (same session, pair and pair-level nuisance).
study: calibration_tabletop
description: >
  DART, static preset + DART and timed preset + DART at five points of the 3 m tabletop
  class (35 deg at 12.5 / 13 / 13.5 m/s; 30 and 40 deg at 13 m/s); 2 sessions x 3 pairs.
seed: 1004
noise: standard
sessions: 2
pairs_per_session: 3
timeout_s: 30.0
physics_dt_s: 0.001
calibration:
  # tabletop_45 is classed (no point of it is calibrated) because boundary_40_13 may run
  # DART-S at any boundary_scan_stage1 point; outside the support the selector abstains
  profile_classes: {tabletop_30: tabletop, tabletop_35: tabletop, tabletop_40: tabletop,
                    tabletop_45: tabletop}
  # eligible iff k_preset - k_dart >= 2 and k_preset / n_preset >= 0.8 (n = 6 pairs per
  # point); our placeholders: the paper states no threshold
  outcome_rule: {min_success_difference: 2, min_preset_rate: 0.8}
  # Selector perturbation audit (paper Sec. V after Table I; pipeline/audits/perturbation.py):
  # the dart_s decision at every point above with angle- and speed-estimate errors over
  # this grid, against the error-free decision. The grid is ours and the same as
  # calibration_full's (the paper gives 165 queries per condition, not the grid):
  # 11 angle errors (-2.5 ... 2.5 deg, step 0.5) x 15 speed errors (-0.35 ... 0.35 m/s,
  # step 0.05), 5 points x 165 = 825 queries.
  perturbation_audit:
    controller: dart_s
    angle_error_deg: [-2.5, -2.0, -1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5, 2.0, 2.5]
    speed_error_mps: [-0.35, -0.3, -0.25, -0.2, -0.15, -0.1, -0.05, 0.0, 0.05, 0.1, 0.15,
                      0.2, 0.25, 0.3, 0.35]
  # Selector branch-fidelity audit (paper Sec. V after Table I; pipeline/audits/branch_fidelity.py,
  # pipeline/audits/branch_spec.py): the dart_s decision at the suite's queries (speed midpoints
  # 35/12.75 and 35/13.25, the five points, and the four boundary queries 35/12.6, 35/13.4,
  # 30.25/13 and 39.75/13, whose error box crosses the support-box edge by half the bound)
  # against the branch the tables specify. The suite rules and the inset are ours (the
  # paper gives 48 positive, 24 negative and 24 boundary branches, not their placement).
  branch_fidelity:
    controller: dart_s
    boundary_inset: 0.5
conditions:
  - {id: a35_v12_5, terrain: tabletop_35, entry_speed_mps: 12.5}
  - {id: a35_v13, terrain: tabletop_35, entry_speed_mps: 13.0}
  - {id: a35_v13_5, terrain: tabletop_35, entry_speed_mps: 13.5}
  - {id: a30_v13, terrain: tabletop_30, entry_speed_mps: 13.0}
  - {id: a40_v13, terrain: tabletop_40, entry_speed_mps: 13.0}
arms:
  - {id: dart, controller: dart}
  - {id: static_dart, controller: static_dart}
  - {id: timed_dart, controller: timed_dart}
