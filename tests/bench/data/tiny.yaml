# A tiny bench for the tests: 4 configurations x 2 scenarios x 2 seeds, 3 timed plans each, on
# the analytic field (fast), one configuration broken on purpose (its field file is missing).
name: tiny
description: The Ceres pipeline as it is, a two-value grid, and a broken field, on S1 and S2.
repetitions: 3
seeds: [1, 2]
pipelines:
  - file: ../../../examples/pipelines/ceres.yaml
    label: ceres
  - base: ../../../examples/pipelines/ceres.yaml
    label: grid
    set:
      stages[1].costs[1].sigma: 1.5
    grid:
      iter_main: {key: "stages[1].solver.params.max_iterations", values: [30, 10]}
  - base: ../../../examples/pipelines/ceres.yaml
    label: broken
    set: {field.params.world_file: /nonexistent/world.yaml}
scenarios:
  - {file: ../../../examples/scenarios/s1_corridor_one_obstacle.yaml, label: S1}
  - {file: ../../../examples/scenarios/s2_corridor_obstacles.yaml, label: S2}
paper:
  source: "C-3TO paper, Table III"
  hardware: "AMD Ryzen 7 7735HS CPU 3.20 GHz, 32 GB RAM"
  rows:
    - {match: {iter_main: 30}, scenario: S1, loop_ms: [268, 184, 374], clearance_m: [1.04, 0.90], length_m: 3.22}
