# The ten Atlas door-to-door missions (examples/scenarios/real_maps/atlas_doors_*.yaml, written by
# scripts/atlas_missions.py): goal only, from one room of the Atlas building's ground floor to
# another through a door, with one or two obstacles the map does not hold (S2's pole and
# cabinet) standing on the global path in a corridor. The map and the obstacles are the ground
# truth; the prior map is the map alone. Default voxel and OctoMap flight pipelines, unchanged.
# The Atlas map is not shipped: set C3TO_DATA to the folder that holds Atlas_8_puertas_02.bt.
#   C3TO_DATA=/path/to/data c3to bench examples/bench/atlas_doors.yaml --out out/atlas_doors
# The prior map is surveyed before take-off (every 2 m of the global path);
# atlas_doors_scratch.yaml flies the same missions mapping from scratch.
name: atlas_doors
description: Ten Atlas door-to-door goal-only missions with unmapped obstacles, flown closed-loop from a surveyed prior map (the map without the obstacles).
mode: fly
seeds: [1]
flight: {max_time_s: 240, prior_survey_m: 2}
dynamic_limits: {max_velocity: 2.0, max_acceleration: 3.0}
pipelines:
  - {file: ../pipelines/flight_voxel.yaml, label: voxel_esdf}
  - {file: ../pipelines/flight_octomap.yaml, label: octomap}
scenarios:
  - {file: ../scenarios/real_maps/atlas_doors_01.yaml, label: atlas doors 01, lidar: {range_noise_stddev: 0.03}}
  - {file: ../scenarios/real_maps/atlas_doors_02.yaml, label: atlas doors 02, lidar: {range_noise_stddev: 0.03}}
  - {file: ../scenarios/real_maps/atlas_doors_03.yaml, label: atlas doors 03, lidar: {range_noise_stddev: 0.03}}
  - {file: ../scenarios/real_maps/atlas_doors_04.yaml, label: atlas doors 04, lidar: {range_noise_stddev: 0.03}}
  - {file: ../scenarios/real_maps/atlas_doors_05.yaml, label: atlas doors 05, lidar: {range_noise_stddev: 0.03}}
  - {file: ../scenarios/real_maps/atlas_doors_06.yaml, label: atlas doors 06, lidar: {range_noise_stddev: 0.03}}
  - {file: ../scenarios/real_maps/atlas_doors_07.yaml, label: atlas doors 07, lidar: {range_noise_stddev: 0.03}}
  - {file: ../scenarios/real_maps/atlas_doors_08.yaml, label: atlas doors 08, lidar: {range_noise_stddev: 0.03}}
  - {file: ../scenarios/real_maps/atlas_doors_09.yaml, label: atlas doors 09, lidar: {range_noise_stddev: 0.03}}
  - {file: ../scenarios/real_maps/atlas_doors_10.yaml, label: atlas doors 10, lidar: {range_noise_stddev: 0.03}}
