#!/usr/bin/env bash
# Writes the outputs of every shipped scenario and of the paper's tables and figures into OUT, the
# way a user gets them: the fixture in tests/outputs/expected/ is this script's output, and the
# outputs test runs it again and compares byte for byte. Record after an intended change with
#   tests/outputs/generate.sh build/bin/tillsim tests/outputs/expected
# and say in the commit what changed and why.
# Usage: generate.sh TILLSIM OUT   (run from anywhere; paths inside the outputs are relative to the
# repository's root, so the fixture does not depend on where the checkout is)
set -euo pipefail
tillsim=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
out=$2
mkdir -p "$out"
out=$(cd "$out" && pwd)
cd "$(dirname "$0")/../.."

# Each shipped scenario: the files of --out and the readable summary.
mkdir -p "$out/run"
for f in scenarios/paper/*.yaml scenarios/examples/*.yaml; do
  n=$(basename "$(dirname "$f")")_$(basename "$f" .yaml)
  rc=0
  "$tillsim" run "$f" --out "$out/run/$n" > "$out/run/$n.txt" 2>&1 || rc=$?
  echo "exit $rc" >> "$out/run/$n.txt"
  sed -i "s|$out/|OUT/|g" "$out/run/$n.txt"
done

# The paper's Table 1, as printed, regenerated and simulated, in the three variants.
mkdir -p "$out/table1"
for v in published exact repaired; do
  "$tillsim" table1 --variant "$v" --csv "$out/table1/$v.csv" > "$out/table1/$v.txt"
done

# The paper's figures.
"$tillsim" figures --out "$out/figures" > /dev/null

# The closed form of a few fields (the paper's own, a golden vector, one outside Table 1).
mkdir -p "$out/closed_form"
"$tillsim" closed-form --json > "$out/closed_form/default.json"
"$tillsim" closed-form --width-m 28 --length-m 100 --json > "$out/closed_form/w28_l100.json"
"$tillsim" closed-form --width-m 35 --length-m 100 --json > "$out/closed_form/w35_l100.json"
"$tillsim" closed-form --width-m 123.4 --length-m 567.8 --headland-m 9.1 --json > "$out/closed_form/w123_l568_h9.json"

# Sweeps: the Table 1 grid (100 fields) whole, and 20 000 fields of the million sweep (its first
# of 50 shards, with `best` and every method's total): the CSV's SHA-256, and every 500th row so a
# change shows where it is. Their meta.json carries the build's version, so it is left out.
mkdir -p "$out/sweep"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$tillsim" sweep scenarios/sweeps/table1-grid.yaml --out "$tmp/grid.csv" -q > /dev/null
cp "$tmp/grid.csv" "$out/sweep/table1-grid.csv"
"$tillsim" sweep scenarios/sweeps/million.yaml --shard 0/50 --out "$tmp/m.csv" -q > /dev/null
csv=$tmp/m.part-0-of-50.csv
{ wc -l < "$csv"; sha256sum < "$csv" | cut -d' ' -f1; } > "$out/sweep/million-shard-0-of-50.sha256"
awk 'NR == 1 || (NR - 2) % 500 == 0' "$csv" > "$out/sweep/million-shard-0-of-50.sample.csv"
