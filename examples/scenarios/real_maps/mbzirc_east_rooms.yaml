name: mbzirc_east_rooms
description: >-
  The MBZIRC challenge 3 arena of mbzirc_challenge3.bt (OctoMap, 0.2 m, 68 x 48 x 20 m: a
  multi-storey building with rooms and doors, four corner towers; mapped from the corners, so
  much of it is unknown), from the north-east along the building's north side, in at the gap between its west hall and east wing, down the corridor and through two turns to a room of the east wing. Goal only: the pipeline's global planner finds the way on the
  map. The map is the ground truth and the prior map. Set C3TO_DATA to the folder that holds
  mbzirc_challenge3.bt.
start: [25.0, 15.0, 2.0]
goal: [7.5, 5.0, 1.8]
ground_truth_file: ${C3TO_DATA}/mbzirc_challenge3.bt
robot_radius: 0.3
world: []
