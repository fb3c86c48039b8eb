# Closed-loop flights of the paper's design (siren_field trained online from a voxel-ESDF
# teacher, examples/pipelines/flight_siren_voxel.yaml) from the surveyed prior map, with a
# VLP-16's 3 cm range noise drawn from each seed (the seed also seeds the training), 20 seeds of
# S1 and S2. About a minute of CPU per flight:
#   c3to bench examples/bench/flights_siren.yaml --out out/flights_siren --shard 1/2   (and 2/2,
#   then `c3to bench merge`)
name: flights_siren
description: S1 and S2 flown closed-loop over 20 seeds on the SIREN taught by the voxel ESDF, from a 2 m prior survey.
mode: fly
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
flight: {max_time_s: 60, prior_survey_m: 2}
dynamic_limits: {max_velocity: 2.0, max_acceleration: 3.0}
pipelines:
  - {file: ../pipelines/flight_siren_voxel.yaml, label: siren_voxel}
scenarios:
  - {file: ../scenarios/s1_corridor_one_obstacle.yaml, label: S1, lidar: {range_noise_stddev: 0.03}}
  - {file: ../scenarios/s2_corridor_obstacles.yaml, label: S2, lidar: {range_noise_stddev: 0.03}}
