#!/usr/bin/env bash
# A single-node Slurm on this machine, for the Slurm executor's tests and for trying it out:
#   scripts/slurm.sh start   install slurm-wlm, slurmdbd, munge and mariadb-server (Debian), write
#                            slurm.conf and slurmdbd.conf for this host, start munged, a private
#                            MariaDB for job accounting, slurmdbd, slurmctld and slurmd, wait for
#                            sinfo (idempotent)
#   scripts/slurm.sh stop    stop those daemons
# The configuration is ours only where it says so: an /etc/slurm/slurm.conf without our
# marker line (a real cluster's) is never touched, and start refuses to go on.
# SPDX-License-Identifier: GPL-3.0-or-later
set -euo pipefail

conf=/etc/slurm/slurm.conf
dbdconf=/etc/slurm/slurmdbd.conf
marker="# written by proppant-harness scripts/slurm.sh"
state=/var/spool/slurm-harness
logs=/var/log/slurm-harness
# The accounting database: a MariaDB instance of our own (its data, socket and port), so that a
# system MariaDB, if any, is left alone; slurmdbd reaches it over TCP on the loopback
db=$state/mariadb
dbrun=$state/mariadb-run
dbport=16033

# running NAME...: is one of them alive (a killed daemon can stay a zombie here, since PID 1
# of a container may not reap it: pgrep alone would count it)
running() {
  local name pid
  for name in "$@"; do
    for pid in $(pgrep -x "$name"); do
      [ "$(awk '{ print $3 }' "/proc/$pid/stat" 2> /dev/null)" = Z ] || return 0
    done
  done
  return 1
}

ours() { [ -f "$conf" ] && head -1 "$conf" | grep -qxF "$marker"; }

db_up() { mariadb-admin --no-defaults --socket="$dbrun/mysqld.sock" ping > /dev/null 2>&1; }

stop_db() {
  local pid
  [ -s "$dbrun/mysqld.pid" ] || return 0
  pid=$(cat "$dbrun/mysqld.pid")
  kill "$pid" 2> /dev/null || true
  for _ in $(seq 100); do
    # (gone, or a zombie nobody reaps)
    [ "$(awk '{ print $3 }' "/proc/$pid/stat" 2> /dev/null || echo Z)" = Z ] && return 0
    sleep 0.2
  done
  echo "slurm: the accounting MariaDB still running after 20 s" >&2
  return 1
}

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

# install_conf NEW TARGET MODE: move NEW over TARGET if they differ; true if it changed
install_conf() {
  if cmp -s "$1" "$2" 2> /dev/null; then
    rm -f "$1"
    return 1
  fi
  mv "$1" "$2"
  chmod "$3" "$2"
}

# One start or stop at a time (the tests' workers may both ask for the cluster at once:
# two apt-get installs or two daemon starts would collide)
exec 9> /var/lock/harness-slurm.lock
flock 9

case "${1:-}" in
  stop)
    ours || { echo "slurm: $conf is not ours; not stopping anything"; exit 0; }
    stop_daemons slurmd slurmctld slurmdbd munged
    stop_db
    echo "slurm: stopped"
    exit 0
    ;;
  start) ;;
  *) echo "usage: $0 start|stop" >&2; exit 2 ;;
esac

packages="slurm-wlm slurmdbd munge mariadb-server"
for command in slurmctld slurmdbd munged mariadbd; do
  command -v $command > /dev/null || missing=yes
done
if [ -n "${missing:-}" ]; then
  echo "slurm: installing $packages (Debian packages)"
  export DEBIAN_FRONTEND=noninteractive
  if ! apt-get install -y -q $packages > /tmp/harness-slurm-apt.log 2>&1; then
    apt-get update -q > /dev/null 2>&1 || true
    apt-get install -y -q $packages > /tmp/harness-slurm-apt.log 2>&1 || {
      tail -20 /tmp/harness-slurm-apt.log >&2
      echo "slurm: apt-get install $packages failed" >&2
      exit 1
    }
  fi
fi

if [ -f "$conf" ] && ! ours; then
  echo "slurm: $conf exists and was not written by the harness: use that cluster" >&2
  exit 1
fi
if [ -f "$dbdconf" ] && ! head -1 "$dbdconf" | grep -qxF "$marker"; then
  echo "slurm: $dbdconf exists and was not written by the harness: use that cluster" >&2
  exit 1
fi

