"""Print the job graph of a Snakemake dry run as JSON, built with ``snakemake.api``.

    python tests/workflow/dag_jobs.py <workdir> [--snakefile FILE] key=value ...

Each ``key=value`` is a ``--config`` entry (e.g. ``protocol_profile=ci``); ``--snakefile``
names the workflow relative to ``workdir`` (default ``Snakefile``; ``workflow/identify.smk``
for make identify). Output: one
JSON object ``{"jobs": [{"rule": ..., "wildcards": {...}}, ...]}``, every job of the DAG
of the default target (``forceall``: independent of what ``results/`` already holds). No
job runs. A script, run in a subprocess by tests/workflow/test_dag.py: the API changes the
working directory and sets up Snakemake's global logger, and the Snakefile loads the
protocol of the working directory, none of which should leak into the test process.
"""

import json
import sys
from pathlib import Path

from snakemake.api import SnakemakeApi
from snakemake.settings.enums import Quietness
from snakemake.settings.types import ConfigSettings, DAGSettings, OutputSettings, ResourceSettings


def dag_jobs(workdir: Path, config: dict[str, str], snakefile: str = "Snakefile"
             ) -> list[dict]:
    """Every job of the dry run's DAG: its rule and wildcards, in a stable order."""
    # quiet rules and progress: the dry run stops after the DAG's statistics (workflow.py)
    output = OutputSettings(quiet={Quietness.RULES, Quietness.PROGRESS})
    with SnakemakeApi(output) as api:
        workflow_api = api.workflow(
            resource_settings=ResourceSettings(cores=1),
            config_settings=ConfigSettings(config=config),
            snakefile=workdir / snakefile,
            workdir=workdir,
        )
        dag_api = workflow_api.dag(DAGSettings(forceall=True))
        dag_api.execute_workflow(executor="dryrun")
        # The API has no public accessor for the built DAG; the workflow holds it.
        dag = workflow_api._workflow.dag
        jobs = [{"rule": job.rule.name, "wildcards": dict(job.wildcards)} for job in dag.jobs]
    return sorted(jobs, key=lambda j: (j["rule"], sorted(j["wildcards"].items())))


def main(argv: list[str]) -> None:
    workdir = Path(argv[0]).resolve()
    rest = argv[1:]
    snakefile = "Snakefile"
    if rest[:1] == ["--snakefile"]:
        snakefile, rest = rest[1], rest[2:]
    config = dict(arg.split("=", 1) for arg in rest)
    jobs = dag_jobs(workdir, config, snakefile)
    sys.stdout.flush()
    print("\n" + json.dumps({"jobs": jobs}))


if __name__ == "__main__":
    main(sys.argv[1:])
