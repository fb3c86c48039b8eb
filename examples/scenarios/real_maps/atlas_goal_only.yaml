name: atlas_goal_only
description: >-
  The Atlas building of Atlas_8_puertas_02.bt (OctoMap, 0.2 m, 212 x 169 x 9 m:
  corridors, rooms and doors), from a hall to a room 24 m north of it, goal only: the pipeline's
  global planner finds the way on the map. Most of the building's rooms cannot be reached by a
  0.3 m robot in this map: their doors leave 0.20 m of clearance at 0.2 m resolution (the global
  planner names the passage, e.g. [197.6, 24.4, 1.0] for the room at [195, 30, 1]). The map is the ground truth and the prior map. Set
  C3TO_DATA to the folder that holds Atlas_8_puertas_02.bt.
start: [199.0, 21.0, 1.0]
goal: [196.0, 45.0, 1.0]
ground_truth_file: ${C3TO_DATA}/Atlas_8_puertas_02.bt
robot_radius: 0.3
world: []
