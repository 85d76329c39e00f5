#!/usr/bin/env bash
# Sets up a fresh Debian bookworm machine, builds, and runs the main job: one
# whole GRAB-TAMP trial, headless (launch/trial.launch): the FM spec, the
# observation of the Kitchen (variant k01), verification and grounding,
# inspection of further regions while the grounding is incomplete, the A*
# plan and its execution with the motion primitives in MuJoCo. Prints the
# trial's progress and outcome; the record is in .ws/trials/kitchen-k01/.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
export PATH="/usr/bin:/bin:$PATH"

"$repo/scripts/setup-debian.sh"
"$repo/scripts/build.sh"

out="$repo/.ws/trials/kitchen-k01"
rm -rf "$out" && mkdir -p "$out"
set +u
# shellcheck disable=SC1091
source "$repo/.ws/devel/setup.bash"
set -u
export ROS_LOG_DIR="$out/ros_log"
: > "$out/trial.log"  # before tail follows it: the background launch may open it later
roslaunch grab_tamp trial.launch domain:=kitchen variant:=k01_counter_and_d1 seed:=0 output_dir:="$out" \
  > "$out/trial.log" 2>&1 &
launch=$!
tail --pid=$launch -n +1 -f "$out/trial.log" | grep --line-buffered -E "coordinator: |^outcome: " | sed -E 's/\x1b\[[0-9;]*m//g'
wait $launch || true
outcome=$(grep -E '^outcome: ' "$out/trial.log" | tail -1)
if [ -z "$outcome" ]; then
  echo "outcome: ERROR: the trial ended without an outcome (see $out/trial.log)"
  exit 1
fi
echo "trial record: $out/trial.json (log: $out/trial.log, bag: $out/trial.bag)"
case "$outcome" in
  "outcome: ERROR"*) exit 1 ;;
  *) exit 0 ;;
esac
