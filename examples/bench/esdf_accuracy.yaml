# How close each distance field comes to the exact distance, after Voxblox's simulation_eval: its
# world (examples/scenarios/voxblox_sim_world.yaml) mapped from the same 10 simulated LiDAR scans
# (plan mode's 32-ring LiDAR), then every field queried at the voxel centres of a 5 cm grid over
# the world's bounds and compared with the exact signed distance d.
#   c3to bench examples/bench/esdf_accuracy.yaml --out out/esdf_accuracy
# summary.md has a table per scenario: the points kept, MAE, RMSE, bias (> 0: the field reads
# farther from obstacles than they are), 95th percentile and max of |error| in millimetres, the
# map-update time (integration and training) and the field's memory, under two masks:
#   - observed, 0 <= d < 1.8 m: Voxblox's rule, every point the field reports as observed within
#     1.8 m of a surface, outside the solids, whatever the sign of the estimate;
#   - strict: of those, only the points the field reads as free (estimate > 0).
# The exact field (analytic_field on the same world) is the sanity row: its errors must be 0.
# The scan positions are at least 0.5 m from every surface. The whole bench takes about half a
# minute on a shared 2-core machine, more than half of it the SIREN's training.
name: esdf_accuracy
description: >-
  Voxel ESDF (5 and 10 cm), OctoMap EDT (10 cm), a SIREN taught by a 10 cm voxel ESDF and the exact
  field against the exact distance of Voxblox's simulation world, on a 5 cm grid.
mode: accuracy
accuracy: {resolution: 0.05, range: 1.8}   # the box: the world's bounds, (-5, -5, -1) .. (5, 5, 6) m
pipelines:
  - file: ../pipelines/ceres.yaml
    label: analytic (exact)
  - base: ../pipelines/ceres.yaml
    label: voxel_esdf
    set:
      # free_ray_radius_voxels 1: a ray frees every voxel whose centre it passes within a voxel of,
      # so that the gaps between the rings far from the sensor are observed too.
      field:
        plugin: voxel_esdf_field
        params: {free_ray_radius_voxels: 1.0, max_range: 20.0, bounds_min: [-5.0, -5.0, -1.0], bounds_max: [5.0, 5.0, 6.0]}
    grid:
      voxel: {key: field.params.voxel_size, values: [0.05, 0.1]}
  - base: ../pipelines/ceres.yaml
    label: octomap 10 cm
    set:
      # unknown_space: free, so that the distances are to the obstacles the scans saw (as the voxel
      # ESDF's): under `occupied` the unseen gaps between the rings are obstacles of the EDT.
      field:
        plugin: octomap_field
        params: {resolution: 0.1, unknown_space: free, max_range: 20.0, bounds_min: [-5.0, -5.0, -1.0],
                 bounds_max: [5.0, 5.0, 6.0]}
  - base: ../pipelines/ceres.yaml
    label: siren (voxel teacher)
    set:
      # A small budget: a 3 x 128 network, one round of epochs_initial steps per scan (all 10 as
      # initial updates), ~3900 samples per step, about 20 s of training on one core (threads 1:
      # deterministic). Three times the steps took 50 s for 12 % less MAE. Learning rates (one run,
      # machine shared): this network 137 mm MAE at 4e-4, 152 mm at the default 1e-4; the paper's
      # 4 x 256 132 mm at 1e-4 (366 mm at 4e-4) after 4x the training (102 s against 24 s).
      field:
        plugin: siren_field
        params: {hidden_layers: 3, hidden_width: 128, epochs_initial: 100, initial_updates: 10, learning_rate: 4.0e-4, rays: 150,
                 points_per_ray: 10, surface_samples: 800, free_samples: 1600, max_range: 20.0, threads: 1,
                 bounds_min: [-5.0, -5.0, -1.0], bounds_max: [5.0, 5.0, 6.0]}
        teacher:
          plugin: voxel_esdf_field
          params: {voxel_size: 0.1, free_ray_radius_voxels: 1.0, max_range: 20.0,
                   bounds_min: [-5.0, -5.0, -1.0], bounds_max: [5.0, 5.0, 6.0]}
scenarios:
  - file: ../scenarios/voxblox_sim_world.yaml
    label: voxblox sim
    scans: [[-3.0, -1.5, 1.5], [2.5, -2.5, 1.0], [3.0, 2.5, 2.0], [-1.0, 3.0, 1.0], [-3.0, 1.0, 3.0],
            [0.5, 2.8, 3.5], [2.8, -0.5, 3.2], [-2.8, -3.2, 0.6], [1.5, 3.0, 0.8], [-0.5, -2.9, 2.8]]
