name: forest
description: A seeded random forest of poles between start and goal, none of them in the prior map (c3to fly --scenario; change the seed for another forest).
start: [0.0, 0.0, 1.5]
goal: [12.0, 0.0, 1.5]
generator: {type: forest, seed: 1, density: 0.08, pole_radius: [0.15, 0.3], area: [[1.0, -4.0], [11.0, 4.0]],
            height: 4.0, keep_clear: 1.0}
