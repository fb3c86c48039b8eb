#!/usr/bin/env bash
# Installs every build and test dependency of c3to from Debian's archive.
# Idempotent: packages already present are skipped, so a warm machine pays only a dpkg query.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git ccache
  libeigen3-dev libceres-dev libnlopt-cxx-dev
  libtorch-dev python3-torch
  libopenblas0-pthread  # the BLAS behind libblas.so.3 (libtorch's and the SIREN trainer's products); else ATLAS or netlib
  liboctomap-dev libdynamicedt3d-dev libfcl-dev libassimp-dev libnanoflann-dev libembree-dev
  libspdlog-dev libfmt-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev libsleef-dev
  libbz2-dev zlib1g-dev liblzf-dev
  python3-matplotlib
  clang libclang-rt-14-dev
  python3-matplotlib ompl-demos
  slurm-wlm munge parallel
  # ROS 1 Noetic as Debian ships it (apps/ros/: the nodes, c3to replay; C3TO_WITH_ROS)
  ros-core rosbash libroscpp-dev librosbag-dev libstd-msgs-dev libgeometry-msgs-dev libsensor-msgs-dev
  libnav-msgs-dev libvisualization-msgs-dev libtrajectory-msgs-dev libdiagnostic-msgs-dev libtf2-ros-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
