name: pole_field
description: A field of thin poles (radius 0.15 m) about 2.5 m apart across the S1 corridor; the straight global path passes 5 cm from the axis of every other row's pole, and several poles lie within each local window.
start: [0.0, 0.0, 1.5]
global_path: [[0.0, 0.0, 1.5], [0.5, 0.0, 1.5], [1.0, 0.0, 1.5], [1.5, 0.0, 1.5], [2.0, 0.0, 1.5],
              [2.5, 0.0, 1.5], [3.0, 0.0, 1.5], [3.5, 0.0, 1.5], [4.0, 0.0, 1.5], [5.0, 0.0, 1.5],
              [6.0, 0.0, 1.5], [8.0, 0.0, 1.5], [10.0, 0.0, 1.5]]
world:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}              # the floor
  - {type: box, centre: [5.0, 3.75, 2.0], size: [14.0, 0.5, 4.0]}   # left wall
  - {type: box, centre: [5.0, -3.75, 2.0], size: [14.0, 0.5, 4.0]}  # right wall
  # Rows 2.2 m apart in x, poles 2.5 m apart in y, alternate rows shifted by 1.25 m (2.53 m
  # between neighbours of adjacent rows).
  - {type: cylinder, centre: [1.0, -2.45, 2.0], radius: 0.15, height: 4.0}
  - {type: cylinder, centre: [1.0, 0.05, 2.0], radius: 0.15, height: 4.0}
  - {type: cylinder, centre: [1.0, 2.55, 2.0], radius: 0.15, height: 4.0}
  - {type: cylinder, centre: [3.2, -1.20, 2.0], radius: 0.15, height: 4.0}
  - {type: cylinder, centre: [3.2, 1.30, 2.0], radius: 0.15, height: 4.0}
  - {type: cylinder, centre: [5.4, -2.45, 2.0], radius: 0.15, height: 4.0}
  - {type: cylinder, centre: [5.4, 0.05, 2.0], radius: 0.15, height: 4.0}
  - {type: cylinder, centre: [5.4, 2.55, 2.0], radius: 0.15, height: 4.0}
  - {type: cylinder, centre: [7.6, -1.20, 2.0], radius: 0.15, height: 4.0}
  - {type: cylinder, centre: [7.6, 1.30, 2.0], radius: 0.15, height: 4.0}
  - {type: cylinder, centre: [9.8, -2.45, 2.0], radius: 0.15, height: 4.0}
  - {type: cylinder, centre: [9.8, 0.05, 2.0], radius: 0.15, height: 4.0}
  - {type: cylinder, centre: [9.8, 2.55, 2.0], radius: 0.15, height: 4.0}
