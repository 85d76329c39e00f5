#!/usr/bin/env bash
# Sets up a fresh Debian bookworm machine, builds, and runs every test
# (GoogleTest suites and rostests). Exits non-zero when any test fails.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
export PATH="/usr/bin:/bin:$PATH"

"$repo/scripts/setup-debian.sh"
"$repo/scripts/build.sh"

ws="$repo/.ws"
rm -rf "$ws/build/test_results"
set +u
# shellcheck disable=SC1091
source "$ws/devel/setup.bash"
set -u
# catkin_make run_tests exits 0 even when tests fail; catkin_test_results decides.
catkin_make -C "$ws" run_tests -j1 2>&1 | tee "$ws/run_tests.log" | grep -E '^\[ *(RUN|OK|FAILED|PASSED) |^\[==========\]|FAILURE|Error' || true
"$repo/scripts/test-summary.py" "$ws/build/test_results"
