# Closed-loop flights (c3to::fly, lock-step, 10 Hz LiDAR with 3 cm Gaussian range noise as a
# VLP-16's, replanning every 0.5 s, limits 2 m/s and 3 m/s^2) of S1 and S2 with their unmapped
# obstacles, 20 seeds (the noise draws), on the exact field, a voxel ESDF and an OctoMap EDT built
# online. The table of docs/flight_results.md:
#   c3to bench examples/bench/flights_corridors.yaml --out out/flights_corridors
# The analytic field takes no scans: its seeds repeat one flight. Each mapping flight takes
# about a minute of CPU.
name: flights_corridors
description: S1 and S2 flown closed-loop over 20 seeds on the exact, voxel and OctoMap fields.
mode: fly
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
flight: {max_time_s: 60}
dynamic_limits: {max_velocity: 2.0, max_acceleration: 3.0}
pipelines:
  - {file: ../pipelines/flight_analytic.yaml, label: analytic}
  - {file: ../pipelines/flight_voxel.yaml, label: voxel_esdf}
  - {file: ../pipelines/flight_octomap.yaml, label: octomap}
scenarios:
  - {file: ../scenarios/s1_corridor_one_obstacle.yaml, label: S1, lidar: {range_noise_stddev: 0.03}}
  - {file: ../scenarios/s2_corridor_obstacles.yaml, label: S2, lidar: {range_noise_stddev: 0.03}}
