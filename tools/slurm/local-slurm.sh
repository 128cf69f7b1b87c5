#!/usr/bin/env bash
# A single-node Slurm on this machine, from Debian's packages (slurm-wlm, munge), for the sweep
# test and for trying tools/slurm/sweep.sbatch without a cluster: munged, slurmctld and slurmd as
# root, with a slurm.conf generated for this host in STATE_DIR (sockets, spool, logs, pid files
# all there, nothing under /etc or /run touched). `stop` ends only the daemons `start` started
# (by their pid files in STATE_DIR).
#   tools/slurm/local-slurm.sh start STATE_DIR    then: export SLURM_CONF=STATE_DIR/slurm.conf
#   tools/slurm/local-slurm.sh stop STATE_DIR
set -euo pipefail
cmd=${1:?usage: local-slurm.sh start|stop STATE_DIR}
state=$(realpath -m "${2:?usage: local-slurm.sh start|stop STATE_DIR}")

stop() {
  for d in slurmd slurmctld munged; do
    f="$state/$d.pid"
    [[ -f $f ]] || continue
    pid=$(cat "$f")
    # only the process that pid file names, and only if it is still that program
    if [[ -n $pid && -r /proc/$pid/comm && $(cat "/proc/$pid/comm") == "$d" ]]; then
      kill "$pid" 2>/dev/null || true
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -9 "$pid" 2>/dev/null || true
    fi
    rm -f "$f"
  done
}

if [[ $cmd == stop ]]; then stop; exit 0; fi
[[ $cmd == start ]] || { echo "usage: local-slurm.sh start|stop STATE_DIR" >&2; exit 2; }
for p in munged slurmctld slurmd sbatch; do
  command -v "$p" >/dev/null || { echo "local-slurm: $p is not installed (apt-get install slurm-wlm munge)" >&2; exit 1; }
done
[[ $(id -u) == 0 ]] || { echo "local-slurm: run as root (slurmd runs jobs as their users)" >&2; exit 1; }
mkdir -p "$state"/{munge,ctld,spool,log}
chmod 700 "$state/munge"
# a key of our own: /etc/munge's belongs to the system's munge, if any
[[ -f $state/munge/munge.key ]] || { dd if=/dev/urandom of="$state/munge/munge.key" bs=1024 count=1 status=none; chmod 400 "$state/munge/munge.key"; }
host=$(hostname -s)
cpus=$(nproc)
mem=$(awk '/MemTotal/ {print int($2 / 1024 * 0.9)}' /proc/meminfo)
# ports of our own, away from a system Slurm's 6817/6818
cat > "$state/slurm.conf" <<CONF
ClusterName=romie-local
SlurmctldHost=$host
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$state/munge/munge.socket
StateSaveLocation=$state/ctld
SlurmdSpoolDir=$state/spool
SlurmctldPidFile=$state/slurmctld.pid
SlurmdPidFile=$state/slurmd.pid
SlurmctldLogFile=$state/log/slurmctld.log
SlurmdLogFile=$state/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
SlurmdTimeout=60
MaxArraySize=100001
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
munged --force --socket="$state/munge/munge.socket" --key-file="$state/munge/munge.key" --pid-file="$state/munged.pid" \
  --log-file="$state/log/munged.log" --seed-file="$state/munge/munged.seed"
export SLURM_CONF=$state/slurm.conf
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
# up when the node answers as idle
for _ in $(seq 100); do
  if sinfo -h -N -o '%T' 2>/dev/null | grep -q idle; then echo "local-slurm: up (export SLURM_CONF=$SLURM_CONF)"; exit 0; fi
  sleep 0.2
done
echo "local-slurm: the node did not come up; logs in $state/log:" >&2
tail -n 20 "$state"/log/*.log >&2 || true
stop
exit 1