host=$(hostname -s)
cpus=$(nproc)
memory=$(awk '/MemTotal/ { print int($2 / 1024 * 0.9) }' /proc/meminfo)
mkdir -p "$state/ctld" "$state/d" "$logs" /etc/slurm
new=$(mktemp)
cat > "$new" <<CONF
$marker
# One node, this machine: ${cpus} CPUs, ${memory} MiB for jobs. Finished jobs are in
# slurmdbd's accounting (\`sacct\`) and in the job-completion file (\`sacct --completion\`).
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
AccountingStorageType=accounting_storage/slurmdbd
AccountingStorageHost=localhost
JobAcctGatherType=jobacct_gather/none
# a finished job stays visible to scontrol for 10 minutes
MinJobAge=600
KillWait=5
NodeName=${host} CPUs=${cpus} RealMemory=${memory} State=UNKNOWN
# a job without --mem gets its share of the node, so that jobs run side by side
DefMemPerCPU=$((memory / cpus))
PartitionName=harness Nodes=${host} Default=YES MaxTime=INFINITE State=UP
CONF
restart=false
install_conf "$new" "$conf" 644 && restart=true

# The accounting database's password: made once, kept where only root reads it
password_file=$state/mariadb-password
if [ ! -s "$password_file" ]; then
  (umask 077; head -c 18 /dev/urandom | base64 | tr -d '/+=' > "$password_file")
fi
password=$(cat "$password_file")
new=$(mktemp)
cat > "$new" <<CONF
$marker
# slurmdbd for the single-node cluster: job accounting in a MariaDB of our own
# (${db}, 127.0.0.1:${dbport}), so that plain \`sacct\` lists the jobs
AuthType=auth/munge
DbdHost=localhost
SlurmUser=root
PidFile=${state}/slurmdbd.pid
LogFile=${logs}/slurmdbd.log
StorageType=accounting_storage/mysql
StorageHost=127.0.0.1
StoragePort=${dbport}
StorageUser=slurm
StoragePass=${password}
StorageLoc=slurm_acct_db
CONF
restart_dbd=false
install_conf "$new" "$dbdconf" 600 && restart_dbd=true

# munge: a key (the package makes one; make it if missing), then the daemon
if [ ! -s /etc/munge/munge.key ]; then
  mungekey --create --keyfile /etc/munge/munge.key 2> /dev/null \
    || dd if=/dev/urandom bs=1 count=1024 of=/etc/munge/munge.key 2> /dev/null
fi
chmod 400 /etc/munge/munge.key
mkdir -p /run/munge /var/log/munge /var/lib/munge
if ! running munged; then
  munged --force 9>&- 2>> "$logs/munged.log"
fi

# MariaDB: a data directory of our own, made once; the server on the loopback only
mkdir -p "$dbrun"
chown mysql:mysql "$dbrun"
if [ ! -d "$db/mysql" ]; then
  rm -rf "$db"
  mkdir -p "$db"
  chown mysql:mysql "$db"
  mariadb-install-db --no-defaults --user=mysql --datadir="$db" --skip-test-db \
    --auth-root-authentication-method=socket > "$logs/mariadb-install.log" 2>&1 || {
    tail -20 "$logs/mariadb-install.log" >&2
    echo "slurm: mariadb-install-db failed" >&2
    exit 1
  }
fi
if ! db_up; then
  mariadbd --no-defaults --user=mysql --datadir="$db" --socket="$dbrun/mysqld.sock" \
    --pid-file="$dbrun/mysqld.pid" --bind-address=127.0.0.1 --port="$dbport" \
    --log-error="$dbrun/mariadb.log" > /dev/null 2>&1 9>&- &
  for _ in $(seq 100); do
    db_up && break
    sleep 0.2
  done
  db_up || { echo "slurm: MariaDB did not start; see $dbrun/mariadb.log" >&2; exit 1; }
fi
mariadb --no-defaults --socket="$dbrun/mysqld.sock" <<SQL
CREATE USER IF NOT EXISTS 'slurm'@'127.0.0.1' IDENTIFIED BY '${password}';
ALTER USER 'slurm'@'127.0.0.1' IDENTIFIED BY '${password}';
GRANT ALL ON slurm_acct_db.* TO 'slurm'@'127.0.0.1';
SQL

# slurmdbd, then the cluster in its database (before slurmctld registers with it)
if $restart_dbd; then
  stop_daemons slurmdbd
fi
running slurmdbd || slurmdbd 9>&-
for _ in $(seq 60); do
  timeout 5 sacctmgr -n -P list cluster format=cluster > /dev/null 2>&1 && break
  sleep 0.5
done
if ! timeout 5 sacctmgr -n -P list cluster format=cluster 2> /dev/null | grep -qx harness; then
  timeout 10 sacctmgr -i add cluster harness > /dev/null || {
    echo "slurm: slurmdbd is not answering; see $logs/slurmdbd.log" >&2
    exit 1
  }
  restart=true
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
