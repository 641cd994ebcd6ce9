#!/usr/bin/env bash
# A single-node Slurm on this machine, for the Slurm executor's tests and for trying it out:
#   scripts/slurm.sh start   install slurm-wlm and munge (Debian), write slurm.conf for this
#                            host, start munged, slurmctld and slurmd, wait for sinfo (idempotent)
#   scripts/slurm.sh stop    stop the three daemons
# The configuration is ours only where it says so: an /etc/slurm/slurm.conf without our
# marker line (a real cluster's) is never touched, and start refuses to go on.
# SPDX-License-Identifier: GPL-3.0-or-later
set -euo pipefail

conf=/etc/slurm/slurm.conf
marker="# written by proppant-harness scripts/slurm.sh"
state=/var/spool/slurm-harness
logs=/var/log/slurm-harness

# running NAME...: is one of them alive (a killed daemon can stay a zombie here, since PID 1
# of a container may not reap it: pgrep alone would count it)
running() {
  local pid
  for pid in $(pgrep -x "$(IFS='|'; echo "$*")"); do
    [ "$(awk '{ print $3 }' "/proc/$pid/stat" 2> /dev/null)" = Z ] || return 0
  done
  return 1
}

ours() { [ -f "$conf" ] && head -1 "$conf" | grep -qxF "$marker"; }

# stop_daemons NAME...: stop them and wait until they have exited
stop_daemons() {
  for d in "$@"; do
    pkill -x "$d" 2>/dev/null || true
  done
  for _ in $(seq 100); do
    running "$@" || return 0
    sleep 0.2
  done
  echo "slurm: $* still running after 20 s" >&2
  return 1
}

# One start or stop at a time (the tests' workers may both ask for the cluster at once:
# two apt-get installs or two daemon starts would collide)
exec 9> /var/lock/harness-slurm.lock
flock 9

case "${1:-}" in
  stop)
    ours || { echo "slurm: $conf is not ours; not stopping anything"; exit 0; }
    stop_daemons slurmd slurmctld munged
    echo "slurm: stopped"
    exit 0
    ;;
  start) ;;
  *) echo "usage: $0 start|stop" >&2; exit 2 ;;
esac

if ! command -v slurmctld > /dev/null || ! command -v munged > /dev/null; then
  echo "slurm: installing slurm-wlm and munge (Debian packages)"
  export DEBIAN_FRONTEND=noninteractive
  if ! apt-get install -y -q slurm-wlm munge > /tmp/harness-slurm-apt.log 2>&1; then
    apt-get update -q > /dev/null 2>&1 || true
    apt-get install -y -q slurm-wlm munge > /tmp/harness-slurm-apt.log 2>&1 || {
      tail -20 /tmp/harness-slurm-apt.log >&2
      echo "slurm: apt-get install slurm-wlm munge failed" >&2
      exit 1
    }
  fi
fi

if [ -f "$conf" ] && ! ours; then
  echo "slurm: $conf exists and was not written by the harness: use that cluster" >&2
  exit 1
fi

host=$(hostname -s)
cpus=$(nproc)
memory=$(awk '/MemTotal/ { print int($2 / 1024 * 0.9) }' /proc/meminfo)
mkdir -p "$state/ctld" "$state/d" "$logs" /etc/slurm
new=$(mktemp)
cat > "$new" <<CONF
$marker
# One node, this machine: ${cpus} CPUs, ${memory} MiB for jobs. No slurmdbd: finished jobs
# are kept in the job-completion file, which \`sacct --completion\` reads.
ClusterName=harness
SlurmctldHost=${host}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=${state}/ctld
SlurmdSpoolDir=${state}/d
SlurmctldPidFile=${state}/slurmctld.pid
SlurmdPidFile=${state}/slurmd.pid
SlurmctldLogFile=${logs}/slurmctld.log
SlurmdLogFile=${logs}/slurmd.log
# containers have no cgroup delegation: track processes by their parent
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
JobCompType=jobcomp/filetxt
JobCompLoc=${logs}/jobcomp.txt
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
# a finished job stays visible to scontrol for 10 minutes
MinJobAge=600
KillWait=5
NodeName=${host} CPUs=${cpus} RealMemory=${memory} State=UNKNOWN
# a job without --mem gets its share of the node, so that jobs run side by side
DefMemPerCPU=$((memory / cpus))
PartitionName=harness Nodes=${host} Default=YES MaxTime=INFINITE State=UP
CONF
if ! cmp -s "$new" "$conf" 2> /dev/null; then
  mv "$new" "$conf"
  chmod 644 "$conf"
  restart=true
else
  rm -f "$new"
  restart=false
fi

# munge: a key (the package makes one; make it if missing), then the daemon
if [ ! -s /etc/munge/munge.key ]; then
  mungekey --create --keyfile /etc/munge/munge.key 2> /dev/null \
    || dd if=/dev/urandom bs=1 count=1024 of=/etc/munge/munge.key 2> /dev/null
fi
chmod 400 /etc/munge/munge.key
mkdir -p /run/munge /var/log/munge /var/lib/munge
if ! running munged; then
  munged --force 9>&-
fi

if $restart; then
  stop_daemons slurmd slurmctld
fi
# (the daemons must not inherit the lock's descriptor: they would hold it for good)
running slurmctld || slurmctld 9>&-
running slurmd || slurmd 9>&-

for _ in $(seq 60); do
  # (a client waits long for a controller that is still starting: bound each call)
  if timeout 5 sinfo -h -o '%t' 2> /dev/null | grep -qE '^(idle|mix|alloc)'; then
    echo "slurm: up ($(timeout 5 sinfo -h -o '%P %D node(s) %c CPUs %t'))"
    exit 0
  fi
  timeout 5 scontrol update nodename="$host" state=resume > /dev/null 2>&1 || true
  sleep 0.5
done
echo "slurm: the node did not come up; see $logs/slurmctld.log and $logs/slurmd.log" >&2
timeout 5 sinfo >&2 || true
exit 1
