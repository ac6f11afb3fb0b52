# Platform identification (docs/identification.md): fit the open car's free parameters to
# the paper's BASELINE arms only (neutral, DART, static authority), then check the best
# candidates under the protocol's nuisance. No preset, timed, torque-bias, selector or
# DART-S arm and no contrast enters: the treatment effects are what is tested afterwards
# on the identified platform. Schema workflow/schemas/identification.schema.yaml; the
# parameter and quantity ids are defined in pipeline/identify (parameters.py,
# quantities.py). Frozen in protocol/prereg.lock (profile `identify`) before any
# identification run.
identification: platform
description: >
  13 free parameters of the suspension, mass distribution, tyre and entry fillet, fitted
  by a 512-point Sobol batch and a local coordinate search to the paper's baseline outcome
  counts (continuous surrogates), static authority and softer mechanism figures; the best
  4 candidates checked under the standard nuisance at 8 sessions x 3 pairs.
seed: 3001

# Free parameters: uniform over [low, high] (log-uniform where scale: log). The
# vehicle.yaml value is the nominal platform's. Sources in docs/identification.md.
parameters:
  - {id: stop_zone_m, low: 0.03, high: 0.10, scale: linear,
     source: "bump-stop engagement over the last 30-100 mm of travel (jounce bumpers)"}
  - {id: stop_coeff_npm2, low: 2.0e+6, high: 2.0e+7, scale: log,
     source: "progressive stop, 5-50 kN at 50 mm penetration"}
  - {id: stop_damping_nspm, low: 0.0, high: 5.0e+4, scale: linear,
     source: "0 (elastic) up to the explicit-integration bound m_unsprung / dt"}
  - {id: stop_rebound_damping, low: 0.0, high: 1.0, scale: linear, physical_bounds: true,
     source: "0: compression-only (hydraulic) bump stop; 1: damped both ways"}
  - {id: damping_ratio, low: 0.20, high: 0.45, scale: linear,
     source: "passenger / off-road ride damping ratio 0.2-0.45"}
  - {id: damper_rebound_ratio, low: 1.0, high: 3.0, scale: linear,
     source: "rebound:compression of real dampers, about 2-3 : 1"}
  - {id: ride_frequency_hz, low: 1.2, high: 1.8, scale: linear,
     source: "ride frequency of cars and light trucks 1.2-1.8 Hz"}
  - {id: com_height_m, low: 0.50, high: 0.75, scale: linear,
     source: "whole-vehicle COM height of an SUV-class 4WD car"}
  - {id: front_weight_share, low: 0.42, high: 0.58, scale: linear,
     source: "static front-axle share of the sprung weight, 42-58 %"}
  - {id: unsprung_kg, low: 35.0, high: 75.0, scale: linear,
     source: "hub + wheel per corner: 35 kg today, in-wheel motors add 20-40 kg"}
  - {id: wheelbase_m, low: 2.10, high: 2.80, scale: linear,
     source: "static authority: Table I's +3.5 deg from +8.3 / -6.3 cm needs 2.1-2.8 m within 15 %"}
  - {id: tyre_rate_npm, low: 1.6e+5, high: 3.0e+5, scale: linear,
     source: "radial rate of light-truck / off-road tyres at 1.5-3 bar"}
  - {id: entry_fillet_radius_m, low: 3.0, high: 10.0, scale: linear,
     source: "not given by the paper; 3-10 m keeps a straight face on every 3 m ramp"}

