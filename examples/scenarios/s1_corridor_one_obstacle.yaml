name: s1_corridor_one_obstacle
description: A 7 m wide corridor with a floor; one pole (a vertical cylinder) stands on the straight global path (the paper's S1 idea).
start: [0.0, 0.0, 1.5]
global_path: [[0.0, 0.0, 1.5], [0.5, 0.0, 1.5], [1.0, 0.0, 1.5], [1.5, 0.0, 1.5], [2.0, 0.0, 1.5],
              [2.5, 0.0, 1.5], [3.0, 0.0, 1.5], [3.5, 0.0, 1.5], [4.0, 0.0, 1.5], [5.0, 0.0, 1.5],
              [6.0, 0.0, 1.5], [8.0, 0.0, 1.5], [10.0, 0.0, 1.5]]
world:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}              # the floor
  - {type: box, centre: [5.0, 3.75, 2.0], size: [14.0, 0.5, 4.0]}   # left wall
  - {type: box, centre: [5.0, -3.75, 2.0], size: [14.0, 0.5, 4.0]}  # right wall
  - {type: cylinder, centre: [1.5, 0.15, 2.0], radius: 0.3, height: 4.0, mapped: false}  # the unmapped pole across the path
