# Selector timing: latch lead 2.0 versus 0.8 s (paper Table I "selector timing": prepare
# success 28/30 vs 21/30, the preset must finish before the fillet). The lead is the arm's
# controller.params.t_act_s in d_latch = max(v t_act, v^2/(2 a_brake,stop) + d_margin)
# (paper Sec. III-C), so both leads share every pair. The paper prepares the preset DART-S
# selected; in this simulator the tabletop calibration qualifies no preset (DART-S always
# falls back), so both arms force the static nose-up preset + DART, the same execution path
# after the latch. N = 30 (10 x 3), descriptive as in the paper's Table I.
study: selector_lead_35_13
description: >
  35 deg tabletop, 13 m/s: static preset + DART latched with a 2.0 s and a 0.8 s lead;
  preset finished before the fillet and post-touchdown success; 10 sessions x 3 pairs.
seed: 2031
noise: standard
sessions: 10
pairs_per_session: 3
timeout_s: 30.0
physics_dt_s: 0.001
conditions:
  - {id: a35_v13, terrain: tabletop_35, entry_speed_mps: 13.0}
arms:
  - {id: lead_2_0, controller: static_dart, params: {t_act_s: 2.0}}
  - {id: lead_0_8, controller: static_dart, params: {t_act_s: 0.8}}
