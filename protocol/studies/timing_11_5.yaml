# Confirmatory timing study at 35 deg / 11.5 m/s (paper Sec. V-C: 8 sessions, 0.35 s timing
# 23/24 vs 0/24 for the static preset under the post-touchdown criterion, Holm p = 0.0156 =
# 2 x 2/2^8, i.e. a family of two two-sided contrasts; the 0.15 s action 0/24, descriptive).
# The paper's "timing intervention" is the ground action alone (Sec. V-C studies the presets
# before the selector), so the arms fly without airborne control. Stage 2 (docs/protocol.md,
# located conditions): the same arms at the valley speed the ladder speed_ladder_35 locates
# (results/stage2.lock). 8 x 3 per condition.
study: timing_11_5
description: >
  35 deg tabletop, 11.5 m/s: static preset, timed 0.35 s, timed 0.15 s, post-touchdown; 8 sessions x 3 pairs.
seed: 2014
noise: standard
sessions: 8
pairs_per_session: 3
timeout_s: 30.0
physics_dt_s: 0.001
conditions:
  - {id: a35_v11_5, terrain: tabletop_35, entry_speed_mps: 11.5}
  - {id: located, located_from: speed_ladder_35}
arms:
  - {id: static, controller: static_nose_up}
  - {id: timed_t035, controller: timed, params: {t_lead_s: 0.35}}
  - {id: timed_t015, controller: timed, params: {t_lead_s: 0.15}}
