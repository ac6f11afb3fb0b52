# Lead 2.0 s versus 0.8 s: preset finished before the fillet (the paper's prepare
# success) and post-touchdown success, two-sided, descriptive (paper Table I).
family: selector_lead
description: a longer latch lead lets the preset finish before the fillet more often
study: selector_lead_35_13
contrasts:
  - {id: ld_prepared_lead_2_0_vs_0_8, status: descriptive, condition: a35_v13, arm_a: lead_2_0,
     arm_b: lead_0_8, endpoint: preset_done_before_fillet, alternative: two-sided,
     gates: descriptive}
  - {id: ld_ok_lead_2_0_vs_0_8, status: descriptive, condition: a35_v13, arm_a: lead_2_0,
     arm_b: lead_0_8, endpoint: post_touchdown_ok, alternative: two-sided, gates: descriptive}
