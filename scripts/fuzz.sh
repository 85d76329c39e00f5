#!/usr/bin/env bash
# Builds the libFuzzer targets (test/fuzz/) with clang and runs each for
# SECONDS (default 60) on a corpus seeded from the project's own files:
#   scripts/fuzz.sh [SECONDS]
# Prints one row per target (runs, crashes) and exits 1 on any crash, its
# input kept in .fuzz/crashes/. The corpus grows in .fuzz/corpus/ from run to run.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
work="$repo/.fuzz"
mkdir -p "$work/crashes"
cmake -S "$repo/test/fuzz" -B "$work/build" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo > "$work/configure.log"
cmake --build "$work/build" -j"$(nproc)" > "$work/build.log" || { tail -20 "$work/build.log"; exit 1; }

declare -A seeds=(
  [TaskSpec]="$repo/config/specs/*.yaml $repo/test/ros/specs/*.yaml"
  [ObservedGraph]="$repo/config/examples/*.json"
  [Variant]="$repo/scenes/kitchen/variants/*.yaml"
  [PddlDomain]="$repo/test/planning/pddl/*-domain.pddl"
  [PddlProblem]="$repo/test/planning/pddl/gripper-4.pddl"
)
echo "| fuzz target | seconds | runs | crashes |"
echo "|---|---|---|---|"
crashed=0
for reader in TaskSpec ObservedGraph Variant PddlDomain PddlProblem; do
  corpus="$work/corpus/$reader"
  mkdir -p "$corpus"
  # shellcheck disable=SC2086
  cp -n ${seeds[$reader]} "$corpus/" 2>/dev/null || true
  log="$work/$reader.log"
  status=0
  "$work/build/fuzz$reader" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$work/crashes/$reader-" "$corpus" > "$log" 2>&1 || status=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  crashes=$([ "$status" -eq 0 ] && echo 0 || echo 1)
  echo "| $reader | $seconds | ${runs:-?} | $crashes |"
  if [ "$status" -ne 0 ]; then
    crashed=1
    # What went wrong, and the first frames in the project's code.
    grep -m3 -E "ERROR: AddressSanitizer|runtime error|terminate called|what\(\)|ERROR: libFuzzer" "$log" | sed 's/^/    /' || true
    grep -m4 -E "#[0-9]+ .* in grab_tamp::" "$log" | sed -E 's/^ *(#[0-9]+) 0x[0-9a-f]+ in /    \1 /' | cut -c1-220 || true
  fi
done
exit "$crashed"
