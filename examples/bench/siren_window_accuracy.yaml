# The SIREN taught by a voxel ESDF against its teacher and the exact distance, in the local
# planner's window at the first plan (6 x 6 x 3.2 m round the start): S1 and S2 mapped from the
# same 5 simulated LiDAR scans along the first metres, five generated indoor floors from scans
# on their path's waypoints every metre up to 4 m (plan mode's 32-ring LiDAR), every field
# queried at the voxel centres of a 5 cm grid of the window. No field is given bounds: each
# takes its extent from what it observed, as in flight.
#   c3to bench examples/bench/siren_window_accuracy.yaml --out out/siren_window_accuracy
# Compare on the "swept" mask (the points a mapping ray passed, the same for every field): the
# SIREN counts its whole box of hits and sensor positions as observed, the voxel map only the
# voxels its rays reached, so the "observed" rows cover different points (docs/bench.md).
# Training is deterministic (threads: 1, one seed). The variants try what the defaults leave out:
# teacher samples in the window round the latest sensor positions (window_free_fraction), inputs
# normalised by a fixed 8 m (input_half_size) and a larger budget per scan.
name: siren_window_accuracy
description: >-
  The voxel-taught SIREN (the paper's 4 x 256 and the flight pipeline's 3 x 128) against its 10 cm
  voxel teacher and the exact field in the planning window of S1, S2 and five indoor floors.
mode: accuracy
accuracy: {resolution: 0.05, range: 2.0, window: [6.0, 6.0, 3.2]}
pipelines:
  - file: ../pipelines/ceres.yaml
    label: analytic (exact)
  - base: ../pipelines/ceres.yaml
    label: voxel_esdf 10 cm (the teacher)
    set:
      field:
        plugin: voxel_esdf_field
        params: {voxel_size: 0.1, free_ray_radius_voxels: 1.0, max_range: 20.0}
  - base: ../pipelines/ceres.yaml
    label: siren 4 x 256 (voxel teacher)
    set:
      # planner_fields_benchmark's training: the defaults (4 x 256, 50 steps per scan) with ~4700
      # samples per step.
      field:
        plugin: siren_field
        params: {max_range: 15.0, rays: 150, points_per_ray: 10, surface_samples: 800, free_samples: 2400, threads: 1}
        teacher:
          plugin: voxel_esdf_field
          params: {voxel_size: 0.1, free_ray_radius_voxels: 1.0, max_range: 20.0}
    variants:
      - {label: "defaults"}
      # Half the free samples in the window round the round's sensors (where the planner queries).
      - {label: "window samples", set: {field.params.window_free_fraction: 0.5}}
      # And the inputs normalised by 8 m, not by the box that the 15 m range makes ~35 m long.
      - {label: "window samples, 8 m inputs", set: {field.params.window_free_fraction: 0.5, field.params.input_half_size: 8.0}}
      # And three times the steps per scan.
      - {label: "window samples, 8 m inputs, 150 steps", set: {field.params.window_free_fraction: 0.5,
                                                              field.params.input_half_size: 8.0, field.params.epochs_initial: 150}}
  - base: ../pipelines/ceres.yaml
    label: siren 3 x 128 (flight preset, voxel teacher)
    set:
      # flight_siren_voxel.yaml's network and budget for the survey rounds (250 steps per scan).
      field:
        plugin: siren_field
        params: {hidden_layers: 3, hidden_width: 128, epochs_initial: 250, initial_updates: 6, learning_rate: 4.0e-4,
                 recent_surface_fraction: 0.5, rays: 150, points_per_ray: 10, surface_samples: 800, free_samples: 800,
                 max_range: 10.0, threads: 1}
        teacher:
          plugin: voxel_esdf_field
          params: {voxel_size: 0.1, free_ray_radius_voxels: 1.0, max_range: 10.0}
    variants:
      - {label: "defaults"}
      - {label: "window samples, 8 m inputs", set: {field.params.window_free_fraction: 0.5, field.params.input_half_size: 8.0}}
scenarios:
  - file: ../scenarios/s1_corridor_one_obstacle.yaml
    label: S1
    scans: [[-1.0, 0.0, 1.5], [0.0, 0.0, 1.5], [1.2, -1.0, 1.5], [2.5, -0.9, 1.5], [4.0, 0.0, 1.5]]
  - file: ../scenarios/s2_corridor_obstacles.yaml
    label: S2
    scans: [[-1.0, 0.0, 1.5], [0.0, 0.0, 1.5], [1.2, -1.0, 1.5], [2.5, -0.9, 1.5], [4.0, 0.0, 1.5]]
  - file: ../scenarios/indoor.yaml
    label: indoor
    seeds: [1, 2, 3, 4, 5]
    scans: {path_spacing: 1.0, path_length: 4.0}
