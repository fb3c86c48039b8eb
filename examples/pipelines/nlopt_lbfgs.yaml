# The paper's planner with NLopt's L-BFGS on the same weighted costs as the Ceres pipeline.
# max_iterations is NLopt's maxeval, a budget of objective evaluations, not of Ceres's
# Levenberg-Marquardt steps: L-BFGS ends on its own tolerances after 80-190 evaluations of the
# main stage (S1, S2, 20 open pole fields), so 50 stopped it short nearly always and once left a
# plan 0.14 m from a pole (open pole field 18); 200 is above what it needed there.
field: {plugin: analytic_field}   # the exact field of the scenario's ground truth
trajectory: {plugin: quintic_polynomial}
goal_selector:
  plugin: furthest_safe_waypoint
  params: {min_clearance: 0.2}   # metres beyond robot_radius: a goal needs 0.5 m of field distance
local_window: {size: [6.0, 6.0, 3.2]}
robot_radius: 0.3               # metres: every validation sample needs this much clearance
stages:
  - name: initial
    solver:
      plugin: nlopt
      params: {algorithm: LD_LBFGS, max_iterations: 200}
    costs:
      - {term: waypoint_fit, weight: 10}
      - {term: coefficient_smoothness, weight: 1}
  - name: main
    solver:
      plugin: nlopt
      params: {algorithm: LD_LBFGS, max_iterations: 200}
    costs:
      - {term: path_length, weight: 1, samples: 5}
      - {term: esdf_barrier, weight: 3, alpha: 4, sigma: 1.5, samples: 5}
      - {term: coefficient_smoothness, weight: 0.1}
      - {term: goal, weight: 10000}