# The baseline runs of one candidate: one run each, nuisance-free in the search; under the
# noise model in the check. Terrain ids are protocol/terrain.yaml profiles, controller ids
# protocol/controllers.yaml entries (baseline controllers only).
conditions:
  - {id: static_neutral, terrain: flat, entry_speed_mps: 0.0, controller: neutral, timeout_s: 4.0, noise: static}
  - {id: static_nose_up, terrain: flat, entry_speed_mps: 0.0, controller: static_nose_up, timeout_s: 4.0, noise: static}
  - {id: static_nose_down, terrain: flat, entry_speed_mps: 0.0, controller: static_nose_down, timeout_s: 4.0, noise: static}
  - {id: static_full_lift, terrain: flat, entry_speed_mps: 0.0, controller: static_full_lift, timeout_s: 4.0, noise: static}
  - {id: static_full_drop, terrain: flat, entry_speed_mps: 0.0, controller: static_full_drop, timeout_s: 4.0, noise: static}
  - {id: dart_40_13, terrain: tabletop_40, entry_speed_mps: 13.0, controller: dart, timeout_s: 30.0, noise: standard}
  - {id: dart_35_15, terrain: tabletop_35, entry_speed_mps: 15.0, controller: dart, timeout_s: 30.0, noise: standard}
  - {id: dart_35_16, terrain: tabletop_35, entry_speed_mps: 16.0, controller: dart, timeout_s: 30.0, noise: standard}
  - {id: neutral_35_16, terrain: tabletop_35, entry_speed_mps: 16.0, controller: neutral, timeout_s: 30.0, noise: standard}
  - {id: neutral_20_13, terrain: tabletop_20, entry_speed_mps: 13.0, controller: neutral, timeout_s: 30.0, noise: standard}
  - {id: dart_washboard_35_13, terrain: washboard_35, entry_speed_mps: 13.0, controller: dart, timeout_s: 30.0, noise: standard}
  - {id: neutral_kicker_18, terrain: kicker_20_r35_arc489, entry_speed_mps: 18.0, controller: neutral, timeout_s: 30.0, noise: standard}

