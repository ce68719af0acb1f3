#!/usr/bin/env bash
# A one-node Slurm cluster of this machine, from Debian's packages (munge,
# slurmctld, slurmd), all in one folder: for trying `facestyler batch --slurm`
# and for its test and bench. Nothing outside DIR changes.
#
#   tools/slurm_local.sh start DIR    start munged, slurmctld and slurmd; waits until the node is idle
#   tools/slurm_local.sh stop DIR     stop them
#
# Then point Slurm's commands at it: export SLURM_CONF=DIR/slurm.conf
set -euo pipefail
action="${1:-}"
S="${2:-}"
[ -n "$S" ] && { [ "$action" = start ] || [ "$action" = stop ]; } || {
  echo "usage: tools/slurm_local.sh start|stop DIR" >&2
  exit 2
}
export PATH="$PATH:/usr/sbin"
S="$(mkdir -p "$S" && cd "$S" && pwd)"
export SLURM_CONF="$S/slurm.conf"

if [ "$action" = stop ]; then
  for p in slurmd slurmctld munged; do
    [ -f "$S/$p.pid" ] && kill "$(cat "$S/$p.pid")" 2> /dev/null || true
  done
  sleep 0.5
  exit 0
fi

for p in munged mungekey slurmctld slurmd sinfo; do
  command -v $p > /dev/null || { echo "slurm_local: $p is not installed (apt-get install slurm-wlm munge)" >&2; exit 1; }
done
mkdir -p "$S/state" "$S/spool" "$S/log"
[ -f "$S/munge.key" ] || mungekey -c -k "$S/munge.key"
chmod 600 "$S/munge.key"
# --force: the folder may be private (mode 0700), which munged otherwise refuses.
munged --force --socket="$S/munge.sock" --key-file="$S/munge.key" --log-file="$S/log/munged.log" \
  --pid-file="$S/munged.pid" --seed-file="$S/munged.seed" \
  || { echo "slurm_local: munged did not start: $(tail -3 "$S/log/munged.log")" >&2; exit 1; }
host=$(hostname -s)
user=$(id -un)
# Ports from the folder's name, so two clusters on one machine do not meet.
port=$((20000 + $(cksum <<< "$S" | cut -d' ' -f1) % 20000))
cat > "$S/slurm.conf" << EOF
ClusterName=facestyler-local
SlurmctldHost=$host(127.0.0.1)
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$S/munge.sock
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$S/state
SlurmdSpoolDir=$S/spool
SlurmctldPidFile=$S/slurmctld.pid
SlurmdPidFile=$S/slurmd.pid
SlurmctldLogFile=$S/log/slurmctld.log
SlurmdLogFile=$S/log/slurmd.log
ProctrackType=proctrack/pgid
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
MaxArraySize=10001
SchedulerParameters=sched_interval=1
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=local Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -c
slurmd
for _ in $(seq 1 150); do
  [ "$(sinfo -h -o %T 2> /dev/null)" = idle ] && { echo "slurm_local: one node ($host, $(nproc) CPUs) up; SLURM_CONF=$S/slurm.conf"; exit 0; }
  sleep 0.2
done
echo "slurm_local: the node did not come up:" >&2
sinfo >&2 || true
tail -5 "$S"/log/*.log >&2 || true
exit 1
