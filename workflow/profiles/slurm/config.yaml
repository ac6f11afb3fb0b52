# Slurm execution (snakemake-executor-plugin-slurm):
#   snakemake --workflow-profile workflow/profiles/slurm
# Sessions are short (seconds to a few minutes) single-core jobs: they run in groups of
# `group-components` sessions per slurm job, spec + simulation together, so the
# scheduler is not flooded with tiny jobs. Account and partition are site-specific:
# pass them as --default-resources slurm_account=... slurm_partition=... or edit below.
executor: slurm
jobs: 50                      # slurm jobs in flight at once
rerun-incomplete: true
show-failed-logs: true
latency-wait: 60              # shared file system lag on compute nodes
max-jobs-per-second: 5
max-status-checks-per-second: 1
retries: 1                    # one retry for a node failure; sessions are deterministic
default-resources:
  mem_mb: 1000
  runtime: 10                 # minutes
  cpus_per_task: 1
groups:
  session_spec: session_group
  session: session_group
group-components:
  session_group: 16           # 16 sessions (spec + sim pairs) per slurm job
set-resources:
  session:
    mem_mb: 1500
  run_table:
    mem_mb: 4000
    runtime: 30
  effects:
    mem_mb: 4000
    runtime: 30
