#!/usr/bin/env bash
# Builds Release and runs the benchmarks: median of 5 repetitions each.
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
"$repo/scripts/build.sh" Release > /dev/null
for bench in bench_grounding bench_planner bench_sim; do
  "$repo/.ws/devel/lib/grab_tamp/$bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
    --benchmark_display_aggregates_only=true "$@"
done
# The planner's time limit on tasks too large to solve.
"$repo/scripts/bench/planner_limits.sh"
# Perception against ground truth: Markdown tables of errors, precision/recall and time.
"$repo/.ws/devel/lib/grab_tamp/bench_perception" 2>/dev/null
# Arm planning over 100 random reachable targets in the Kitchen.
"$repo/.ws/devel/lib/grab_tamp/bench_motion"
# Whole plans executed in MuJoCo, one variant of each domain over two seeds:
# each step, the retries, the real-time factor, the goals that hold.
for variant in k01_counter_and_d1 l01_sideboard w01_driver_in_cabinet; do
  for seed in 1 2; do
    "$repo/.ws/devel/lib/grab_tamp/bench_plan" --variant "$variant" --seed "$seed" 2>/dev/null || true
  done
done
