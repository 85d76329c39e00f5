#!/usr/bin/env bash
# Sets up a fresh Debian bookworm machine, builds, and runs the main job.
# Until the simulated trial exists (MuJoCo world, perception, motion and the
# coordinator are open issues), the main job is Algorithm 1 from line 5 on
# the bundled Kitchen observation (countertop and drawer D1 observed):
# ground the roles, build the PDDL problem from phi*, plan with A*.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
export PATH="/usr/bin:/bin:$PATH"

"$repo/scripts/setup-debian.sh"
"$repo/scripts/build.sh"

bin="$repo/.ws/devel/lib/grab_tamp"
config="$repo/config"
out="$repo/.ws/trials/kitchen-example"
mkdir -p "$out"

status=0
"$bin/grab_tamp_ground" --spec "$config/specs/kitchen.yaml" --graph "$config/examples/kitchen_after_d1.json" \
  > "$out/grounding.json" || status=$?
case $status in
  0) echo "grounding: SUFFICIENT ($out/grounding.json)" ;;
  1) echo "outcome: GROUNDING FAILURE"; cat "$out/grounding.json"; exit 1 ;;
  *) echo "outcome: ERROR in grounding (exit $status)"; exit "$status" ;;
esac

"$bin/grab_tamp_build_problem" --binding "$config/domains/kitchen.yaml" --spec "$config/specs/kitchen.yaml" \
  --graph "$config/examples/kitchen_after_d1.json" --grounding "$out/grounding.json" \
  --name kitchen-example --output "$out/problem.pddl"

status=0
"$bin/grab_tamp_plan" "$config/domains/kitchen.pddl" "$out/problem.pddl" > "$out/plan.txt" || status=$?
cat "$out/plan.txt"
case $status in
  0) echo "outcome: PLANNED ($(grep -c '^(' "$out/plan.txt") steps; problem and plan in $out)" ;;
  1) echo "outcome: PLANNING FAILURE (the reason is above)"; exit 1 ;;
  *) echo "outcome: ERROR in planning (exit $status)"; exit "$status" ;;
esac
