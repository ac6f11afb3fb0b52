# Integrity gate sets a contrast names (docs/interfaces.md, contrast spec), schema gates.schema.yaml.
gate_sets:
  confirmatory:              # every gate the paper requires of confirmatory evidence
    speed_match_tol_mps: 0.1
    timebase: true
    loso: true
    hard_limit_221_2: true
    complete_window: true
  descriptive:               # integrity only; descriptive rows never make a claim
    speed_match_tol_mps: 0.1
    timebase: true
    loso: false
    hard_limit_221_2: true
    complete_window: false
  audit:                     # guard ablation: the hard limit is the measured quantity, not a gate
    speed_match_tol_mps: 0.1
    timebase: true
    loso: false
    hard_limit_221_2: false
    complete_window: false
