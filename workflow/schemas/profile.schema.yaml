$schema: "https://json-schema.org/draft/2020-12/schema"
title: protocol profile (protocol/profiles/<name>.yaml)
description: >
  A profile selects the studies and claim families that one `make run` executes.
  Its hash covers the shared protocol files plus exactly the files it selects.
type: object
additionalProperties: false
required: [profile, description, studies, claims]
properties:
  profile: {type: string, pattern: "^[a-z][a-z0-9_]*$", description: equals the file name}
  description: {type: string, minLength: 1}
  studies:
    type: array
    minItems: 1
    uniqueItems: true
    items: {type: string, pattern: "^[a-z][a-z0-9_]*$"}
  claims:
    description: claim families (protocol/claims/<family>.yaml) analysed in this profile
    type: array
    uniqueItems: true
    items: {type: string, pattern: "^[a-z][a-z0-9_]*$"}
