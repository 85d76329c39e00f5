#!/usr/bin/env bash
# Builds grab_tamp with catkin_make in a workspace at .ws/ (git-ignored) whose
# src/grab_tamp links back to this repository. Usage: scripts/build.sh [Release]
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
build_type=${1:-RelWithDebInfo}
ws="$repo/.ws"

# Debian's ROS and Python live in /usr; a pyenv python3 earlier on PATH breaks catkin.
export PATH="/usr/bin:/bin:$PATH"
mkdir -p "$ws/src"
ln -sfn "$repo" "$ws/src/grab_tamp"
touch "$ws/COLCON_IGNORE"   # keeps `colcon build` at the repo root from seeing the workspace

catkin_make -C "$ws" -j"$(nproc)" \
  -DCMAKE_BUILD_TYPE="$build_type" \
  -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3 \
  -DCATKIN_ENABLE_TESTING=ON
