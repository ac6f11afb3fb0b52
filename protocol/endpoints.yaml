# Endpoint parameters (paper Sec. IV; docs/statistics.md, endpoints), schema
# workflow/schemas/endpoints.schema.yaml. Passed with analysis.yaml timebase_rtol as params
# of analysis.endpoints.run_endpoints.
pitch_bound_deg: 35.0        # both criteria: |pitch| ≤ 35° ...
roll_bound_deg: 30.0         # ... and |roll| ≤ 30°
tumble_pitch_deg: 85.0       # tumble in the window: |pitch| > 85° ...
tumble_roll_deg: 80.0        # ... or |roll| > 80°
window_s: 2.0                # post-touchdown window after first contact
control_period_s: 0.01       # 100 Hz; must equal vehicle.yaml run.control_dt_s
liftoff_steps: 3             # no wheel contact for ≥ 3 control steps after the face
min_ballistic_steps: 10      # shorter ballistic phases skip the time-base check
g_mps2: 9.81
cfc: 10                      # CFC class of peak_decel_cfc10_g
envelope_radps: 125.7        # hard-limit audit levels (wheel_over_125_7 / _200 / _221_2)
guard_radps: 200.0
hard_limit_radps: 221.2
