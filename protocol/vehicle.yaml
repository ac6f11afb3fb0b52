# DART-S platform: the PyBullet 4WIDS vehicle (paper Sec. IV, Table I; docs/platform.md,
# vehicle). SI units and radians unless a key names its unit. A run spec's `vehicle:`
# mapping is merged over this file key by key (sim.vehicle.load_vehicle). docs/platform.md
# records where each value comes from and what the calibration measured.

mass:
  chassis_kg: 1243.0          # sprung body; 1243 + 4 * (15 + 20) = 1383 kg (paper)
  hub_kg: 15.0                # unsprung, per corner
  wheel_kg: 20.0              # per corner
  scale: 1.0                  # robustness variant (mass ±20 %): scales chassis mass and inertia

inertia:
  pitch_total_kgm2: 2043.0    # whole vehicle about its COM at neutral static (paper); the
                              #   chassis I_yy is derived so that the assembled car has it
  chassis_roll_kgm2: 550.0    # chassis I_xx (plausible; not given by the paper, so free)
  chassis_yaw_kgm2: 2200.0    # chassis I_zz
  wheel_spin_kgm2: 1.2        # I_w about the spin axis (paper)
  wheel_transverse_kgm2: 0.7
  hub_kgm2: 0.05

geometry:
  wheelbase_m: 2.40           # ≈ 2.39 derived from +8.3/−6.3 cm → +3.5° (Table I); 2.40 meets that static authority
  track_m: 1.56
  wheel_radius_m: 0.36        # paper
  com_height_static_m: 0.60   # whole-vehicle COM above flat ground at neutral static
  cog_forward_m: 0.0          # robustness variant: chassis COM moved forward of mid-wheelbase
  chassis_box_m: [3.2, 1.6, 0.4]   # collision box (length, width, height) for chassis contact
  chassis_box_offset_z_m: 0.1      # box centre above the chassis COM (underside 0.53 m up)

suspension:
  spring_rate_npm: 27600.0    # at the wheel: 1.50 Hz ride, static sag 110.5 mm (plausible ride: 1.2–1.8 Hz)
  damper_rate_nspm: 2100.0    # at the wheel: damping ratio 0.36
  element_length_m: 0.333     # neutral hydro-element reference length L0 (paper)
  stroke_ratio: 0.15          # ρ; the stroke-scaling study selects 0.10 / 0.15 / 0.20
  motion_ratio: 1.46          # wheel offset = ρ L0 (m_r u + p u²): calibrated to Table I's +8.3/−6.3 cm
  progressive_coeff: 0.20     # p above: +83 mm at u = +1, −63 mm at u = −1 for ρ = 0.15
  slew_per_s: 2.0             # element command rate limit (paper: 0 → 1 in 0.5 s)
  travel_bump_m: -0.15        # joint travel relative to the nominal static position
  travel_droop_m: 0.22
  stop_zone_m: 0.07           # progressive stops over the last 70 mm of travel (a prototype used 50)
  stop_coeff_npm2: 8.0e+6      # F_stop = c_stop · pen² − d_stop (pen / zone) q̇
  stop_damping_nspm: 5.0e+4    # d_stop: bump-stop damping at full penetration (symmetry, below the explicit limit m_unsprung / dt = 3.5e4..7e4)
  limit_force_n: 1.0e+7        # hard joint-limit force (1e7 is required: a weaker limit silently gives wrong results)

drivetrain:
  drive_torque_max_nm: 350.0      # per-wheel motor plateau in P0 (paper)
  brake_torque_max_nm: 1200.0     # per-wheel braking bound (speed gate, refusal stop)
  airborne_torque_max_nm: 1200.0  # τ_max, effective per-wheel airborne bound (paper)
  spin_guard_radps: 200.0         # operational spin guard (paper)
  certification_envelope_radps: 125.7
  hard_limit_radps: 221.2

