#!/usr/bin/env bash
# Installs every Debian bookworm package grab_tamp needs to build, test and run.
# Idempotent: packages already present are skipped by apt. Retries while
# another process holds the dpkg lock (unattended upgrades on a fresh machine).
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake git pkg-config
  # ROS 1 from Debian (lives in /usr)
  catkin ros-message-generation ros-message-runtime
  libroscpp-dev librosbag-dev python3-rosbag librostest-dev python3-rostest python3-roslaunch
  python3-rosmaster python3-rospy python3-rosnode python3-rostopic python3-rosservice rosbash
  ros-std-msgs ros-geometry-msgs ros-sensor-msgs ros-visualization-msgs ros-trajectory-msgs
  ros-actionlib-msgs ros-std-srvs python3-std-msgs python3-rosgraph-msgs
  python3-geometry-msgs python3-sensor-msgs python3-trajectory-msgs python3-visualization-msgs python3-actionlib-msgs
  python3-std-srvs
  libstd-msgs-dev libgeometry-msgs-dev libsensor-msgs-dev libvisualization-msgs-dev
  libtrajectory-msgs-dev libstd-srvs-dev
  libactionlib-dev libactionlib-msgs-dev python3-actionlib-msgs libros-rosgraph-msgs-dev
  libtf2-ros-dev libtf2-geometry-msgs-dev libtf2-eigen-dev libtf2-msgs-dev
  rviz colcon python3-colcon-ros python3-catkin-pkg
  # algorithms and data
  libeigen3-dev libmujoco-dev libpcl-dev libompl-dev libfcl-dev libopencv-dev
  libyaml-cpp-dev nlohmann-json3-dev libcurl4-openssl-dev
  # headless rendering
  libegl-dev libegl-mesa0 libosmesa6-dev libgl1-mesa-dri xvfb xauth
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev python3-onnx python3-numpy python3-yaml imagemagick time
  # fuzzing (scripts/fuzz.sh): clang with libFuzzer and the sanitizers
  clang libclang-rt-14-dev
)

apt_retry() {
  local attempt
  for attempt in 1 2 3 4 5; do
    DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=300 "$@" && return 0
    echo "setup-debian: apt-get $* failed (attempt $attempt/5), retrying in 15 s" >&2
    sleep 15
  done
  return 1
}

missing=()
for pkg in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup-debian: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "setup-debian: installing ${#missing[@]} packages: ${missing[*]}"
$SUDO true
apt_retry update -qq
apt_retry install -y -qq --no-install-recommends "${missing[@]}"
echo "setup-debian: done"
