#!/bin/bash
# Calibration/Sweeps/sweep_array.sbatch: a terramechanics sweep as a Slurm job array, one shard per array task, and
# a merge job (sweep_merge.sbatch) that runs when every task has succeeded (--dependency=afterok). Docs/Sweeps.md.
#
#   bash Calibration/Sweeps/sweep_array.sbatch                 # submit: the array, then the dependent merge
#   SWEEP_DRY_RUN=1 bash Calibration/Sweeps/sweep_array.sbatch # print what would be submitted and what each task runs
#
# Settings from the environment (sbatch passes them on with --export=ALL):
#   SWEEP_SPEC     the sweep's JSON spec file (Calibration/Sweeps/example_spec.json)
#   SWEEP_SHARDS   number of array tasks = shards (16)
#   SWEEP_OUT      folder of the shards and the merged sweep.csv (out/sweep)
#   SWEEP_JOBS     threads per task, = --cpus-per-task (2)
#   TERRAMECHANICS the tool (Tools/Terramechanics/terramechanics, from the checkout the job starts in)
# The #SBATCH --array below is the default for a plain `sbatch sweep_array.sbatch`; the submit step gives
# --array=0-(SWEEP_SHARDS-1) on the command line, which takes precedence.
#SBATCH --job-name=acres-sweep
#SBATCH --array=0-15
#SBATCH --cpus-per-task=2
#SBATCH --time=02:00:00
#SBATCH --output=slurm-acres-sweep-%A_%a.log
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# Inside a Slurm task the script runs from the spool: the checkout is the folder the job was submitted from.
root=${SLURM_SUBMIT_DIR:-$(cd "$here/../.." && pwd)}
spec=${SWEEP_SPEC:-$root/Calibration/Sweeps/example_spec.json}
shards=${SWEEP_SHARDS:-16}
out=${SWEEP_OUT:-$root/out/sweep}
jobs=${SWEEP_JOBS:-2}
tool=${TERRAMECHANICS:-$root/Tools/Terramechanics/terramechanics}
dry=${SWEEP_DRY_RUN:-0}

case "$shards" in
  ''|*[!0-9]*) echo "sweep_array.sbatch: SWEEP_SHARDS = '$shards': must be a whole number 1 .. 10000" >&2; exit 2 ;;
esac
if [ "$shards" -lt 1 ] || [ "$shards" -gt 10000 ]; then
  echo "sweep_array.sbatch: SWEEP_SHARDS = $shards: must be 1 .. 10000" >&2; exit 2
fi
last=$((shards - 1))

# The command of array task I of N: shard I/N (every N-th point from point I).
task_command() {
  local i=$1 n=$2
  printf '%s sweep --spec %s --shard %s/%s --jobs %s --quiet --csv %s/shard_%s.csv\n' \
    "$tool" "$spec" "$i" "$n" "$jobs" "$out" "$i"
}

if [ -n "${SLURM_ARRAY_TASK_ID:-}" ]; then
  # One array task: its shard. SLURM_ARRAY_TASK_COUNT is the array's size (Slurm >= 18.08).
  n=${SLURM_ARRAY_TASK_COUNT:-$shards}
  mkdir -p "$out"
  echo "task $SLURM_ARRAY_TASK_ID of $n on $(hostname)"
  "$tool" sweep --spec "$spec" --shard "$SLURM_ARRAY_TASK_ID/$n" --jobs "$jobs" --csv "$out/shard_$SLURM_ARRAY_TASK_ID.csv"
  exit 0
fi

# Submit: the array, then the merge after every task succeeded.
submit_array=(sbatch --parsable --export=ALL,SWEEP_SHARDS="$shards" --array="0-$last" "$here/sweep_array.sbatch")
if [ "$dry" = 1 ]; then
  echo "dry run: $shards shards; the array's directive becomes  #SBATCH --array=0-$last"
  echo "submit: ${submit_array[*]}"
  for i in $(seq 0 "$last"); do
    echo "task $i: $(task_command "$i" "$shards")"
  done
  echo "submit: sbatch --parsable --export=ALL,SWEEP_SHARDS=$shards --dependency=afterok:ARRAY_JOB_ID $here/sweep_merge.sbatch"
  echo "merge: $tool sweep-merge --csv $out/sweep.csv $(for i in $(seq 0 "$last"); do printf '%s ' "$out/shard_$i.csv"; done)"
  exit 0
fi
command -v sbatch >/dev/null || { echo "sweep_array.sbatch: sbatch not found (Slurm: Debian slurm-client)" >&2; exit 1; }
mkdir -p "$out"
array_id=$("${submit_array[@]}")
array_id=${array_id%%;*}
merge_id=$(sbatch --parsable --export=ALL,SWEEP_SHARDS="$shards" --dependency="afterok:$array_id" "$here/sweep_merge.sbatch")
echo "submitted array job $array_id ($shards tasks) and merge job $merge_id; the result: $out/sweep.csv"
