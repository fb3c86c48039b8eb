# Closed-loop flights across 10 seeded open pole fields (examples/scenarios/open_poles.yaml: five
# poles of radius 0.4-0.5 m at least 1.3 m apart, no floor or walls, none in the prior map, a
# straight path of two waypoints 10 m apart) with every shipped flight pipeline as it is (no
# bounds), LiDAR with 3 cm range noise, and the exact-field flight with each of the two solvers
# (Ceres as shipped, NLopt's L-BFGS and SLSQP in both stages):
#   c3to bench examples/bench/open_poles_flights.yaml --out out/open_poles_flights
name: open_poles_flights
description: 10 seeded open pole fields flown closed-loop with every shipped flight pipeline, and the exact-field flight with Ceres and NLopt.
mode: fly
seeds: [1]
flight: {max_time_s: 60}
dynamic_limits: {max_velocity: 2.0, max_acceleration: 3.0}
pipelines:
  - {file: ../pipelines/flight_analytic.yaml, label: analytic}
  - base: ../pipelines/flight_analytic.yaml
    label: analytic
    variants:
      - label: nlopt_lbfgs
        set:
          "stages[0].solver": {plugin: nlopt, params: {algorithm: LD_LBFGS, max_iterations: 200}}
          "stages[1].solver": {plugin: nlopt, params: {algorithm: LD_LBFGS, max_iterations: 200}}
      - label: nlopt_slsqp
        set:
          "stages[0].solver": {plugin: nlopt, params: {algorithm: LD_SLSQP, max_iterations: 50}}
          "stages[1].solver": {plugin: nlopt, params: {algorithm: LD_SLSQP, max_iterations: 50}}
  - {file: ../pipelines/flight_voxel.yaml, label: voxel_esdf}
  - {file: ../pipelines/flight_octomap.yaml, label: octomap}
  - {file: ../pipelines/flight_siren_voxel.yaml, label: siren_voxel}
scenarios:
  - file: ../scenarios/open_poles.yaml
    label: open_poles
    lidar: {range_noise_stddev: 0.03}
    seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
