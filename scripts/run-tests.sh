#!/usr/bin/env bash
# Sets up a fresh Debian bookworm machine, builds, and runs every test
# (GoogleTest suites and rostests), then each fuzz target for a bounded time.
# Exits non-zero when any test fails or a fuzz target crashes.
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
# Each input reader under libFuzzer for a bounded time (longer: scripts/fuzz.sh 600).
fuzzed=0
"$repo/scripts/fuzz.sh" "${GRAB_TAMP_FUZZ_SECONDS:-20}" || fuzzed=1
"$repo/scripts/test-summary.py" "$ws/build/test_results"
[ "$fuzzed" -eq 0 ] || { echo "a fuzz target crashed (table above)"; exit 1; }
