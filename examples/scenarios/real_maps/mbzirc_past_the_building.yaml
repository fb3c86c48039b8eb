name: mbzirc_past_the_building
description: >-
  The MBZIRC challenge 3 arena of mbzirc_challenge3.bt (OctoMap, 0.2 m, 68 x 48 x 20 m: a
  multi-storey building with rooms and doors, four corner towers; mapped from the corners, so
  much of it is unknown), from the south-west to the north-east, past the building and between the corner towers. Goal only: the pipeline's global planner finds the way on the
  map. The map is the ground truth and the prior map. Set C3TO_DATA to the folder that holds
  mbzirc_challenge3.bt.
start: [-20.0, -10.0, 2.0]
goal: [22.0, 15.0, 2.0]
ground_truth_file: ${C3TO_DATA}/mbzirc_challenge3.bt
robot_radius: 0.3
world: []
