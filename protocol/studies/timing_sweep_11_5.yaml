# Timing sweep at 35 deg / 11.5 m/s (paper Sec. IV: t_lead in {0.05 ... 0.55} s at N = 10,
# T_pulse 0.12 s, gamma_release 0.5): the timed preset (no airborne control) at six lead times,
# each an arm whose params set t_lead_s, with the natural jump and the static preset; 10
# sessions x 1 pair (N = 10). Screening: descriptive only.
study: timing_sweep_11_5
description: >
  35 deg tabletop, 11.5 m/s: natural, static preset and the timed preset at six lead times; 10 sessions x 1 pair.
seed: 2012
noise: standard
sessions: 10
pairs_per_session: 1
timeout_s: 30.0
physics_dt_s: 0.001
conditions:
  - {id: a35_v11_5, terrain: tabletop_35, entry_speed_mps: 11.5}
arms:
  - {id: natural, controller: neutral}
  - {id: static, controller: static_nose_up}
  - {id: timed_t005, controller: timed, params: {t_lead_s: 0.05}}
  - {id: timed_t015, controller: timed, params: {t_lead_s: 0.15}}
  - {id: timed_t025, controller: timed, params: {t_lead_s: 0.25}}
  - {id: timed_t035, controller: timed, params: {t_lead_s: 0.35}}
  - {id: timed_t045, controller: timed, params: {t_lead_s: 0.45}}
  - {id: timed_t055, controller: timed, params: {t_lead_s: 0.55}}
