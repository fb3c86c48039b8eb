name: atlas_mission_1
description: >-
  The Atlas building of Atlas_8_puertas_02.bt (OctoMap, 0.2 m, 212 x 169 x 9 m:
  corridors, rooms and doors), from a north room to a south room, goal only: the pipeline's global planner finds
  the way through the doors on the map. The map is the ground truth and the prior map. Set
  C3TO_DATA to the folder that holds Atlas_8_puertas_02.bt.
start: [195.0, 30.0, 1.0]
goal: [196.0, -30.0, 1.0]
ground_truth_file: ${C3TO_DATA}/Atlas_8_puertas_02.bt
robot_radius: 0.3
world: []
