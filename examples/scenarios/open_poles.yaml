name: open_poles
description: >-
  A few poles in the open (no floor, no walls) across a straight 10 m path of two waypoints:
  five poles of radius 0.4-0.5 m at least 1.3 m apart (surface to surface), none of them in the
  prior map. Change generator.seed for another field.
start: [0.0, 0.0, 1.5]
goal: [10.0, 0.0, 1.5]
generator: {type: forest, seed: 1, density: 0.2, pole_radius: [0.4, 0.5], area: [[2.0, -2.0], [8.0, 2.0]],
            height: 3.0, keep_clear: 1.0, path_spacing: 10.0, min_gap: 1.3, floor: false}
