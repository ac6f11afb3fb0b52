$schema: "https://json-schema.org/draft/2020-12/schema"
title: protocol profile (protocol/profiles/<name>.yaml)
description: >
  A profile selects the studies and claim families that one `make run` executes.
  Its hash covers the shared protocol files plus exactly the files it selects.
type: object
additionalProperties: false
required: [profile, description, studies, claims]
if: {required: [identification]}
then:
  properties:
    studies: {maxItems: 0}
    claims: {maxItems: 0}
else:
  properties:
    studies: {minItems: 1}
properties:
  profile: {type: string, pattern: "^[a-z][a-z0-9_]*$", description: equals the file name}
  description: {type: string, minLength: 1}
  identification:
    description: >
      an identification profile (make identify): the method protocol/identification/<id>.yaml;
      it selects no study or claim family
    type: string
    pattern: "^[a-z][a-z0-9_]*$"
  studies:
    type: array
    uniqueItems: true
    items: {type: string, pattern: "^[a-z][a-z0-9_]*$"}
  claims:
    description: claim families (protocol/claims/<family>.yaml) analysed in this profile
    type: array
    uniqueItems: true
    items: {type: string, pattern: "^[a-z][a-z0-9_]*$"}
  replays:
    description: >
      runs re-simulated and drawn as a side-view frame strip (results/replays/; report
      section "Replays"): the listed arms of one pair of one session of a study condition
    type: array
    items:
      type: object
      additionalProperties: false
      required: [study, condition, arms, session, pair]
      properties:
        study: {type: string, pattern: "^[a-z][a-z0-9_]*$"}
        condition: {type: string, pattern: "^[a-z][a-z0-9_]*$"}
        arms:
          type: array
          minItems: 1
          uniqueItems: true
          items: {type: string, pattern: "^[a-z][a-z0-9_]*$"}
        session: {type: integer, minimum: 1}
        pair: {type: integer, minimum: 1}
