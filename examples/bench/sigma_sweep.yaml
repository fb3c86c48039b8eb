# The barrier threshold sigma (1.5, 2.0, 2.5 m): how far the trajectory keeps from the unmapped
# obstacles (the paper's Figs. 6-7), on the exact field and on a voxel ESDF built from 5 scans.
#   c3to bench examples/bench/sigma_sweep.yaml --out out/sigma_sweep
name: sigma_sweep
description: The esdf_barrier threshold sigma 1.5 / 2.0 / 2.5 m at 50/50/5 on S1 and S2, exact and voxel fields.
repetitions: 10
pipelines:
  - base: ../pipelines/ceres.yaml
    label: exact
    grid:
      sigma: {key: "stages[1].costs[1].sigma", values: [1.5, 2.0, 2.5]}
  - base: ../pipelines/ceres.yaml
    label: voxel
    set:
      field:
        plugin: voxel_esdf_field
        params: {voxel_size: 0.1, free_ray_radius_voxels: 0.3, max_range: 20.0,
                 bounds_min: [-3.0, -4.5, -0.5], bounds_max: [13.0, 4.5, 4.5]}
    grid:
      sigma: {key: "stages[1].costs[1].sigma", values: [1.5, 2.0, 2.5]}
scenarios:
  - file: ../scenarios/s1_corridor_one_obstacle.yaml
    label: S1
    scans: [[-1.0, 0.0, 1.5], [0.0, 0.0, 1.5], [1.2, -1.0, 1.5], [2.5, -0.9, 1.5], [4.0, 0.0, 1.5]]
  - file: ../scenarios/s2_corridor_obstacles.yaml
    label: S2
    scans: [[-1.0, 0.0, 1.5], [0.0, 0.0, 1.5], [1.2, -1.0, 1.5], [2.5, -0.9, 1.5], [4.0, 0.0, 1.5]]
