# The same planner (Ceres, 50/50/5, sigma 1.5) on the fields built from the same 5 simulated
# LiDAR scans of S1 (the exact field needs none), and the SIREN queried four ways: single plans,
# so that the evaluators' cost is measured side by side (fields_ab.yaml flies closed loops).
#   c3to bench examples/bench/siren_evaluators.yaml --out out/siren_evaluators
# The SIREN rows say what evaluates the network: "fused" is the plugin's own float32 forward +
# backward pass (the widest SIMD kernels the CPU runs: the field column names AVX-512 or AVX2),
# "autograd" one batched libtorch forward + autograd call per query (the fair libtorch
# baseline), "autograd_pointwise" one libtorch forward + backward per point, the way the
# authors' code did it (robotics-upo/Heuristic_path_planners,
# include/local_planner_optimizer/ceres_constraint_4_cont_dist_to_obstacle_segment.hpp,
# CeresESDFUpdate::PrepareForEvaluation: the per-point loop, kept there commented out beside
# the batched call that replaced it). Training is deterministic (threads: 1, one seed), so the
# four rows plan on the same network, trained once for each.
name: siren_evaluators
description: >-
  One planner on the exact field, a voxel ESDF, an OctoMap EDT and a SIREN queried by the fused
  AVX-512 and AVX2 kernels, batched libtorch autograd and per-point libtorch autograd, on S1.
repetitions: 10
pipelines:
  - file: ../pipelines/ceres.yaml
    label: analytic (exact)
  - base: ../pipelines/ceres.yaml
    label: voxel_esdf 10 cm
    set:
      field:
        plugin: voxel_esdf_field
        params: {voxel_size: 0.1, free_ray_radius_voxels: 0.3, max_range: 20.0,
                 bounds_min: [-3.0, -4.5, -0.5], bounds_max: [13.0, 4.5, 4.5]}
  - base: ../pipelines/ceres.yaml
    label: octomap 10 cm
    set:
      field:
        plugin: octomap_field
        params: {resolution: 0.1, max_distance: 2.0, max_range: 20.0,
                 bounds_min: [-3.0, -4.5, -0.5], bounds_max: [13.0, 4.5, 4.5]}
  - base: ../pipelines/ceres.yaml
    label: siren
    set:
      field:
        plugin: siren_field
        params: {bounds_min: [-3.0, -4.5, -0.5], bounds_max: [13.0, 4.5, 4.5], max_range: 15.0, rays: 150,
                 points_per_ray: 10, surface_samples: 800, free_samples: 2400, epochs_initial: 20, threads: 1}
        teacher:
          plugin: voxel_esdf_field
          params: {voxel_size: 0.1, free_ray_radius_voxels: 1.0, max_range: 20.0,
                   bounds_min: [-3.0, -4.5, -0.5], bounds_max: [13.0, 4.5, 4.5]}
    variants:
      - {label: "fused AVX-512", set: {field.params.evaluator: fused, field.params.fused_kernel: avx512}}
      - {label: "fused AVX2", set: {field.params.evaluator: fused, field.params.fused_kernel: avx2}}
      - {label: "libtorch batched autograd", set: {field.params.evaluator: autograd}}
      - {label: "libtorch point-by-point autograd (authors' path)", set: {field.params.evaluator: autograd_pointwise}}
scenarios:
  - file: ../scenarios/s1_corridor_one_obstacle.yaml
    label: S1
    scans: [[-1.0, 0.0, 1.5], [0.0, 0.0, 1.5], [1.2, -1.0, 1.5], [2.5, -0.9, 1.5], [4.0, 0.0, 1.5]]
