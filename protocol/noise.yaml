# Injected nuisance (docs/protocol.md, seeds and nuisance), schema
# workflow/schemas/noise.schema.yaml.
# PyBullet is bit-deterministic: without these draws every repetition is a copy.
# session: drawn once per session; pair: drawn once per paired repetition and shared
# by every arm of the pair (common random numbers). Magnitudes follow a measured prototype
# of this platform: entry speed is the only nuisance that moves outcomes much; a pair-level
# sd of 0.03–0.05 m/s gave 0.5–0.8° first-contact spread.
models:
  standard:
    description: jump studies; session-level tyre, damper, mass, speed-controller bias
    session:
      friction_scale: {dist: normal, mean: 1.0, sd: 0.01}
      damper_scale: {dist: normal, mean: 1.0, sd: 0.01}
      mass_offset_kg: {dist: normal, mean: 0.0, sd: 5.0}
      speed_bias_mps: {dist: normal, mean: 0.0, sd: 0.02}
    pair:
      entry_speed_offset_mps: {dist: normal, mean: 0.0, sd: 0.04}
      start_offset_m: {dist: uniform, low: -0.5, high: 0.5}
  static:
    description: car settling in place (entry speed 0); no speed or start dispersion
    session:
      friction_scale: {dist: normal, mean: 1.0, sd: 0.01}
      damper_scale: {dist: normal, mean: 1.0, sd: 0.01}
      mass_offset_kg: {dist: normal, mean: 0.0, sd: 5.0}
      speed_bias_mps: {dist: constant, value: 0.0}
    pair:
      entry_speed_offset_mps: {dist: constant, value: 0.0}
      start_offset_m: {dist: constant, value: 0.0}
