# What `make identify` executes: the preregistered identification of the platform against
# the paper's baseline arms (docs/identification.md). Its result is a candidate second
# platform; nothing here runs a preset, a selector or a contrast.
profile: identify
description: >
  Platform identification: the method protocol/identification/platform.yaml (Sobol search,
  local refinement, check of the best candidates under nuisance) on the baseline conditions.
identification: platform
studies: []
claims: []
