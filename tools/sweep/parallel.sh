#!/usr/bin/env bash
# A sweep as N shards run by GNU parallel (on this machine, or others with --sshlogin), then merged.
#   tools/sweep/parallel.sh SWEEP.yaml OUT.csv N [parallel options…]
# parallel's --joblog records each shard's exit value; a rerun with --resume-failed reruns the
# failed shards only, and each of them continues from its .partial file (tillsim sweep --resume).
set -euo pipefail
sweep=${1:?usage: parallel.sh SWEEP.yaml OUT.csv N [parallel options]}
out=${2:?usage: parallel.sh SWEEP.yaml OUT.csv N [parallel options]}
n=${3:?usage: parallel.sh SWEEP.yaml OUT.csv N [parallel options]}
shift 3
tillsim=${TILLSIM:-build/bin/tillsim}
base=${out%.*}
ext=${out##*.}
parallel --will-cite --halt never --joblog "$base.joblog" "$@" \
  "$tillsim" sweep "$sweep" --out "$out" --shard {}/"$n" -j 1 --resume -q ::: $(seq 0 $((n - 1)))
parts=()
for k in $(seq 0 $((n - 1))); do parts+=("$base.part-$k-of-$n.$ext"); done
"$tillsim" merge "${parts[@]}" --out "$out"
