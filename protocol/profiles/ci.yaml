# Tiny profile for the workflow tests and CI: every stage, a few seconds of simulation.
profile: ci
description: two sessions x one pair of short flat-ground settle runs and of a small jump
studies: [ci_static, ci_jump]
claims: [ci_static, ci_jump]
