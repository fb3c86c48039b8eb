name: building_corridor
description: >-
  Down the corridor of the generated indoor building (examples/worlds/building.obj, made by
  scripts/make_building.py: 2 m wide, 15.8 m long, doors to three rooms on each side) from its
  west end to its east end. The mesh is the ground truth (the LiDAR scans it, clearance is
  measured to it); the map starts empty. Fly with examples/pipelines/flight_voxel.yaml or
  flight_octomap.yaml.
start: [1.0, 0.0, 1.2]
ground_truth_file: ../worlds/building.obj
robot_radius: 0.3
world: []
global_path:
  - [1.0, 0.0, 1.2]
  - [1.5, 0.0, 1.2]
  - [2.0, 0.0, 1.2]
  - [2.5, 0.0, 1.2]
  - [3.0, 0.0, 1.2]
  - [3.5, 0.0, 1.2]
  - [4.0, 0.0, 1.2]
  - [4.5, 0.0, 1.2]
  - [5.0, 0.0, 1.2]
  - [5.5, 0.0, 1.2]
  - [6.0, 0.0, 1.2]
  - [6.5, 0.0, 1.2]
  - [7.0, 0.0, 1.2]
  - [7.5, 0.0, 1.2]
  - [8.0, 0.0, 1.2]
  - [8.5, 0.0, 1.2]
  - [9.0, 0.0, 1.2]
  - [9.5, 0.0, 1.2]
  - [10.0, 0.0, 1.2]
  - [10.5, 0.0, 1.2]
  - [11.0, 0.0, 1.2]
  - [11.5, 0.0, 1.2]
  - [12.0, 0.0, 1.2]
  - [12.5, 0.0, 1.2]
  - [13.0, 0.0, 1.2]
  - [13.5, 0.0, 1.2]
  - [14.0, 0.0, 1.2]
  - [14.5, 0.0, 1.2]
