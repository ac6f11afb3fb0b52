#!/usr/bin/env bash
# `make test-slurm`: start a throwaway one-node SLURM cluster, run the slurm tests
# (the ci protocol through --executor slurm, compared with a local run), stop every
# daemon this started by PID whether the tests pass or fail, and fail if any SLURM or
# munge process of this cluster outlives the stop.
set -uo pipefail
cd "$(dirname "$0")/.."
state=$(mktemp -d /tmp/dart-s-slurm.XXXXXX)
finish() {
  local rc=$?
  tools/slurm_cluster.sh stop "$state"
  sleep 1
  if pgrep -f "$state" >/dev/null || pgrep -x slurmstepd >/dev/null; then
    echo "test_slurm: processes of this cluster survived the stop:" >&2
    pgrep -af "$state|slurmstepd" >&2
    rc=1
  fi
  rm -rf "$state"
  exit "$rc"
}
trap finish EXIT
tools/slurm_cluster.sh start "$state" || exit 1
export SLURM_CONF="$state/slurm.conf"
.venv/bin/pytest -m slurm tests/slurm -p no:cacheprovider "$@"
