name: indoor
description: >-
  A seeded floor of rooms along a corridor (walls with doors, furniture, pillars, low ceilings,
  overhangs, a dead end); the generator places the start and the goal and writes the global path
  through the door centres, some missions loop back to the start room's neighbour. The unmapped
  pillars and cabinets stand on the straight line between a room's doors (c3to fly --scenario;
  change the seed for another floor; goal_only: true leaves the global path to the pipeline's
  global_planner).
robot_radius: 0.3
generator: {type: indoor, seed: 1, rooms: 8, room_size: [3.0, 5.0], corridor_width: 2.0, door_width: [1.0, 1.4],
            door_height: 2.0, ceiling_height: 2.8, low_ceiling_height: 2.2, low_ceiling_probability: 0.25,
            overhang_probability: 0.4, furniture_density: 0.1, pillar_fraction: 0.3, unmapped: 2,
            loop_probability: 0.3, room_door_probability: 0.4, goal_only: false, flight_height: 1.0}
