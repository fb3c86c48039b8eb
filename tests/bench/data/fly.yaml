# Closed-loop flights on the exact field: S1 and two seeded forests.
name: fly
mode: fly
flight: {max_time_s: 30}
pipelines:
  - {file: ../../../examples/pipelines/flight_analytic.yaml, label: analytic}
scenarios:
  - {file: ../../../examples/scenarios/s1_corridor_one_obstacle.yaml, label: S1}
  - {file: ../../../examples/scenarios/forest.yaml, label: forest, seeds: [1, 2]}
