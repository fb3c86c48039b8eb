# Solvers side by side on the same problems: Ceres's minimisers and NLopt's algorithms for both
# stages (50/50/5, sigma 1.5, the exact field), on S1 and S2.
#   c3to bench examples/bench/solvers_ab.yaml --out out/solvers_ab
# LD_SLSQP and LN_COBYLA take the goal as an equality constraint (examples/pipelines/nlopt_slsqp.yaml).
name: solvers_ab
description: Ceres (Levenberg-Marquardt, dogleg, line-search L-BFGS) against NLopt (LD_LBFGS, LD_MMA, LD_SLSQP with the goal as a constraint).
repetitions: 10
pipelines:
  - base: ../pipelines/ceres.yaml
    label: ceres
    grid:
      minimizer:
        key: ["stages[0].solver.params.trust_region_strategy", "stages[1].solver.params.trust_region_strategy"]
        values: [levenberg_marquardt, dogleg]
  - base: ../pipelines/ceres.yaml
    label: ceres line_search lbfgs
    set:
      stages[0].solver.params.minimizer: line_search
      stages[1].solver.params.minimizer: line_search
  - base: ../pipelines/nlopt_lbfgs.yaml
    label: nlopt
    grid:
      algorithm: {key: ["stages[0].solver.params.algorithm", "stages[1].solver.params.algorithm"], values: [LD_LBFGS, LD_MMA]}
  - file: ../pipelines/nlopt_slsqp.yaml
    label: nlopt LD_SLSQP goal constraint
scenarios:
  - {file: ../scenarios/s1_corridor_one_obstacle.yaml, label: S1}
  - {file: ../scenarios/s2_corridor_obstacles.yaml, label: S2}
