# A point-robot pipeline (robot_radius 0, a weak barrier) on S1, whose 0.3 m robot it passes
# within 0.12 m of the pole: a success on the planning field that the ground truth refutes.
name: point_robot
description: The Ceres pipeline for a point robot, judged by the scenario's 0.3 m robot.
repetitions: 1
seeds: [1]
pipelines:
  - base: ../../../examples/pipelines/ceres.yaml
    label: point_robot
    set:
      robot_radius: 0.0
      stages[1].costs[1].weight: 0.003
      stages[1].costs[1].spacing: 0.1
scenarios:
  - {file: ../../../examples/scenarios/s1_corridor_one_obstacle.yaml, label: S1}
