# Speed-ladder valley contrasts (paper Sec. V-C, Fig. 4): preset-minus-
# natural first-contact (landing) pitch, weighted across the speeds of speed_ladder_35.
# The paper does not state the weights; these are OUR reading of its numbers. With its
# per-speed medians m10 = +13.20, m11 = +2.85, m11.5 = -1.35, m12 = -3.00, m13 = +13.25 deg:
#   global = mean(valley 11.5, 12) - mean(flanks 10, 13)
#          = (-1.35 - 3.00)/2 - (13.20 + 13.25)/2 = -2.175 - 13.225 = -15.40 deg
#          (paper -14.93; next-best readings: mean(11, 11.5, 12) - mean(10, 13) = -13.73,
#          m12 - mean(10, 13) = -16.23, mean(11.5, 12) - mean(10, 11, 13) = -11.94);
#   local  = m12 - m11.5 = -3.00 + 1.35 = -1.65 deg, the adjacent comparison inside the
#          valley (paper -1.84; runner-up m11.5 - (m11 + m12)/2 = -1.28).
# The paper's contrast values differ from these by 0.2-0.5 deg, as expected if it took the
# median of per-pair contrast values rather than the contrast of medians; its global
# p = 1.86e-9 is 2 x 2^-30, the Holm factor 2 times the smallest exact Wilcoxon p over 30
# pair-level values, so it paired pair k of one speed with pair k of the others.
# Our statistic (docs/statistics.md, contrasts across conditions): effect sum of w_c x session-equal effect of
# speed c, per-speed two-level cluster bootstrap (speeds independent), exact one-sided
# Wilcoxon signed-rank over the 10 session tuples (session j of every speed), which is
# exact under H0: effect = 0 without assuming the per-speed effects; smallest attainable
# p = 2^-10, Holm bound 2 x 2^-10 = 0.00195. Confirmatory: the paper calls the contrasts
# prespecified and Holm-adjusts them.
family: speed_ladder_valley
description: >
  global and local valley contrasts of the preset's landing-pitch effect across the 35 deg
  ladder speeds
study: speed_ladder_35
contrasts:
  - id: sl_valley_global
    status: confirmatory
    conditions: {a35_v11_5: 0.5, a35_v12: 0.5, a35_v10: -0.5, a35_v13: -0.5}
    arm_a: preset
    arm_b: natural
    endpoint: first_contact_pitch_rad
    alternative: less
    gates: confirmatory
  - id: sl_valley_local
    status: confirmatory
    conditions: {a35_v12: 1, a35_v11_5: -1}
    arm_a: preset
    arm_b: natural
    endpoint: first_contact_pitch_rad
    alternative: less
    gates: confirmatory
