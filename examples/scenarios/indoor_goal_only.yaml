name: indoor_goal_only
description: >-
  examples/scenarios/indoor.yaml with only the goal: the same floor, start and goal per seed
  (a test compares them), and the flight's global_planner plans the path on the prior map, which
  lacks the unmapped pillars and cabinets on the straight lines between doors.
robot_radius: 0.3
generator: {type: indoor, seed: 1, rooms: 8, room_size: [3.0, 5.0], corridor_width: 2.0, door_width: [1.0, 1.4],
            door_height: 2.0, ceiling_height: 2.8, low_ceiling_height: 2.2, low_ceiling_probability: 0.25,
            overhang_probability: 0.4, furniture_density: 0.1, pillar_fraction: 0.3, unmapped: 2,
            loop_probability: 0.3, room_door_probability: 0.4, goal_only: true, flight_height: 1.0}
