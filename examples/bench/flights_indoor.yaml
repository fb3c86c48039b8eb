# Closed-loop flights through 40 generated indoor floors (examples/scenarios/indoor.yaml: rooms
# along a corridor, doors 1.0-1.4 m, furniture, pillars, low ceilings, overhangs, dead ends; the
# given global path runs through the door centres and turns at the doors, some missions loop back
# beside the start; one or two pillars or cabinets on the path's rooms are missing from the prior
# map) on a voxel ESDF, an OctoMap EDT and the SIREN taught by a voxel ESDF, built online from a
# LiDAR with 3 cm range noise after a 2 m survey of the prior map (the floor without the unmapped
# obstacles):
#   c3to bench examples/bench/flights_indoor.yaml --out out/flights_indoor
# 240 flights of up to 90 s simulated each; shard it (--shard K/N, then `c3to bench merge`).
# The same floors with only the goal (examples/scenarios/indoor_goal_only.yaml) are flown too: the
# pipelines' global_planner plans each path on the prior map.
name: flights_indoor
description: 40 generated indoor floors flown closed-loop on the voxel, OctoMap and SIREN fields.
mode: fly
seeds: [1]
flight: {max_time_s: 90, prior_survey_m: 2}
dynamic_limits: {max_velocity: 2.0, max_acceleration: 3.0}
pipelines:
  - {file: ../pipelines/flight_voxel.yaml, label: voxel_esdf}
  - {file: ../pipelines/flight_octomap.yaml, label: octomap}
  - {file: ../pipelines/flight_siren_voxel.yaml, label: siren_voxel}
scenarios:
  - file: ../scenarios/indoor.yaml
    label: indoor
    lidar: {range_noise_stddev: 0.03}   # a VLP-16's 3 cm (the flight's LiDAR otherwise)
    seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20,
            21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40]
  - file: ../scenarios/indoor_goal_only.yaml
    label: indoor_goal_only
    lidar: {range_noise_stddev: 0.03}
    seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20,
            21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40]
