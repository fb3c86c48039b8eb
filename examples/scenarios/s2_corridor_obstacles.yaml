name: s2_corridor_obstacles
description: The S1 corridor with several obstacles near the straight global path, none of them in the prior map (the paper's S2 idea).
start: [0.0, 0.0, 1.5]
global_path: [[0.0, 0.0, 1.5], [0.5, 0.0, 1.5], [1.0, 0.0, 1.5], [1.5, 0.0, 1.5], [2.0, 0.0, 1.5],
              [2.5, 0.0, 1.5], [3.0, 0.0, 1.5], [3.5, 0.0, 1.5], [4.0, 0.0, 1.5], [5.0, 0.0, 1.5],
              [6.0, 0.0, 1.5], [8.0, 0.0, 1.5], [10.0, 0.0, 1.5]]
world:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}
  - {type: box, centre: [5.0, 3.75, 2.0], size: [14.0, 0.5, 4.0]}
  - {type: box, centre: [5.0, -3.75, 2.0], size: [14.0, 0.5, 4.0]}
  - {type: cylinder, centre: [1.3, 0.3, 2.0], radius: 0.4, height: 4.0, mapped: false}
  - {type: cylinder, centre: [1.6, -1.6, 2.0], radius: 0.35, height: 4.0, mapped: false}
  - {type: sphere, centre: [2.2, 0.9, 2.6], radius: 0.5, mapped: false}
  - {type: box, centre: [4.5, 0.0, 0.6], size: [0.6, 2.0, 1.2], mapped: false}
