# Closed-loop flights on real maps, each map the ground truth and the prior map, with the default
# voxel, OctoMap and SIREN pipelines unchanged: the geb079 corridor (Debian's liboctomap-dev; also with
# two obstacles the map lacks, geb079_unmapped.yaml), the
# generated building mesh (examples/worlds/building.obj), the maze.bt arena and a goal-only
# mission in the Atlas building (Atlas_8_puertas_02.bt). maze.bt and the Atlas
# map are not shipped: set C3TO_DATA to the folder that holds them.
#   C3TO_DATA=/path/to/data c3to bench examples/bench/real_maps.yaml --out out/real_maps
# The prior map is surveyed before take-off (every 2 m of the global path); real_maps_scratch.yaml
# flies the same missions mapping from scratch.
name: real_maps
description: Real maps (geb079, the building mesh, maze.bt, Atlas) flown closed-loop from a surveyed prior map.
mode: fly
seeds: [1]
flight: {max_time_s: 240, prior_survey_m: 2}
dynamic_limits: {max_velocity: 2.0, max_acceleration: 3.0}
pipelines:
  - {file: ../pipelines/flight_voxel.yaml, label: voxel_esdf}
  - {file: ../pipelines/flight_octomap.yaml, label: octomap}
  - {file: ../pipelines/flight_siren_voxel.yaml, label: siren_voxel}
scenarios:
  - {file: ../scenarios/geb079_flight.yaml, label: geb079, lidar: {range_noise_stddev: 0.03}}
  - {file: ../scenarios/geb079_unmapped.yaml, label: geb079 unmapped, lidar: {range_noise_stddev: 0.03}}
  - {file: ../scenarios/building_corridor.yaml, label: building, lidar: {range_noise_stddev: 0.03}}
  - {file: ../scenarios/real_maps/maze_goal_only.yaml, label: maze, lidar: {range_noise_stddev: 0.03}}
  - {file: ../scenarios/real_maps/atlas_goal_only.yaml, label: atlas, lidar: {range_noise_stddev: 0.03}}
