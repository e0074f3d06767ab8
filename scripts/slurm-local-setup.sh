#!/usr/bin/env bash
# A one-node Slurm on this machine, from Debian's slurm-wlm, to try scripts/slurm-sweep.sh for
# real (not part of the tests; run as root; it writes /etc/slurm/slurm.conf, so not on a machine
# that is already in a cluster). It starts munged, slurmctld and slurmd in the background
# (without systemd, so it also works in a container) and waits until the node is idle.
#   scripts/slurm-local-setup.sh          # set up and start
#   scripts/slurm-local-setup.sh stop     # stop the three daemons it started
set -euo pipefail
[ "$(id -u)" -eq 0 ] || { echo "$0: run as root" >&2; exit 1; }
state=/var/lib/qnav-slurm
if [ "${1:-}" = "stop" ]; then
  for daemon in slurmd slurmctld munged; do
    [ -f "$state/$daemon.pid" ] && kill "$(cat "$state/$daemon.pid")" 2>/dev/null || true
  done
  exit 0
fi
if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends slurm-wlm munge
fi
mkdir -p "$state/spool/ctld" "$state/spool/d" /run/munge /var/log/munge
node="$(hostname -s)"
cpus="$(nproc)"
memory_mb="$(awk '/MemTotal/ { print int($2 / 1024 * 0.9) }' /proc/meminfo)"
cat > /etc/slurm/slurm.conf <<CONF
# Written by QNav's scripts/slurm-local-setup.sh: one node, this machine.
ClusterName=qnav-local
SlurmctldHost=$node
SlurmUser=root
AuthType=auth/munge
StateSaveLocation=$state/spool/ctld
SlurmdSpoolDir=$state/spool/d
SlurmctldPidFile=$state/slurmctld.pid
SlurmdPidFile=$state/slurmd.pid
SlurmctldLogFile=$state/slurmctld.log
SlurmdLogFile=$state/slurmd.log
# No cgroups (a container may have none to give): plain process tracking, no task binding.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
NodeName=$node CPUs=$cpus RealMemory=$memory_mb State=UNKNOWN
PartitionName=local Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
# munge: a key of its own when there is none.
[ -s /etc/munge/munge.key ] || dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none
chown munge:munge /etc/munge/munge.key /run/munge /var/log/munge 2>/dev/null || true
chmod 400 /etc/munge/munge.key
if ! pgrep -x munged >/dev/null; then
  runuser -u munge -- /usr/sbin/munged --pid-file=/run/munge/munged.pid || /usr/sbin/munged --force
  cp /run/munge/munged.pid "$state/munged.pid" 2>/dev/null || true
fi
pgrep -x slurmctld >/dev/null || /usr/sbin/slurmctld
pgrep -x slurmd >/dev/null || /usr/sbin/slurmd
for _ in $(seq 1 30); do
  if sinfo -h -o '%T' 2>/dev/null | grep -qx idle; then
    sinfo
    echo "slurm-local-setup: one node ($node, $cpus CPUs) idle; try scripts/slurm-sweep.sh"
    exit 0
  fi
  sleep 1
done
echo "$0: the node did not become idle; see $state/slurmctld.log and $state/slurmd.log" >&2
sinfo >&2 || true
exit 1
