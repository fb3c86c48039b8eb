name: geb079_corridor
description: >-
  The real corridor of Freiburg building 079 (geb079.bt from Debian's liboctomap-dev, 0.08 m),
  about 2 m wide; fly its centre line from the west end (x = -5) to the east end (x = 27).
  Plan with examples/pipelines/octomap_geb079.yaml. There is no exact world: clearance comes
  from the map's EDT (the planner's report); the ground-truth clearance reads inf.
start: [-5.0, -0.1, 1.2]
global_path_file: geb079_corridor_path.csv
world: []
