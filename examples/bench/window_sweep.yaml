# The local window 6 -> 12 -> 24 m (all three edges doubled each step, from the paper's
# 6 x 6 x 3.2 m): the paper claims the optimiser's cost does not grow with the window while the
# grid planners' grows with its volume. Both kinds on the exact field (so that the grid cost is
# the planner's, not a network's), S1 and S2; "Loop time along each grid axis" in summary.md
# gives the growth factors.
#   c3to bench examples/bench/window_sweep.yaml --out out/window_sweep
name: window_sweep
description: Local window 6, 12 and 24 m for C-3TO (50/50/5) and the grid A* and Lazy Theta* planners (0.2 m cells), exact field.
repetitions: 5
pipelines:
  - base: ../pipelines/ceres.yaml
    label: C-3TO 50/50/5
    grid: &window
      window: {key: local_window.size, values: [[6.0, 6.0, 3.2], [12.0, 12.0, 6.4], [24.0, 24.0, 12.8]]}
  - base: ../pipelines/ceres.yaml
    label: A*
    local_planner: {plugin: astar, params: {resolution: 0.2}}
    grid: *window
  - base: ../pipelines/ceres.yaml
    label: Lazy Theta*
    local_planner: {plugin: lazy_theta_star, params: {resolution: 0.2}}
    grid: *window
scenarios:
  - {file: ../scenarios/s1_corridor_one_obstacle.yaml, label: S1}
  - {file: ../scenarios/s2_corridor_obstacles.yaml, label: S2}
