# Every study of the paper (Sec. V, Table I, Figs. 3-6) that the protocol format can
# express, at the paper's N (confirmatory conditions 8 sessions x 3 pairs; N = 30 studies 10
# x 3; screening N = 10 as 10 x 1). What it cannot express is listed in docs/protocol.md,
# the studies and where they read the paper (not expressible).
profile: full
description: >
  The default profile's studies plus static authority at 8 x 3, stroke scaling, takeoff-only
  vs both ends, robustness, cross-geometry with torque bias and the nose-down mirror, the
  35 deg speed ladder, the timing sweep, confirmation and confirmatory study at 11.5 m/s, the
  21-point tabletop calibration, boundary confirmation with landing loads, the 35/16
  factorial, washboard, held-out interpolation, the 20 deg kicker mechanism ladders (R = 35
  m, held-out R = 22 m, 2 x 2 radius x arc), guard ablation, the physics-option ablation,
  the stage-1 boundary scan, the selector lead time, the matched-v0 throttle-cut
  counterfactual of the torque-bias baseline, the landing-end variants and the
  selector execution (speed gate) study on its own calibration.
studies: [static_authority, first_contact_35_13, post_touchdown_35_13, calibration_tabletop,
          dart_s_35_13,
          static_authority_8x3, stroke_r10_20_13, stroke_r20_20_13, ends_20_13, ends_35_13,
          robust_mass_lo_20_13, robust_mass_hi_20_13, robust_cog_fwd_20_13,
          cross_geometry_13, nose_down_20_13, speed_ladder_35,
          timing_sweep_11_5, timing_confirm_11_5, timing_11_5,
          calibration_full, boundary, factorial_35_16, washboard_35_13,
          held_out_interpolation,
          kicker_r35_ladder, kicker_r22_ladder, kicker_2x2, guard_ablation_40_13,
          ablation_all_on, ablation_no_aero, ablation_no_wheel_drag, ablation_no_motor,
          ablation_no_tyre, boundary_scan_stage1, boundary_40_13, selector_lead_35_13,
          throttle_cut_13, landing_end_20_13, calibration_gate, selector_execution]
claims: [first_contact, post_touchdown, dart_s,
         stroke_r10, stroke_r20, ends_20, ends_35, robust_mass_lo, robust_mass_hi,
         robust_cog_fwd, stroke_monotonic, robust_vs_nominal, cross_geometry_takeoff, cross_geometry_landing,
         cross_geometry_descriptive, nose_down, speed_ladder_takeoff, speed_ladder_landing,
         speed_ladder_valley,
         timing_sweep, timing_confirm, timing_11_5, boundary, landing_loads, factorial_35_16,
         washboard, held_out_interpolation, kicker_r35_rate, kicker_r35_descriptive,
         kicker_r22_rate, kicker_r22_descriptive, kicker_2x2_rate, kicker_2x2_descriptive,
         guard_ablation, boundary_40_13, selector_lead, throttle_cut, landing_end]
