name: s1_goal_only
description: S1 with only a goal; a flight plans the global path with the pipeline's global_planner on the prior map (which lacks the pole) and replans it when the map shows the pole on it.
start: [0.0, 0.0, 1.5]
goal: [10.0, 0.0, 1.5]
world:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}              # the floor
  - {type: box, centre: [5.0, 3.75, 2.0], size: [14.0, 0.5, 4.0]}   # left wall
  - {type: box, centre: [5.0, -3.75, 2.0], size: [14.0, 0.5, 4.0]}  # right wall
  - {type: cylinder, centre: [1.5, 0.15, 2.0], radius: 0.3, height: 4.0, mapped: false}  # the unmapped pole across the path
