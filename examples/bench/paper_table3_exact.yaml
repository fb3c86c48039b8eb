# The protocol of the paper's Table III (paper_table3.yaml) on the exact ("precalculated")
# field instead of the neural ESDF: the same three C-3TO configurations against grid A* and
# Lazy Theta* in the 6 x 6 x 3.2 m window, S1 and S2, 20 warm plans each. With the field's cost
# out of the way the rows compare the planners themselves; the published figures (on the
# neural ESDF) stay beside ours for scale.
#   c3to bench examples/bench/paper_table3_exact.yaml --out out/paper_table3_exact
name: paper_table3_exact
description: >-
  The protocol of Table III on the exact field: C-3TO at 50/50/5, 50/30/5 and 30/30/5 against
  grid A* and Lazy Theta* in the local window, on S1 and S2.
repetitions: 20
start: free    # the paper plans from a free start: the optimiser picks the start velocity
pipelines:
  - base: ../pipelines/ceres.yaml
    label: C-3TO
    set: &settings
      stages[1].costs[1].sigma: 1.5
      stages[1].costs[1].samples: 5
    variants:
      - {label: "50/50/5", set: {"stages[0].solver.params.max_iterations": 50, "stages[1].solver.params.max_iterations": 50}}
      - {label: "50/30/5", set: {"stages[0].solver.params.max_iterations": 50, "stages[1].solver.params.max_iterations": 30}}
      - {label: "30/30/5", set: {"stages[0].solver.params.max_iterations": 30, "stages[1].solver.params.max_iterations": 30}}
  - base: ../pipelines/ceres.yaml
    label: cost-aware A*
    set: *settings
    local_planner: {plugin: astar, params: {resolution: 0.2}}
  - base: ../pipelines/ceres.yaml
    label: cost-aware Lazy Theta*
    set: *settings
    local_planner: {plugin: lazy_theta_star, params: {resolution: 0.2}}
scenarios:
  - {file: ../scenarios/s1_corridor_one_obstacle.yaml, label: S1}
  - {file: ../scenarios/s2_corridor_obstacles.yaml, label: S2}
paper:
  source: "C-3TO paper, Table III (the baselines: Gil et al.'s cost-aware A* and Lazy Theta* on a local grid from the network)"
  hardware: "AMD Ryzen 7 7735HS CPU 3.20 GHz, 32 GB RAM, dockerised Ubuntu 20.04 (CPU, not CUDA)"
  rows:
    - {match: {label: "C-3TO 50/50/5"}, scenario: S1, loop_ms: [358, 285, 531], clearance_m: [1.16, 1.11], length_m: 3.16}
    - {match: {label: "C-3TO 50/30/5"}, scenario: S1, loop_ms: [268, 184, 374], clearance_m: [1.04, 0.90], length_m: 3.22}
    - {match: {label: "C-3TO 30/30/5"}, scenario: S1, loop_ms: [254, 154, 362], clearance_m: [0.94, 0.88], length_m: 3.14}
    - {match: {label: "cost-aware A*"}, scenario: S1, loop_ms: [196, 164, 216], clearance_m: [1.36, 1.14], length_m: 3.97}
    - {match: {label: "cost-aware Lazy Theta*"}, scenario: S1, loop_ms: [204, 171, 246], clearance_m: [1.37, 1.22], length_m: 3.60}
    - {match: {label: "C-3TO 50/50/5"}, scenario: S2, loop_ms: [364, 260, 516], clearance_m: [1.10, 0.82], length_m: 3.28}
    - {match: {label: "C-3TO 50/30/5"}, scenario: S2, loop_ms: [274, 186, 400], clearance_m: [1.06, 0.85], length_m: 3.28}
    - {match: {label: "C-3TO 30/30/5"}, scenario: S2, loop_ms: [266, 154, 402], clearance_m: [0.97, 0.88], length_m: 3.15}
    - {match: {label: "cost-aware A*"}, scenario: S2, loop_ms: [207, 160, 308], clearance_m: [1.10, 0.70], length_m: 3.64}
    - {match: {label: "cost-aware Lazy Theta*"}, scenario: S2, loop_ms: [197, 185, 223], clearance_m: [1.14, 0.66], length_m: 3.62}
