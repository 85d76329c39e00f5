#!/usr/bin/env bash
# Sets up a fresh Debian bookworm machine, builds, and runs the main job. Until
# the end-to-end trial exists, the main job is one grounding round on the
# bundled Kitchen example (the countertop and drawer D1 observed).
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
export PATH="/usr/bin:/bin:$PATH"

"$repo/scripts/setup-debian.sh"
"$repo/scripts/build.sh"

status=0
"$repo/.ws/devel/lib/grab_tamp/grab_tamp_ground" \
  --spec "$repo/config/specs/kitchen.yaml" \
  --graph "$repo/config/examples/kitchen_after_d1.json" || status=$?
case $status in
  0) echo "outcome: SUFFICIENT (a complete joint grounding was found)" ;;
  1) echo "outcome: NOT SUFFICIENT (see reason)" ;;
  *) echo "outcome: ERROR (exit $status)"; exit "$status" ;;
esac
