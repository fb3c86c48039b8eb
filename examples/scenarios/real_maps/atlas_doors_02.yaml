# Written by scripts/atlas_missions.py --seed 1 (do not edit by hand).
name: atlas_doors_02
description: >-
  Atlas building (Atlas_8_puertas_02.bt), ground floor: goal only from one room to another
  through a door (0.36 m of map clearance at its narrowest on the way), a path of about
  19 m, with 2 obstacle(s) the map does not hold standing in a corridor on the way. The
  map and the obstacles are the ground truth; the prior map is the map alone. Set C3TO_DATA
  to the folder that holds Atlas_8_puertas_02.bt.
start: [203.70, -53.10, 1.0]
goal: [195.90, -66.90, 1.0]
ground_truth_file: ${C3TO_DATA}/Atlas_8_puertas_02.bt
robot_radius: 0.2
world:
  - {type: cylinder, centre: [198.22, -57.60, 1.5], radius: 0.2, height: 3.0, mapped: false}
  - {type: box, centre: [195.97, -63.76, 1.0], size: [0.4, 0.5, 2.0], mapped: false}
