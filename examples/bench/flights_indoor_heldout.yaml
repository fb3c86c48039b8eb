# The indoor floors of flights_indoor.yaml with seeds 41-60, which no pipeline value was chosen
# on: a check that the defaults fly floors they were not tuned on (voxel and OctoMap; the SIREN's
# flights take minutes each):
#   c3to bench examples/bench/flights_indoor_heldout.yaml --out out/flights_indoor_heldout
name: flights_indoor_heldout
description: 20 held-out generated indoor floors (seeds 41-60) flown closed-loop on the voxel and OctoMap fields.
mode: fly
seeds: [1]
flight: {max_time_s: 90, prior_survey_m: 2}
dynamic_limits: {max_velocity: 2.0, max_acceleration: 3.0}
pipelines:
  - {file: ../pipelines/flight_voxel.yaml, label: voxel_esdf}
  - {file: ../pipelines/flight_octomap.yaml, label: octomap}
scenarios:
  - file: ../scenarios/indoor.yaml
    label: indoor
    lidar: {range_noise_stddev: 0.03}   # a VLP-16's 3 cm
    seeds: [41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60]
  - file: ../scenarios/indoor_goal_only.yaml
    label: indoor_goal_only
    lidar: {range_noise_stddev: 0.03}
    seeds: [41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60]
