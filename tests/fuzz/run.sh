#!/usr/bin/env bash
# Runs the libFuzzer harnesses of a -DTILLSIM_FUZZ=ON build, two at a time, each for SECONDS, from
# its committed corpus; fails when any finds a crash, a hang, a leak, an undocumented exception or
# runs out of memory. New inputs go to OUT/corpus/NAME (the committed corpus is only read), findings
# to OUT/findings/NAME (docs/reliability.md).
# Usage: tests/fuzz/run.sh BUILD_DIR SECONDS [OUT] [HARNESS...]   (default OUT: BUILD_DIR/fuzz-run)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"

if [ "${1:-}" = "--one" ]; then  # one harness; the parallel loop below calls this
  build="$2" seconds="$3" out="$4" h="$5"
  mkdir -p "$out/corpus/$h" "$out/findings/$h"
  dict=()
  case "$h" in scenario | override | sweep | boundary | report) dict=(-dict="$here/scenario.dict") ;; esac
  # In scenarios/sweeps a sweep seed's relative `scenario:` resolves as it does beside its file.
  cd "$root/scenarios/sweeps"
  rc=0
  LSAN_OPTIONS="suppressions=$here/lsan.supp" \
  "$build/bin/tillsim_fuzz_$h" "$out/corpus/$h" "$here/corpus/$h" "${dict[@]}" \
      -max_total_time="$seconds" -timeout=20 -report_slow_units=20 -rss_limit_mb=2048 -malloc_limit_mb=2048 \
      -artifact_prefix="$out/findings/$h/" -print_final_stats=1 >"$out/$h.log" 2>&1 || rc=$?
  stats="$(grep -E '^stat::number_of_executed_units' "$out/$h.log" | awk '{print $2}')"
  cov="$(grep -oE 'cov: [0-9]+' "$out/$h.log" | tail -1)"
  echo "$rc" >"$out/$h.rc"
  if [ "$rc" -ne 0 ]; then
    echo "fuzz $h: FINDING (exit $rc); log $out/$h.log, input(s):" "$out/findings/$h/"* >&2
    # The report and the first frames of each stack, so a CI log shows where it came from.
    grep -E 'ERROR|SUMMARY|terminate called|what\(\)|Test unit written|leak of|^ +#[0-5] ' "$out/$h.log" | head -40 >&2
    exit 1
  fi
  echo "fuzz $h: ok, ${stats:-?} inputs in $seconds s, ${cov:-cov ?}, $(ls "$out/corpus/$h" | wc -l) new corpus files"
  exit 0
fi

build="$(cd "${1:?usage: run.sh BUILD_DIR SECONDS [OUT] [HARNESS...]}" && pwd)"
seconds="${2:?usage: run.sh BUILD_DIR SECONDS [OUT] [HARNESS...]}"
out="${3:-$build/fuzz-run}"
shift $(($# < 3 ? $# : 3))
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=(scenario override sweep part sieve movement calibrate table1 boundary dict plot report)
mkdir -p "$out"
out="$(cd "$out" && pwd)"
rm -rf "$out/findings" "$out"/*.rc

# Two at a time: the machines have 2 cores.
t0=$SECONDS
status=0
printf '%s\n' "${harnesses[@]}" | xargs -P 2 -I{} "$0" --one "$build" "$seconds" "$out" {} || status=$?
passed=0
for h in "${harnesses[@]}"; do [ "$(cat "$out/$h.rc" 2>/dev/null)" = 0 ] && passed=$((passed + 1)); done
echo "fuzz: ${#harnesses[@]} harnesses, $seconds s each, in $((SECONDS - t0)) s" >&2
echo "fuzz: $passed passed, $((${#harnesses[@]} - passed)) failed"
[ "$status" -eq 0 ]
