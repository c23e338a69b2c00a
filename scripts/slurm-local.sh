#!/usr/bin/env bash
# Starts or stops a one-node Slurm cluster on localhost for tests (root only).
# Usage: scripts/slurm-local.sh start DIR | stop DIR.  Daemons are stopped by their pid files.
set -euo pipefail
cmd=$1; dir=$(mkdir -p "$2" && cd "$2" && pwd)
conf=$dir/slurm.conf
case "$cmd" in
start)
  mkdir -p "$dir/spool" "$dir/state" /run/munge
  chown munge:munge /run/munge 2>/dev/null || true
  if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
    # munged runs as the munge user, so its pid file lives in its own run directory.
    runuser -u munge -- /usr/sbin/munged --pid-file=/run/munge/sizetopo-test.pid
    ln -sf /run/munge/sizetopo-test.pid "$dir/munged.pid"
    for i in $(seq 20); do munge -n 2>/dev/null | unmunge >/dev/null 2>&1 && break; sleep 0.2; done
  fi
  cpus=$(nproc); mem=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 / 2 ))
  cat > "$conf" <<CONF
ClusterName=sizetopo-test
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
ReturnToService=2
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
SlurmctldPort=16817
SlurmdPort=16818
NodeName=localhost CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
  /usr/sbin/slurmctld -f "$conf"
  /usr/sbin/slurmd -f "$conf" -N localhost
  export SLURM_CONF=$conf
  for i in $(seq 60); do
    sinfo -h -o %T 2>/dev/null | grep -qE '^idle' && { echo "$conf"; exit 0; }
    sleep 0.5
  done
  echo "slurm-local: cluster did not become idle (see $dir/*.log)" >&2; exit 1 ;;
stop)
  for d in slurmd slurmctld munged; do
    [ -f "$dir/$d.pid" ] && kill "$(cat "$dir/$d.pid")" 2>/dev/null || true
  done
  sleep 1 ;;
*) echo "usage: $0 start|stop DIR" >&2; exit 2 ;;
esac
