# Single plans across 20 seeded open pole fields (examples/scenarios/open_poles.yaml: five poles
# of radius 0.4-0.5 m at least 1.3 m apart, no floor or walls, a straight path of two waypoints
# 10 m apart) with one local window over the whole field, so that one plan must pass every pole:
#   c3to bench examples/bench/open_poles_plans.yaml --out out/open_poles_plans
# Each solver's example pipeline as shipped (analytic field: exact everywhere, no bounds); only
# the window is widened. The flights over the same fields: open_poles_flights.yaml.
name: open_poles_plans
description: One plan over the whole of 20 seeded open pole fields, with Ceres and NLopt (L-BFGS, SLSQP).
mode: plan
repetitions: 5
seeds: [1]
pipelines:
  - {base: ../pipelines/ceres.yaml, label: ceres, set: {local_window.size: [14.0, 14.0, 4.0]}}
  - {base: ../pipelines/nlopt_lbfgs.yaml, label: nlopt_lbfgs, set: {local_window.size: [14.0, 14.0, 4.0]}}
  - {base: ../pipelines/nlopt_slsqp.yaml, label: nlopt_slsqp, set: {local_window.size: [14.0, 14.0, 4.0]}}
  - {base: ../pipelines/flight_analytic.yaml, label: flight_analytic, set: {local_window.size: [14.0, 14.0, 4.0]}}
scenarios:
  - file: ../scenarios/open_poles.yaml
    label: open_poles
    seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
