# Workflow configuration, validated against workflow/schemas/config.schema.yaml.
# Override on the command line: snakemake ... --config protocol_profile=ci
protocol_profile: default
