#!/bin/bash
# Calibration/Sweeps/slurm_local_test.sh: starts a single-node Slurm (Debian slurm-wlm 22.05 with munge) in a
# scratch folder, runs sweep_array.sbatch through it (3 array tasks and the dependent merge job), checks the merged
# file against the unsharded sweep byte for byte, and stops the daemons it started. Needs root (munged and slurmd
# run as root here) and the packages slurm-wlm and munge. Exit 0: passed; 1: failed; 77: Slurm cannot start here
# (the reason is printed). Used by .ci/run; Docs/Sweeps.md.
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
tool=${TERRAMECHANICS:-$root/Tools/Terramechanics/terramechanics}
skip() { echo "slurm_local_test: cannot start Slurm here: $*"; exit 77; }
for p in munged slurmctld slurmd sbatch squeue; do
  command -v "$p" >/dev/null || skip "$p is missing (apt-get install slurm-wlm munge)"
done
[ "$(id -u)" = 0 ] || skip "needs root (munged and slurmd)"
[ -x "$tool" ] || { echo "slurm_local_test: $tool not built"; exit 1; }

work=$(mktemp -d /tmp/acres-slurm.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  wait 2>/dev/null
  # The daemons may still write their state as they stop: try again for a few seconds.
  for _ in 1 2 3 4 5; do rm -rf "$work" 2>/dev/null && break; sleep 1; done
}
trap cleanup EXIT
mkdir -p "$work/munge" "$work/state" "$work/spool" "$work/log" "$work/out"
chmod 700 "$work/munge"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge/munge.key"
munged --force --key-file="$work/munge/munge.key" --socket="$work/munge/munge.socket" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/log/munged.log" --seed-file="$work/munge/seed" \
  || skip "munged does not start: $(tail -2 "$work/log/munged.log" 2>/dev/null)"
pids+=("$(cat "$work/munge/munged.pid")")

host=$(hostname -s)
cpus=$(nproc)
cat > "$work/slurm.conf" <<CONF
ClusterName=acres
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$work/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
SlurmctldPort=16817
SlurmdPort=16818
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf
slurmctld -f "$SLURM_CONF" || skip "slurmctld does not start: $(tail -3 "$work/log/slurmctld.log" 2>/dev/null)"
sleep 1
slurmd -f "$SLURM_CONF" || skip "slurmd does not start: $(tail -3 "$work/log/slurmd.log" 2>/dev/null)"
sleep 1
for f in slurmctld slurmd; do [ -f "$work/$f.pid" ] && pids+=("$(cat "$work/$f.pid")"); done
for i in $(seq 1 30); do
  sinfo -h -o %T 2>/dev/null | grep -q idle && break
  sleep 1
done
sinfo -h -o %T 2>/dev/null | grep -q idle \
  || skip "the node does not come up: $(sinfo 2>&1 | tail -2); $(tail -3 "$work/log/slurmd.log" 2>/dev/null)"

spec=$work/spec.json
echo '{"class": ["loam", "clay"], "condition": ["firm", "wet"], "slips": [0.1, 0.2, 0.3]}' > "$spec"
cd "$work/out"
SWEEP_SPEC=$spec SWEEP_SHARDS=3 SWEEP_OUT=$work/out SWEEP_JOBS=1 TERRAMECHANICS=$tool \
  bash "$root/Calibration/Sweeps/sweep_array.sbatch" || { echo "slurm_local_test: submission failed"; exit 1; }
for i in $(seq 1 300); do
  [ -z "$(squeue -h 2>/dev/null)" ] && break
  sleep 1
done
[ -z "$(squeue -h 2>/dev/null)" ] || { echo "slurm_local_test: jobs still queued after 300 s"; squeue; exit 1; }
[ -f "$work/out/sweep.csv" ] || { echo "slurm_local_test: no merged sweep.csv"; cat "$work/out"/slurm-*.log; exit 1; }
"$tool" sweep --spec "$spec" --quiet --csv "$work/unsharded.csv" >/dev/null
if cmp "$work/out/sweep.csv" "$work/unsharded.csv"; then
  echo "slurm_local_test: the array's merge equals the unsharded sweep ($(grep -vc '^#' "$work/unsharded.csv") lines)"
  exit 0
fi
echo "slurm_local_test: the merge differs from the unsharded sweep"
exit 1
