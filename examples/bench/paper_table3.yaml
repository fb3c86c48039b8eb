# The paper's Table III: its three bold configurations (iter_ini/iter_main/n_ESDF 50/50/5,
# 50/30/5, 30/30/5, sigma 1.5) against the cost-aware grid A* and Lazy Theta* planners of
# Gil et al. run as local planners in the same 6 x 6 x 3.2 m window, all on one neural ESDF per
# scenario, on S1 and S2, 20 warm plans each.
#   c3to bench examples/bench/paper_table3.yaml --out out/paper_table3
# The grid planners sample the window's grid from the field on every plan (as the baselines
# sample their local grid from the network each loop) and search it at 0.2 m; their loop time is
# goal selection + grid + search. Their paths are polylines: no velocity, acceleration or jerk.
# The SIREN is the one of paper_table2.yaml (5 scans, voxel ESDF teacher), trained per scenario.
name: paper_table3
description: >-
  Table III of the C-3TO paper: C-3TO at 50/50/5, 50/30/5 and 30/30/5 against grid A* and
  Lazy Theta* in the local window, on S1 and S2, one neural ESDF per scenario.
repetitions: 20
start: free    # the paper plans from a free start: the optimiser picks the start velocity
pipelines:
  - base: ../pipelines/ceres.yaml
    label: C-3TO
    set: &siren_field
      stages[1].costs[1].sigma: 1.5
      stages[1].costs[1].samples: 5
      field:
        plugin: siren_field
        params: {bounds_min: [-3.0, -4.5, -0.5], bounds_max: [13.0, 4.5, 4.5], max_range: 15.0, rays: 150,
                 points_per_ray: 10, surface_samples: 800, free_samples: 2400, threads: 1, evaluator: fused}
        teacher:
          plugin: voxel_esdf_field
          params: {voxel_size: 0.1, free_ray_radius_voxels: 1.0, max_range: 20.0,
                   bounds_min: [-3.0, -4.5, -0.5], bounds_max: [13.0, 4.5, 4.5]}
    variants:
      - {label: "50/50/5", set: {"stages[0].solver.params.max_iterations": 50, "stages[1].solver.params.max_iterations": 50}}
      - {label: "50/30/5", set: {"stages[0].solver.params.max_iterations": 50, "stages[1].solver.params.max_iterations": 30}}
      - {label: "30/30/5", set: {"stages[0].solver.params.max_iterations": 30, "stages[1].solver.params.max_iterations": 30}}
  - base: ../pipelines/ceres.yaml
    label: cost-aware A*
    set: *siren_field
    local_planner: {plugin: astar, params: {resolution: 0.2}}
  - base: ../pipelines/ceres.yaml
    label: cost-aware Lazy Theta*
    set: *siren_field
    local_planner: {plugin: lazy_theta_star, params: {resolution: 0.2}}
scenarios:
  - file: ../scenarios/s1_corridor_one_obstacle.yaml
    label: S1
    scans: [[-1.0, 0.0, 1.5], [0.0, 0.0, 1.5], [1.2, -1.0, 1.5], [2.5, -0.9, 1.5], [4.0, 0.0, 1.5]]
  - file: ../scenarios/s2_corridor_obstacles.yaml
    label: S2
    scans: [[-1.0, 0.0, 1.5], [0.0, 0.0, 1.5], [1.2, -1.0, 1.5], [2.5, -0.9, 1.5], [4.0, 0.0, 1.5]]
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