# Targets (paper section in `source`). In the search each gives a term
# max(0, (lower - q) / scale, (q - upper) / scale) of its quantity q (a missing q, e.g. no
# flight, gives `missing_term`); the loss is the weighted sum. Hard targets are then
# checked under nuisance by `check`: successes (the post-touchdown criterion) at most /
# at least a count of the 24 pairs, or every run within [lower, upper] (`all_runs`).
# Search bounds on the criterion quantity carry a 3 deg margin toward the count.
targets:
  - {id: static_pitch_nose_up, hard: true, weight: 1.0, quantity: static_pitch_change_deg,
     condition: static_nose_up, reference: static_neutral, lower: 2.975, upper: 4.025, scale: 0.525,
     check: {all_runs: true}, source: "Table I: +3.5 deg within 15 %"}
  - {id: static_pitch_nose_down, hard: true, weight: 1.0, quantity: static_pitch_change_deg,
     condition: static_nose_down, reference: static_neutral, lower: -4.14, upper: -3.06, scale: 0.54,
     check: {all_runs: true}, source: "Table I: -3.6 deg within 15 %"}
  - {id: static_lift, hard: true, weight: 1.0, quantity: static_height_change_cm,
     condition: static_full_lift, reference: static_neutral, lower: 7.055, upper: 9.545, scale: 1.245,
     check: {all_runs: true}, source: "Table I: +8.3 cm within 15 %"}
  - {id: static_drop, hard: true, weight: 1.0, quantity: static_height_change_cm,
     condition: static_full_drop, reference: static_neutral, lower: -7.245, upper: -5.355, scale: 0.945,
     check: {all_runs: true}, source: "Table I: -6.3 cm within 15 %"}
  - {id: dart_fails_40_13, hard: true, weight: 1.0, quantity: post_window_max_abs_pitch_deg,
     condition: dart_40_13, lower: 38.0, scale: 5.0,
     check: {max_successes: 1}, source: "Sec. V-A: DART 0/24 at the 40 deg / 13 m/s boundary (at most 1/24)"}
  - {id: dart_fails_35_15, hard: true, weight: 1.0, quantity: post_window_max_abs_pitch_deg,
     condition: dart_35_15, lower: 38.0, scale: 5.0,
     check: {max_successes: 1}, source: "Sec. V-A: DART at most 1/24 at 35 deg / 15 m/s"}
  - {id: dart_fails_35_16, hard: true, weight: 1.0, quantity: post_window_max_abs_pitch_deg,
     condition: dart_35_16, lower: 38.0, scale: 5.0,
     check: {max_successes: 0}, source: "Sec. V-D: DART 0/24 at 35 deg / 16 m/s"}
  - {id: neutral_fails_35_16, hard: true, weight: 1.0, quantity: post_window_max_abs_pitch_deg,
     condition: neutral_35_16, lower: 38.0, scale: 5.0,
     check: {max_successes: 0}, source: "Sec. V-D: neutral 0/24 at 35 deg / 16 m/s"}
  - {id: neutral_lands_20_13, hard: true, weight: 1.0, quantity: post_window_max_abs_pitch_deg,
     condition: neutral_20_13, upper: 32.0, scale: 5.0,
     check: {min_successes: 23}, source: "Sec. V-C: neutral passes at 20 deg / 13 m/s (at least 23/24)"}
  - {id: neutral_leaves_at_lip_20_13, hard: true, weight: 1.0, quantity: takeoff_com_past_lip_m,
     condition: neutral_20_13, lower: 0.0, scale: 0.5,
     check: {all_runs: true}, source: "Sec. V-C: the car leaves the 20 deg ramp at its lip"}
  - {id: dart_lands_washboard, hard: true, weight: 1.0, quantity: post_window_max_abs_pitch_deg,
     condition: dart_washboard_35_13, upper: 32.0, scale: 5.0,
     check: {min_successes: 24}, source: "Sec. V-E: DART 24/24 on the 35 deg washboard at 13 m/s"}
  - {id: wheel_hard_limit, hard: true, weight: 1.0, quantity: max_abs_wheel_speed_radps,
     condition: all_jumps, upper: 221.2, scale: 10.0,
     check: {all_runs: true}, source: "Sec. VI: no wheel beyond the 221.2 rad/s hard limit"}
  - {id: nose_up_budget, hard: false, weight: 0.3, quantity: nose_up_budget_degps,
     condition: dart_40_13, lower: 9.0, upper: 13.0, scale: 2.0,
     source: "Sec. I: the nose-up budget at the 125.7 rad/s envelope is 9-13 deg/s"}
  - {id: braking_budget_ratio, hard: false, weight: 0.3, quantity: braking_to_nose_up_budget,
     condition: dart_40_13, lower: 1.5, upper: 2.5, scale: 0.5,
     source: "Sec. I: the reverse-inclusive braking budget is about twice the nose-up one"}
  - {id: kicker_liftoff_window, hard: false, weight: 0.3, quantity: liftoff_window_s,
     condition: neutral_kicker_18, lower: 0.03, upper: 0.04, scale: 0.02,
     source: "Sec. V-C, Fig. 6(b): neutral front-to-rear lift-off window 0.03-0.04 s at 18 m/s"}
  - {id: dart_landing_peak, hard: false, weight: 0.3, quantity: peak_decel_cfc10_g,
     condition: dart_40_13, lower: 28.0, upper: 38.0, scale: 5.0,
     source: "Sec. VI: DART's guarded CFC-10 landing peak about 33 g at the boundary"}
missing_term: 10.0

design:
  sobol: {points: 512, batch: 32}        # scrambled Sobol in the unit cube, seeded by `seed`
  refine:                                # coordinate search from the best candidates so far
    rounds: 4
    centres: 2                           # the best distinct candidates, each a job per round
    step: 0.1                            # in unit-cube coordinates, halved every round
    min_improvement: 0.001               # a round that improves the best loss less stops the search
  check:
    candidates: 4                        # the lowest-loss distinct candidates
    sessions: 8
    pairs_per_session: 3
  edge: 0.02                             # a chosen parameter within 2 % of its range of a bound
                                         # is at the edge (not one with physical_bounds)
