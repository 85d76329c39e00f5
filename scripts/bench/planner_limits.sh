#!/usr/bin/env bash
# Whether the planner's limits bind on tasks too large to solve: gripper
# with 200 balls and blocksworld with 100 blocks (a tower to reverse), each
# with --time-limit 5. Prints exit code (3: a limit was reached), wall
# seconds and peak memory per task. Needs the built workspace; for figures,
# build Release first (scripts/build.sh Release).
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
plan="$repo/.ws/devel/lib/grab_tamp/grab_tamp_plan"
pddl="$repo/test/planning/pddl"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 - "$work" <<'PY'
import sys
work = sys.argv[1]
balls = [f"ball{i}" for i in range(1, 201)]
with open(f"{work}/gripper-200.pddl", "w") as out:
    out.write("(define (problem gripper-200) (:domain gripper)\n"
              f"  (:objects rooma roomb - room {' '.join(balls)} - ball left right - gripper)\n"
              f"  (:init (at-robby rooma) (free left) (free right) {' '.join(f'(at {b} rooma)' for b in balls)})\n"
              f"  (:goal (and {' '.join(f'(at {b} roomb)' for b in balls)})))\n")
blocks = [f"b{i}" for i in range(100)]
tower = ["(ontable b0)"] + [f"(on b{i} b{i - 1})" for i in range(1, 100)]
reversed_tower = ["(ontable b99)"] + [f"(on b{i - 1} b{i})" for i in range(1, 100)]
with open(f"{work}/blocksworld-100.pddl", "w") as out:
    out.write(f"(define (problem blocksworld-100) (:domain blocksworld) (:objects {' '.join(blocks)} - block)\n"
              f"  (:init (handempty) (clear b99) {' '.join(tower)})\n"
              f"  (:goal (and {' '.join(reversed_tower)})))\n")
PY
printf '| task | exit | wall s | peak MB |\n|---|---|---|---|\n'
for task in gripper-200:gripper blocksworld-100:blocksworld; do
  problem=${task%%:*} domain=${task##*:}
  set +e
  /usr/bin/time -f '%e %M' -o "$work/time" "$plan" "$pddl/$domain-domain.pddl" "$work/$problem.pddl" --time-limit 5 \
    > /dev/null 2> "$work/stderr"
  code=$?
  set -e
  read -r wall kilobytes < <(tail -n 1 "$work/time")  # time writes a line before it for a non-zero exit
  printf '| %s | %d | %s | %d |\n' "$problem" "$code" "$wall" $((kilobytes / 1024))
done
