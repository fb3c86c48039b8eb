name: geb079_unmapped
description: >-
  The geb079 corridor flight (geb079_flight.yaml) with two obstacles the map does not hold, as S2
  places them in its corridor: a cabinet against the north wall at x = 8 and a pole south of the
  centre line at x = 20, each leaving a passage of about 1.35 m beside it. The OctoMap and the
  obstacles are one ground truth (the LiDAR sees both, clearance is measured to both); the prior
  map is the OctoMap alone, so the global path runs through both obstacles and the flight has to
  find its way round them. Fly it with any flight pipeline and --prior-survey (examples/bench/real_maps.yaml).
start: [-5.0, -0.1, 1.2]
global_path_file: geb079_corridor_path.csv
ground_truth_file: /usr/share/doc/liboctomap-dev/examples/data/geb079.bt
robot_radius: 0.25
world:
  - {type: box, centre: [8.0, 0.55, 1.0], size: [0.4, 0.5, 2.0], mapped: false}
  - {type: cylinder, centre: [20.0, -0.5, 1.2], radius: 0.2, height: 2.4, mapped: false}
