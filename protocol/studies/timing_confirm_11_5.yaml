# Timing confirmation at 35 deg / 11.5 m/s (paper Sec. IV: the best and worst schedules of the
# sweep confirmed against neutral and static at N = 30). The paper's best and worst lead times
# (0.35 s confirmed, 0.15 s worst) are preregistered here rather than picked from this
# protocol's sweep: a data-dependent arm cannot be frozen before the sweep runs. 10 x 3.
study: timing_confirm_11_5
description: >
  35 deg tabletop, 11.5 m/s: natural, static preset, timed 0.35 s and timed 0.15 s; 10 sessions x 3 pairs.
seed: 2013
noise: standard
sessions: 10
pairs_per_session: 3
timeout_s: 30.0
physics_dt_s: 0.001
conditions:
  - {id: a35_v11_5, terrain: tabletop_35, entry_speed_mps: 11.5}
arms:
  - {id: natural, controller: neutral}
  - {id: static, controller: static_nose_up}
  - {id: timed_t035, controller: timed, params: {t_lead_s: 0.35}}
  - {id: timed_t015, controller: timed, params: {t_lead_s: 0.15}}
