name: geb079_flight
description: >-
  A closed-loop flight through the real corridor of Freiburg building 079 (geb079.bt from
  Debian's liboctomap-dev, 0.08 m) from its west end (x = -5) to its east end (x = 27). The
  OctoMap is both the ground truth (its occupied leaves as boxes: the LiDAR scans them and the
  clearance is measured to them) and the prior map (c3to fly --prior-survey scans it into the
  pipeline's field). Fly it with any flight pipeline, e.g. examples/pipelines/flight_octomap.yaml
  (examples/bench/real_maps.yaml).
start: [-5.0, -0.1, 1.2]
global_path_file: geb079_corridor_path.csv
ground_truth_file: /usr/share/doc/liboctomap-dev/examples/data/geb079.bt
robot_radius: 0.25
world: []
