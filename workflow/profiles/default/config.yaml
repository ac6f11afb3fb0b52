# Local execution (`make run`): snakemake --workflow-profile workflow/profiles/default --cores 2
# Sessions are single-threaded PyBullet processes; two cores run two sessions at a time.
executor: local
scheduler: greedy
rerun-incomplete: true        # a killed session is recomputed, never taken as finished
show-failed-logs: true
printshellcmds: false
keep-going: false
latency-wait: 5
quiet: [host, reason]         # keep the progress lines ("n of m steps (x%) done"), and
                              # the job blocks, which carry a failed job's error and log
default-resources:
  mem_mb: 1000
  runtime: 10
