# The ci test profile of make identify (tests/workflow/test_identify.py).
profile: identify_ci
description: >
  Test identification: the method tests/protocol/identification/ci_identify.yaml.
identification: ci_identify
studies: []
claims: []
