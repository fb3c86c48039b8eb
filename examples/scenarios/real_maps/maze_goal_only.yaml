name: maze_goal_only
description: >-
  The maze arena of maze.bt (OctoMap, 0.195 m, 50 x 50 x 7 m; its floor is at
  z = 2 m, its walls thin and 5 m high) from the south-west corner to the north-east one, goal
  only: the pipeline's global planner finds the way (about 91 m) on the map. The map is the
  ground truth and the prior map. Set C3TO_DATA to the folder that holds maze.bt.
start: [2.0, 2.0, 4.0]
goal: [47.5, 47.0, 4.0]
ground_truth_file: ${C3TO_DATA}/maze.bt
robot_radius: 0.3
world: []
