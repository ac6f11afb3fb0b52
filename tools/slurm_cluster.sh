#!/usr/bin/env bash
# A throwaway one-node SLURM cluster on this machine, for `make test-slurm`.
#
#   tools/slurm_cluster.sh start STATE_DIR   install (if missing) and start munged,
#                                            slurmctld and slurmd; config, logs, spool
#                                            and PID files all live in STATE_DIR
#   tools/slurm_cluster.sh stop STATE_DIR    stop every daemon this script started, by
#                                            the PIDs it recorded, and wait for them
#
# Facts this relies on (measured on Debian bookworm, Slurm 22.05): no systemd, so the
# daemons are started by hand; without accounting the executor plugin must poll with
# squeue, which only works while MinJobAge >= 3 x its initial status delay.
set -euo pipefail

cmd=${1:?usage: slurm_cluster.sh start|stop STATE_DIR}
state=$(realpath -m "${2:?usage: slurm_cluster.sh start|stop STATE_DIR}")

install_if_missing() {
  if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
    echo "slurm_cluster: installing slurm-wlm and munge from Debian" >&2
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends slurm-wlm munge >/dev/null
  fi
}

write_config() {
  local host cpus mem_mb
  host=$(hostname -s)
  cpus=$(nproc)
  mem_mb=$(awk '/MemAvailable/ {printf "%d", $2 * 0.9 / 1024}' /proc/meminfo)
  mkdir -p "$state"/{spool/ctld,spool/d,log,run}
  chmod 0755 "$state"   # munged refuses a socket path not traversable by all
  cat >"$state/slurm.conf" <<CONF
ClusterName=dartslocal
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=$state/spool/ctld
SlurmdSpoolDir=$state/spool/d
SlurmctldPidFile=$state/run/slurmctld.pid
SlurmdPidFile=$state/run/slurmd.pid
SlurmctldLogFile=$state/log/slurmctld.log
SlurmdLogFile=$state/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MinJobAge=300
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
ReturnToService=2
NodeName=$host CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
}

start() {
  install_if_missing
  write_config
  # munge: its own key and socket under STATE_DIR so nothing system-wide is touched
  install -d -o munge -g munge -m 0755 "$state/munge"
  install -d -o munge -g munge -m 0700 "$state/munge-key"
  if [ ! -f "$state/munge-key/munge.key" ]; then
    dd if=/dev/urandom of="$state/munge-key/munge.key" bs=1024 count=1 status=none
    chown munge:munge "$state/munge-key/munge.key"; chmod 0400 "$state/munge-key/munge.key"
  fi
  runuser -u munge -- /usr/sbin/munged --key-file="$state/munge-key/munge.key" \
    --socket="$state/munge/munge.socket" --pid-file="$state/munge/munged.pid" \
    --log-file="$state/munge/munged.log" --seed-file="$state/munge/munged.seed"
  export SLURM_CONF="$state/slurm.conf"
  # slurmctld, slurmd and every client reach munge through the socket named here
  printf 'AuthInfo=socket=%s\n' "$state/munge/munge.socket" >>"$state/slurm.conf"
  # Inside a job the executor plugin deletes every SLURM_* variable (SLURM_CONF too)
  # before it calls srun, so the job steps read the default /etc/slurm/slurm.conf. Link
  # ours there for the cluster's lifetime, never over a config this script did not make.
  if [ -e /etc/slurm/slurm.conf ] || [ -L /etc/slurm/slurm.conf ]; then
    if [ "$(readlink /etc/slurm/slurm.conf 2>/dev/null)" != "$state/slurm.conf" ]; then
      echo "slurm_cluster: /etc/slurm/slurm.conf exists and is not ours; not touching it" >&2
      return 1
    fi
  else
    mkdir -p /etc/slurm
    ln -s "$state/slurm.conf" /etc/slurm/slurm.conf
    touch "$state/run/etc-link"
  fi
  /usr/sbin/slurmctld -f "$state/slurm.conf"
  /usr/sbin/slurmd -f "$state/slurm.conf"
  for _ in $(seq 1 60); do
    if sinfo -h -o '%T' 2>/dev/null | grep -qE '^(idle|mixed|allocated)'; then
      echo "slurm_cluster: up (SLURM_CONF=$state/slurm.conf)" >&2
      return 0
    fi
    sleep 0.5
  done
  echo "slurm_cluster: node did not become idle; see $state/log" >&2
  sinfo >&2 || true
  return 1
}

stop_pidfile() {
  local f=$1 pid
  [ -f "$f" ] || return 0
  pid=$(cat "$f")
  if kill -0 "$pid" 2>/dev/null; then
    kill "$pid"
    for _ in $(seq 1 40); do kill -0 "$pid" 2>/dev/null || break; sleep 0.25; done
    kill -0 "$pid" 2>/dev/null && kill -9 "$pid"
  fi
  rm -f "$f"
}

stop() {
  stop_pidfile "$state/run/slurmd.pid"
  stop_pidfile "$state/run/slurmctld.pid"
  stop_pidfile "$state/munge/munged.pid"
  if [ -f "$state/run/etc-link" ] && [ "$(readlink /etc/slurm/slurm.conf)" = "$state/slurm.conf" ]; then
    rm -f /etc/slurm/slurm.conf "$state/run/etc-link"
  fi
}

case "$cmd" in
  start) start ;;
  stop) stop ;;
  *) echo "usage: slurm_cluster.sh start|stop STATE_DIR" >&2; exit 2 ;;
esac
