# A tiny accuracy bench for the tests: the exact field, a 20 cm voxel ESDF from two scans and a
# field that cannot be built (its world file is missing), measured on a 20 cm grid over the
# bounds of Voxblox's simulation world.
name: accuracy_tiny
description: The exact field, a coarse voxel ESDF and a broken field against the exact distance.
mode: accuracy
accuracy: {resolution: 0.2, range: 1.8}
pipelines:
  - file: ../../../examples/pipelines/ceres.yaml
    label: exact
  - base: ../../../examples/pipelines/ceres.yaml
    label: voxel
    set:
      field: {plugin: voxel_esdf_field, params: {voxel_size: 0.2, free_ray_radius_voxels: 1.0, max_range: 20.0}}
  - base: ../../../examples/pipelines/ceres.yaml
    label: broken
    set: {field.params.world_file: /nonexistent/world.yaml}
scenarios:
  - file: ../../../examples/scenarios/voxblox_sim_world.yaml
    label: sim
    scans: [[-3.0, -1.5, 1.5], [2.5, -2.5, 1.0]]
