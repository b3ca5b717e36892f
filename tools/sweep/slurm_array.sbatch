#!/usr/bin/env bash
# A sweep as a Slurm job array: task K of N runs shard K/N and writes its own part file; merge the
# parts when every task is done. Submit from the repository's root:
#   sbatch --array=0-31 tools/sweep/slurm_array.sbatch scenarios/sweeps/million.yaml results/million.csv 32
#   build/bin/tillsim merge results/million.part-*-of-32.csv --out results/million.csv
# N (the third argument, default SLURM_ARRAY_TASK_MAX + 1) must stay the same when a killed task
# (time limit, preemption) is resubmitted alone; it then continues where it stopped:
#   sbatch --array=7 tools/sweep/slurm_array.sbatch scenarios/sweeps/million.yaml results/million.csv 32
#SBATCH --job-name=tillsim-sweep
#SBATCH --cpus-per-task=2
#SBATCH --output=tillsim-sweep-%A_%a.log
set -euo pipefail
sweep=${1:?usage: sbatch --array=0-(N-1) slurm_array.sbatch SWEEP.yaml OUT.csv [N]}
out=${2:?usage: sbatch --array=0-(N-1) slurm_array.sbatch SWEEP.yaml OUT.csv [N]}
k=${SLURM_ARRAY_TASK_ID:?not in a Slurm array job}
n=${3:-$(( ${SLURM_ARRAY_TASK_MAX:?not in a Slurm array job} + 1 ))}
exec build/bin/tillsim sweep "$sweep" --out "$out" --shard "$k/$n" -j "${SLURM_CPUS_PER_TASK:-1}" --resume -q
