# The paper's Table II: iter_ini x iter_main x n_ESDF (sigma = 1.5) on the neural ESDF, and the
# precalculated (exact) field with n_ESDF = 20 and no iteration limit, 20 warm plans each, the
# paper's published figures beside ours.
#   c3to bench examples/bench/paper_table2.yaml --out out/paper_table2
# Scenario: the paper's experiment plans "with the same local start and local goal and an
# unmapped obstacle between them" in a building model; ours is S1 (a pole across the straight
# path in a corridor). The SIREN (4 x 256, the plugin's default network) is trained online from 5
# simulated LiDAR scans of S1 with a 10 cm voxel ESDF as its teacher (the paper's design), one
# training round per scan of the plugin's default 50 steps, with ~4700 samples per step instead
# of the default 17000 so that training takes under a minute on one core (with 20 steps per
# round S2's network read the gaps between its obstacles up to 0.68 m off and every C-3TO plan
# of paper_table3.yaml was refused as in_collision); it is built once and shared by every
# neural-ESDF configuration.
name: paper_table2
description: >-
  Table II of the C-3TO paper: optimiser iterations (iter_ini, iter_main) and neural ESDF samples
  (n_ESDF) on S1, sigma 1.5, against the precalculated exact field.
repetitions: 20
start: free    # the paper plans from a free start: the optimiser picks the start velocity
pipelines:
  - base: ../pipelines/ceres.yaml
    label: precalculated ESDF
    set:
      stages[0].solver.params.max_iterations: 1000   # "without limiting the optimizer iterations"
      stages[1].solver.params.max_iterations: 1000
      stages[1].costs[1].samples: 20
  - base: ../pipelines/ceres.yaml
    label: neural ESDF
    set:
      stages[1].costs[1].sigma: 1.5
      field:
        plugin: siren_field
        params: {bounds_min: [-3.0, -4.5, -0.5], bounds_max: [13.0, 4.5, 4.5], max_range: 15.0, rays: 150,
                 points_per_ray: 10, surface_samples: 800, free_samples: 2400, threads: 1, evaluator: fused}
        teacher:
          plugin: voxel_esdf_field
          params: {voxel_size: 0.1, free_ray_radius_voxels: 1.0, max_range: 20.0,
                   bounds_min: [-3.0, -4.5, -0.5], bounds_max: [13.0, 4.5, 4.5]}
    grid:
      iter_ini: {key: "stages[0].solver.params.max_iterations", values: [50, 30]}
      iter_main: {key: "stages[1].solver.params.max_iterations", values: [50, 30, 10]}
      n_ESDF: {key: "stages[1].costs[1].samples", values: [15, 5]}
scenarios:
  - file: ../scenarios/s1_corridor_one_obstacle.yaml
    label: S1
    scans: [[-1.0, 0.0, 1.5], [0.0, 0.0, 1.5], [1.2, -1.0, 1.5], [2.5, -0.9, 1.5], [4.0, 0.0, 1.5]]
paper:
  source: "C-3TO paper, Table II (means over 20 optimisation loops; the building scenario)"
  hardware: "AMD Ryzen 7 7735HS CPU 3.20 GHz, 32 GB RAM, dockerised Ubuntu 20.04 (CPU, not CUDA)"
  rows:
    - {match: {label: precalculated ESDF}, loop_ms: [1544, 1025, 2071], clearance_m: [1.00, 0.72], length_m: 4.39}
    - {match: {iter_ini: 50, iter_main: 50, n_ESDF: 15}, loop_ms: [845, 819, 875], clearance_m: [0.97, 0.67], length_m: 4.58}
    - {match: {iter_ini: 50, iter_main: 50, n_ESDF: 5}, loop_ms: [418, 327, 576], clearance_m: [1.04, 0.82], length_m: 4.54}
    - {match: {iter_ini: 50, iter_main: 30, n_ESDF: 15}, loop_ms: [712, 561, 1198], clearance_m: [0.93, 0.64], length_m: 4.30}
    - {match: {iter_ini: 50, iter_main: 30, n_ESDF: 5}, loop_ms: [341, 237, 551], clearance_m: [0.98, 0.73], length_m: 4.49}
    - {match: {iter_ini: 50, iter_main: 10, n_ESDF: 15}, loop_ms: [278, 178, 386], clearance_m: [0.75, 0.43], length_m: 4.04}
    - {match: {iter_ini: 50, iter_main: 10, n_ESDF: 5}, loop_ms: [124, 51, 184], clearance_m: [0.71, 0.46], length_m: 4.08}
    - {match: {iter_ini: 30, iter_main: 50, n_ESDF: 15}, loop_ms: [875, 712, 1201], clearance_m: [0.97, 0.69], length_m: 4.43}
    - {match: {iter_ini: 30, iter_main: 50, n_ESDF: 5}, loop_ms: [487, 341, 763], clearance_m: [1.04, 0.85], length_m: 4.74}
    - {match: {iter_ini: 30, iter_main: 30, n_ESDF: 15}, loop_ms: [697, 498, 946], clearance_m: [0.95, 0.64], length_m: 4.37}
    - {match: {iter_ini: 30, iter_main: 30, n_ESDF: 5}, loop_ms: [303, 203, 423], clearance_m: [0.90, 0.64], length_m: 4.42}
    - {match: {iter_ini: 30, iter_main: 10, n_ESDF: 15}, loop_ms: [271, 129, 403], clearance_m: [0.74, 0.37], length_m: 4.13}
    - {match: {iter_ini: 30, iter_main: 10, n_ESDF: 5}, loop_ms: [110, 53, 161], clearance_m: [0.69, 0.43], length_m: 3.97}
