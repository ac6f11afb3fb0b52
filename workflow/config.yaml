# Workflow configuration, validated against workflow/schemas/config.schema.yaml.
# Override on the command line, e.g. the test protocol:
#   snakemake ... --config protocol_profile=ci protocol_dir=tests/protocol
protocol_profile: default
protocol_dir: protocol
