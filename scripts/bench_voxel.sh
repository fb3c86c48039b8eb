#!/usr/bin/env bash
# The voxel ESDF accuracy/speed benchmark (Voxblox simulation_eval protocol, docs/voxel_esdf.md):
# 5 cm and 10 cm voxels, without and with 1 cm range noise, 50 views each, single thread.
#   scripts/bench_voxel.sh [build-dir] [extra voxel_simulation_eval flags...]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${1:-build}
[ $# -gt 0 ] && shift
if [ ! -f "$BUILD_DIR/build.ninja" ]; then
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$BUILD_DIR" --target voxel_simulation_eval >/dev/null
for voxel in 0.05 0.10; do
  for noise in 0.0 0.01; do
    "$BUILD_DIR/bin/voxel_simulation_eval" --voxel "$voxel" --noise "$noise" --views 50 "$@"
    echo
  done
done
