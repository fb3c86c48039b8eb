# The same planner (Ceres, 50/50/5, sigma 1.5) flying closed loops (c3to::fly, lock-step, 10 Hz
# LiDAR, replanning every 0.5 s) on each field: the exact field (no mapping), a voxel ESDF, an
# OctoMap EDT and the paper's design, a SIREN trained online from a voxel-ESDF teacher; S1 and S2
# with their unmapped obstacles (more seeds: `seeds: [1, 2, ...]`, the LiDAR noise and training draws).
#   c3to bench examples/bench/fields_ab.yaml --out out/fields_ab
# The pipelines are the flight examples (examples/pipelines/flight_*.yaml: the SIREN is the
# small 3 x 64 network trained with a few steps per scan, so that a flight takes minutes on
# 2 cores). A mesh field needs a mesh of the scenario: these worlds are primitives, so the mesh
# row is absent here (mesh_field plans on examples/worlds/building.obj in the simulation tests).
# Single plans on every field, and the SIREN's four evaluators: siren_evaluators.yaml.
name: fields_ab
description: >-
  Closed-loop flights of one planner on the exact field, a voxel ESDF, an OctoMap EDT and a SIREN
  taught by a voxel ESDF, S1 and S2.
mode: fly
seeds: [1]
flight: {max_time_s: 40}
dynamic_limits: {max_velocity: 2.0, max_acceleration: 3.0}
pipelines:
  - {file: ../pipelines/flight_analytic.yaml, label: analytic (exact)}
  - {file: ../pipelines/flight_voxel.yaml, label: voxel_esdf}
  - {file: ../pipelines/flight_octomap.yaml, label: octomap}
  - {file: ../pipelines/flight_siren_voxel.yaml, label: siren (voxel teacher)}
scenarios:
  - {file: ../scenarios/s1_corridor_one_obstacle.yaml, label: S1}
  - {file: ../scenarios/s2_corridor_obstacles.yaml, label: S2}
