"""Platform identification (docs/identification.md): `make identify`.

    snakemake -s workflow/identify.smk --workflow-profile workflow/profiles/default \
        --cores 2 --config protocol_profile=identify

The identification profile is loaded, validated and checked against protocol/prereg.lock
when this file is parsed, like the study workflow's (workflow/rules/protocol.smk); a
profile that runs studies is refused here, and an identification profile by the study
workflow (Snakefile).
"""

import sys
from pathlib import Path

from snakemake.utils import min_version, validate

min_version("9.0")

# The packages live at the repository root, the parent of this file's directory (the study
# workflow's Snakefile sits there, which puts it on the path by itself).
sys.path.insert(0, str(Path(workflow.basedir).parent))


configfile: "workflow/config.yaml"


validate(config, "schemas/config.schema.yaml")


include: "rules/common.smk"
include: "rules/protocol.smk"

if PROTOCOL.identification is None:
    raise WorkflowError(f"profile '{PROFILE}' runs studies, not an identification: "
                        "use make run (the Snakefile)")

METHOD = PROTOCOL.identification


include: "rules/identify.smk"


rule all:
    """The report and every record of the identification, then the verification of the
    whole result set (pipeline.records.verify.check_result_set)."""
    default_target: True
    localrule: True
    input:
        layout.IDENTIFY_REPORT,
        expected_records(PROTOCOL),
    params:
        python=PYTHON,
        profile=PROFILE,
        protocol_dir=PROTOCOL_DIR,
    log:
        log_file("verify", PROFILE),
    shell:
        "{params.python} -m pipeline --protocol-dir {params.protocol_dir}"
        " verify --profile {params.profile} 2>&1 | tee {log}"
