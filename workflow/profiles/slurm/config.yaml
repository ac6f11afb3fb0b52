# Slurm execution (snakemake-executor-plugin-slurm):
#   snakemake --workflow-profile workflow/profiles/slurm
# Sessions are short (seconds to a few minutes) single-core jobs: they run in groups of
# `group-components` sessions per slurm job (each builds its spec, then simulates it), so the
# scheduler is not flooded with tiny jobs. The two site-specific fields are marked EDIT
# below (slurm_partition, slurm_account); nothing else needs changing (README, "Running on
# a cluster").
executor: slurm
scheduler: greedy             # the ILP scheduler buys nothing for a fan-out of equal sessions
jobs: 50                      # slurm jobs in flight at once
rerun-incomplete: true
show-failed-logs: true
latency-wait: 60              # shared file system lag on compute nodes
max-jobs-per-second: 5
max-status-checks-per-second: 1
retries: 1                    # one retry for a node failure; sessions are deterministic
default-resources:
  slurm_partition: "EDIT-partition"   # EDIT: the partition your sessions run in
  slurm_account: "EDIT-account"       # EDIT: the account charged (delete the line if none)
  mem_mb: 1000
  runtime: 10                 # minutes
  cpus_per_task: 1
# One group per study: a calibration study's sessions feed, through its run table and
# calibration tables, the specs of the selector studies it calibrates, so one group over
# all sessions would depend on itself (Snakemake refuses such a DAG).
groups:
  session: "sessions_{study}"
group-components:
  "sessions_{study}": 16      # 16 sessions per slurm job
set-resources:
  session:
    mem_mb: 1500
  run_table:
    mem_mb: 4000
    runtime: 30
  effects:
    mem_mb: 4000
    runtime: 30
