# Written by scripts/atlas_missions.py --seed 1 (do not edit by hand).
name: atlas_doors_01
description: >-
  Atlas building (Atlas_8_puertas_02.bt), ground floor: goal only from one room to another
  through a door (0.50 m of map clearance at its narrowest on the way), a path of about
  26 m, with 2 obstacle(s) the map does not hold standing in a corridor on the way. The
  map and the obstacles are the ground truth; the prior map is the map alone. Set C3TO_DATA
  to the folder that holds Atlas_8_puertas_02.bt.
start: [193.50, 76.70, 1.0]
goal: [192.90, 95.70, 1.0]
ground_truth_file: ${C3TO_DATA}/Atlas_8_puertas_02.bt
robot_radius: 0.2
world:
  - {type: cylinder, centre: [196.72, 80.22, 1.5], radius: 0.2, height: 3.0, mapped: false}
  - {type: box, centre: [198.06, 85.06, 1.0], size: [0.4, 0.5, 2.0], mapped: false}
