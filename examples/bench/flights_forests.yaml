# Closed-loop flights through 20 seeded random forests at a moderate density (0.08 poles/m^2,
# radii 0.15-0.3 m, examples/scenarios/forest.yaml), none of the poles in the prior map, on the
# exact field, a voxel ESDF, an OctoMap EDT and the SIREN taught by the voxel ESDF, built online,
# with 3 cm LiDAR range noise. The table of docs/flight_results.md:
#   c3to bench examples/bench/flights_forests.yaml --out out/flights_forests
name: flights_forests
description: 20 random forests flown closed-loop on the exact, voxel, OctoMap and SIREN fields.
mode: fly
seeds: [1]
flight: {max_time_s: 60}
dynamic_limits: {max_velocity: 2.0, max_acceleration: 3.0}
pipelines:
  - {file: ../pipelines/flight_analytic.yaml, label: analytic}
  - {file: ../pipelines/flight_voxel.yaml, label: voxel_esdf}
  - {file: ../pipelines/flight_octomap.yaml, label: octomap}
  - {file: ../pipelines/flight_siren_voxel.yaml, label: siren_voxel}
scenarios:
  - file: ../scenarios/forest.yaml
    label: forest
    lidar: {range_noise_stddev: 0.03}   # a VLP-16's 3 cm (the flight's LiDAR otherwise)
    seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
