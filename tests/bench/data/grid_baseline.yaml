# The grid baselines as local planners in the window, beside the optimiser, on the exact field.
name: grid_baseline
repetitions: 2
pipelines:
  - file: ../../../examples/pipelines/ceres.yaml
    label: C-3TO
  - base: ../../../examples/pipelines/ceres.yaml
    label: A*
    local_planner: {plugin: astar, params: {resolution: 0.2}}
    grid:
      window: {key: local_window.size, values: [[6.0, 6.0, 3.2], [12.0, 12.0, 6.4]]}
  - base: ../../../examples/pipelines/ceres.yaml
    label: Lazy Theta*
    local_planner: {plugin: lazy_theta_star, params: {resolution: 0.2}}
scenarios:
  - {file: ../../../examples/scenarios/s1_corridor_one_obstacle.yaml, label: S1}