physics:                      # effects beyond the rigid-body car (sim.physics; docs/platform.md
                              #   gives the physical basis and the source of each coefficient)
  aero:                       # cross-flow drag at the centre of pressure (body axes)
    enabled: true
    air_density_kgpm3: 1.2        # ISA sea level, 20 °C
    drag_area_x_m2: 1.17          # C_d 0.45 × frontal 2.6 m² (typical SUV / off-road car)
    drag_area_y_m2: 5.4           # C_d 0.9 × side 4.0 × 1.5 m (bluff body broadside)
    drag_area_z_m2: 7.2           # C_d 1.0 × plan 4.0 × 1.8 m (flat-plate-like cross-flow)
    centre_of_pressure_x_m: -0.10 # cross-flow centre of pressure 0.10 m aft of the chassis COM
  wheel_drag:                 # τ = −(T_c tanh(Ω/Ω_s) + c_v Ω) per wheel, reacting on the hub
    enabled: true
    coulomb_nm: 3.0               # bearing ≈ 0.5 + residual brake-pad drag ≈ 2.5 N·m
    viscous_nms: 0.02             # motor iron / windage loss, N·m per rad/s
    smoothing_radps: 0.5          # numerical: smooth Coulomb part through Ω = 0
  motor:                      # τ_env(Ω) = min(τ_peak, P / |Ω|), motoring quadrant only
    enabled: true
    peak_torque_nm: 1200.0        # = the paper's effective airborne bound τ_max
    peak_power_w: 70000.0         # per wheel: base speed 58.3 rad/s; 350 N·m left at the 200 rad/s guard
  tyre:                       # tyre contact force in place of the rigid wheel contact
    enabled: true
    stiffness_npm: 2.2e+5         # radial rate of a light-truck / off-road tyre at ≈ 2 bar
    progressive_npm2: 1.8e+6      # tangent rate doubles at 61 mm deflection
    damping_nspm: 400.0           # radial structural damping (wheel-hop damping ratio ≈ 0.06)
    bottoming_deflection_m: 0.12  # rim reaches the road (≈ 0.6 × a 0.2 m sidewall): rigid, inelastic rim contact
    longitudinal_stiffness_npm: 3.0e+5   # brush (tread + carcass) stiffness of the patch
    lateral_stiffness_npm: 1.5e+5
    tangential_damping_nspm: 1000.0

contact:
  friction: 1.0               # lateral friction on wheels and ground (Bullet multiplies them)

approach:                     # P0 speed controller and decision latch (paper Sec. III-C, IV)
  speed_gain_nm_per_mps: 1500.0   # proportional law per wheel
  t_act_s: 2.0
  a_brake_stop_mps2: 6.0
  a_brake_shape_mps2: 4.0
  d_margin_m: 2.0
  settle_s: 1.5               # start: this long at the target speed before the latch point
                              #   (ours; the placement transient has decayed: benchmarks/approach_settling.py)
  stop_speed_mps: 0.05        # a refusal counts as stopped below this forward speed
  stop_hold_s: 1.0            # STOP phase logged after standstill

run:
  control_dt_s: 0.01          # 100 Hz control
  liftoff_steps: 3            # liftoff: no wheel contact for ≥ 3 control steps
  post_contact_window_s: 2.0

controller_defaults:          # defaults for a run spec's controller.params (docs/platform.md, controllers)
  preset_u: [1.0, 1.0, -1.0, -1.0]   # nose-up preset, corners fl fr rl rr
  preset_scale: 1.0                  # screening: 0.5 / 0.75 / 1.0
  t_lead_s: 0.35
  t_act_s: null                      # latch lead time (s) of this arm; null: approach.t_act_s
  t_pulse_s: 0.12
  gamma_release: 0.5
  torque_split_front: 0.25           # torque bias: front share of drive torque on the ramp
  throttle_cut_m: 0.0                # pre-lip zero-throttle distance (screening 0 / 1 / 2 m)
  airborne_u: null                   # element command after liftoff; null holds the ground one
  landing_u: null                    # landing-end element command, from the apex through P2
                                     #   (overrides airborne_u there); null: none
  dart_gain_nm_per_radps: 3000.0     # K per wheel
  dart_t_min_s: 0.2
  gate_table: null                   # DART speed gate baseline table (docs/interfaces.md, run spec)
