# Four goal-only missions in the MBZIRC challenge 3 arena (examples/scenarios/real_maps/mbzirc_*.yaml):
# into the building's hall, through a door of its east wing, down its corridor to a room, and
# past the building, with the default voxel, OctoMap and SIREN flight pipelines, unchanged. The
# map is the ground truth. The map is not shipped: set C3TO_DATA to the folder that holds
# mbzirc_challenge3.bt.
#   C3TO_DATA=/path/to/data c3to bench examples/bench/mbzirc_scratch.yaml --out out/mbzirc_scratch
# mbzirc.yaml flies the same missions from a surveyed prior map.
name: mbzirc_scratch
description: Four goal-only missions in the MBZIRC challenge 3 arena (building, rooms, doors), flown closed-loop mapped from scratch.
mode: fly
seeds: [1]
flight: {max_time_s: 240, prior_survey_m: 0}
dynamic_limits: {max_velocity: 2.0, max_acceleration: 3.0}
pipelines:
  - {file: ../pipelines/flight_voxel.yaml, label: voxel_esdf}
  - {file: ../pipelines/flight_octomap.yaml, label: octomap}
  - {file: ../pipelines/flight_siren_voxel.yaml, label: siren_voxel}
scenarios:
  - {file: ../scenarios/real_maps/mbzirc_into_building.yaml, label: mbzirc into building, lidar: {range_noise_stddev: 0.03}}
  - {file: ../scenarios/real_maps/mbzirc_east_door.yaml, label: mbzirc east door, lidar: {range_noise_stddev: 0.03}}
  - {file: ../scenarios/real_maps/mbzirc_east_rooms.yaml, label: mbzirc east rooms, lidar: {range_noise_stddev: 0.03}}
  - {file: ../scenarios/real_maps/mbzirc_past_the_building.yaml, label: mbzirc past the building, lidar: {range_noise_stddev: 0.03}}
