#!/bin/bash
# Calibration/Sweeps/sweep_merge.sbatch: the merge of sweep_array.sbatch's shards, submitted by it with
# --dependency=afterok:ARRAY_JOB_ID so that it starts when every array task succeeded. Same settings.
#SBATCH --job-name=acres-sweep-merge
#SBATCH --cpus-per-task=1
#SBATCH --time=00:30:00
#SBATCH --output=slurm-acres-sweep-merge-%j.log
set -euo pipefail
root=${SLURM_SUBMIT_DIR:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}
shards=${SWEEP_SHARDS:-16}
out=${SWEEP_OUT:-$root/out/sweep}
tool=${TERRAMECHANICS:-$root/Tools/Terramechanics/terramechanics}
files=()
for i in $(seq 0 $((shards - 1))); do
  files+=("$out/shard_$i.csv")
done
"$tool" sweep-merge --csv "$out/sweep.csv" "${files[@]}"
