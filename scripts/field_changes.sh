#!/usr/bin/env bash
# Measures what a planner's copy of a mapping field pays per update of its changes, against
# reloading the whole map file (benchmarks/field_changes), for the table of docs/ros.md:
#   scripts/field_changes.sh BUILD_DIR
# writes docs/data/field_changes/*.json and the table's block in docs/ros.md (./run docs checks
# it). The Atlas rows run when C3TO_DATA names the folder that holds Atlas_8_puertas_02.bt.
set -euo pipefail
build=$1
root=$(cd "$(dirname "$0")/.." && pwd)
data=$root/docs/data/field_changes
mkdir -p "$data"
cd "$root"
bench() {  # NAME ARGS...
  local name=$1
  shift
  "$build/bin/field_changes_bench" --step 0.5 --scans-per-update 2 --json "docs/data/field_changes/$name.json" "$@"
  # The data folder is this machine's: the file names it as the variable.
  if [[ -n "${C3TO_DATA:-}" ]]; then sed -i "s|$C3TO_DATA|\${C3TO_DATA}|g" "$data/$name.json"; fi
}
bench 1_voxel_s1 --pipeline examples/pipelines/flight_voxel.yaml --scenario examples/scenarios/s1_corridor_one_obstacle.yaml --label "S1 corridor"
bench 2_voxel_building --pipeline examples/pipelines/flight_voxel.yaml --scenario examples/scenarios/building_corridor.yaml --label "building corridor"
bench 4_octomap_s1 --pipeline examples/pipelines/flight_octomap.yaml --scenario examples/scenarios/s1_corridor_one_obstacle.yaml --label "S1 corridor"
bench 5_octomap_building --pipeline examples/pipelines/flight_octomap.yaml --scenario examples/scenarios/building_corridor.yaml --label "building corridor"
if [[ -n "${C3TO_DATA:-}" ]]; then
  atlas=$C3TO_DATA/Atlas_8_puertas_02.bt
  # 19 m of the Atlas building's ground floor (the first door-to-door mission's ends).
  along=(--truth "$atlas" --from 193.5,76.7,1.0 --to 192.9,95.7,1.0)
  bench 3_voxel_atlas --pipeline examples/pipelines/flight_voxel.yaml "${along[@]}" --label "Atlas building"
  bench 6_octomap_atlas --pipeline examples/pipelines/flight_octomap.yaml "${along[@]}" --prior "$atlas" --label "Atlas building"
fi
/usr/bin/python3 scripts/docs_check.py --write
