#!/usr/bin/env bash
# A single-node Slurm cluster on localhost, for testing the job scripts
# (tests/slurm_test.sh): root, no systemd, loopback only.
#
#   bash scripts/slurm/local_cluster.sh start DIR   # prints: export SLURM_CONF=DIR/slurm.conf
#   bash scripts/slurm/local_cluster.sh stop DIR
#
# start installs Debian's slurmctld, slurmd, slurm-client and munge when
# missing, creates a munge key and DIR/slurm.conf (one node, localhost, the
# machine's CPUs, partition "debug") with a DIR/cgroup.conf that lets slurmd
# start without a cgroup file system (containers), starts munged, slurmctld and slurmd
# directly and waits (at most 60 s) until the node is idle. The daemons'
# PIDs go to DIR/pids, logs to DIR/*.log. stop kills exactly those PIDs.
set -euo pipefail
action=${1:-}
dir=${2:-}
[ -n "$action" ] && [ -n "$dir" ] || { sed -n '2,/^set -e/p' "$0" | sed 's/^# \{0,1\}//;/^set -e/d' >&2; exit 2; }
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)

stop() {
  [ -f "$dir/pids" ] || return 0
  local pid
  for pid in $(tac "$dir/pids"); do
    kill "$pid" 2> /dev/null || true
  done
  for pid in $(cat "$dir/pids"); do
    for _ in $(seq 1 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2> /dev/null || true
  done
  rm -f "$dir/pids"
}

if [ "$action" = stop ]; then
  stop
  exit 0
fi
[ "$action" = start ] || { echo "local_cluster.sh: action must be start or stop, got '$action'" >&2; exit 2; }
[ "$(id -u)" -eq 0 ] || { echo "local_cluster.sh: must run as root (it starts munged, slurmctld and slurmd)" >&2; exit 1; }

missing=()
for tool in munged slurmctld slurmd sbatch; do
  command -v "$tool" > /dev/null 2>&1 || [ -x "/usr/sbin/$tool" ] || missing+=("$tool")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "local_cluster.sh: installing Debian's slurmctld slurmd slurm-client munge (missing: ${missing[*]})" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq > "$dir/apt.log" 2>&1 || true
  apt-get install -y -qq --no-install-recommends slurmctld slurmd slurm-client munge >> "$dir/apt.log" 2>&1 \
    || { echo "local_cluster.sh: apt-get install failed; see $dir/apt.log" >&2; exit 1; }
fi
export PATH=/usr/sbin:$PATH
stop  # a cluster left by an earlier start in DIR

# munge: a key, its directories, the daemon in the foreground in our hands.
mkdir -p /etc/munge /var/lib/munge /var/log/munge /run/munge
if [ ! -s /etc/munge/munge.key ]; then
  dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none
fi
chown -R root:root /etc/munge /var/lib/munge /var/log/munge /run/munge
chmod 0700 /etc/munge /var/lib/munge /var/log/munge
chmod 0755 /run/munge
chmod 0400 /etc/munge/munge.key
if munge -n 2> /dev/null | unmunge > /dev/null 2>&1; then
  echo "local_cluster.sh: using the munged already running" >&2
else
  # As root (--force), in the foreground, so that $! is munged itself.
  munged --foreground --force > "$dir/munged.log" 2>&1 &
  echo $! >> "$dir/pids"
  for _ in $(seq 1 50); do [ -S /run/munge/munge.socket.2 ] && break; sleep 0.1; done
fi
munge -n | unmunge > /dev/null || { echo "local_cluster.sh: munge does not work; see $dir/munged.log" >&2; stop; exit 1; }

cpus=$(nproc)
mkdir -p "$dir/state" "$dir/spool"
cat > "$dir/slurm.conf" <<CONF
ClusterName=gelnet-local
SlurmctldHost=localhost(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
MinJobAge=5
JobRequeue=1
MailProg=/bin/true
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
# cgroup.conf beside slurm.conf: the cgroup plugin named, not autodetected.
# slurmd 22.05 initialises its cgroup plugin even with proctrack/linuxproc
# and task/none, and autodetection stops it ("No filesystem mounted on
# /sys/fs/cgroup") in containers without a cgroup file system; the v1 plugin
# named explicitly loads without one and is never used by these plugins.
cat > "$dir/cgroup.conf" <<CONF
CgroupPlugin=cgroup/v1
CgroupAutomount=no
IgnoreSystemd=yes
CONF
export SLURM_CONF=$dir/slurm.conf
slurmctld -D -i -f "$SLURM_CONF" > "$dir/slurmctld.out" 2>&1 &
echo $! >> "$dir/pids"
sleep 1
slurmd -D -f "$SLURM_CONF" -N localhost > "$dir/slurmd.out" 2>&1 &
echo $! >> "$dir/pids"
for _ in $(seq 1 600); do
  state=$(sinfo -h -N -o %t 2> /dev/null | head -1 || true)
  case $state in idle*|mix*|alloc*) break ;; esac
  sleep 0.1
done
case ${state:-} in
  idle*|mix*|alloc*) ;;
  *) echo "local_cluster.sh: the node did not come up (state '${state:-none}'); see $dir/slurmctld.log, $dir/slurmd.log" >&2; stop; exit 1 ;;
esac
echo "local_cluster.sh: Slurm up on localhost ($cpus CPUs), daemons $(tr '\n' ' ' < "$dir/pids")" >&2
echo "export SLURM_CONF=$dir/slurm.conf"
