#!/usr/bin/env bash
# A sweep as a Slurm job array: task K of N runs shard K/N and writes its own part file; merge the
# parts when every task is done. Submit from the repository's root:
#   sbatch --array=0-31 tools/sweep/slurm_array.sbatch scenarios/sweeps/million.yaml results/million.csv
#   build/bin/tillsim merge results/million.part-*-of-32.csv --out results/million.csv
# A task that was killed (time limit, preemption) continues where it stopped when resubmitted:
#   sbatch --array=7 tools/sweep/slurm_array.sbatch …   (the same N: SLURM_ARRAY_TASK_COUNT)
#SBATCH --job-name=tillsim-sweep
#SBATCH --cpus-per-task=2
#SBATCH --output=tillsim-sweep-%A_%a.log
set -euo pipefail
sweep=${1:?usage: sbatch --array=0-(N-1) slurm_array.sbatch SWEEP.yaml OUT.csv}
out=${2:?usage: sbatch --array=0-(N-1) slurm_array.sbatch SWEEP.yaml OUT.csv}
k=${SLURM_ARRAY_TASK_ID:?not in a Slurm array job}
n=${SLURM_ARRAY_TASK_COUNT:?not in a Slurm array job}
exec build/bin/tillsim sweep "$sweep" --out "$out" --shard "$k/$n" -j "${SLURM_CPUS_PER_TASK:-1}" --resume -q
