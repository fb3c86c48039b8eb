// The planner's orchestration: one plan() call runs the start check and goal selection
// (start_goal.hpp), the fit of the stages over the time scales (time_scale.hpp) and, when no
// solve keeps the clearance, the detours (detour.hpp), then validation (validation.hpp) and the
// verdict (verdict.hpp).

#include "c3to/planner.hpp"
#include "c3to/timing.hpp"

#include "planner/counting_field.hpp"
#include "planner/detour.hpp"
#include "planner/planner_options.hpp"
#include "planner/stages.hpp"
#include "planner/start_goal.hpp"
#include "planner/time_scale.hpp"
#include "planner/validation.hpp"
#include "planner/verdict.hpp"
#include "planner/warm_start.hpp"

#include <algorithm>
#include <chrono>
#include <utility>

namespace c3to {

namespace {

using planner::PlanCall;

bool same(const TrajectoryStart& a, const TrajectoryStart& b) {
  return a.fixed == b.fixed && a.velocity == b.velocity && a.acceleration == b.acceleration;
}

}  // namespace

struct Planner::Impl {
  Impl(const PipelineConfig& config_, const PluginRegistry& registry, const PlannerOptions& options_)
      : config(config_),
        options(options_),
        trajectory(planner::create<Trajectory>(registry, config.trajectory.plugin, config.trajectory.params,
                                               config.trajectory.where)),
        selector(planner::create<GoalSelector>(registry, config.goal_selector.plugin, config.goal_selector.params,
                                               config.goal_selector.where)),
        stages(config, registry),
        verdict(planner::verdict_rules(options, config)),
        validator({options.validation_spacing, config.robot_radius, options.escape_tolerance, options.limits_horizon_s,
                   verdict.v_max, verdict.a_max}) {
    hold = with_start(TrajectoryStart{});
    context.trajectory = trajectory.get();
  }

  PipelineConfig config;
  PlannerOptions options;
  std::unique_ptr<Trajectory> trajectory;
  std::unique_ptr<GoalSelector> selector;
  planner::Stages stages;
  planner::VerdictRules verdict;  // with the limits of the time scale (verdict_rules)
  planner::Validator validator;
  // The free start of a failed plan's fallback, shared by those results (PlanResult::trajectory).
  std::shared_ptr<const Trajectory> hold;

  // Reused across plans.
  PlanningContext context;
  Eigen::VectorXd x;
  planner::FieldScratch scratch;

  /// One solve of the stages for one time scale, validated (fit()).
  /// Rounds of detours (detour_round): a second round bends a detour that failed at another
  /// obstacle; each round tries PlannerOptions::detours via points per failed detour.
  static constexpr int kDetourRounds = 2;
  /// Metres between two failures for the second to be at another obstacle.
  static constexpr double kDetourElsewhere = 0.5;

  struct Solved {
    double T, stretch;
    bool safe;
    Eigen::VectorXd x;
    std::vector<StageResult> stages;
    bool warm;
    int solves;      // time-scale solves of its series up to this one
    int detour;      // 0: the plan's waypoints; k: the k-th detour
    int waypoints;
    Vec3 goal;       // local frame: the local goal, or a detour's via point
    Validation validation;
  };

  /// A copy of the planning trajectory with `start`, for a result to sample itself with.
  std::shared_ptr<const Trajectory> with_start(const TrajectoryStart& start) const {
    std::shared_ptr<Trajectory> copy = trajectory->clone();
    copy->set_start(start);
    return copy;
  }

  /// The trajectory's start constraint for time scale T (tau units): v T and a T^2.
  void set_start(PlanCall& p, double T) {
    TrajectoryStart s;
    // A non-finite state is reported by check_start (invalid_start), never handed on.
    s.fixed = p.fixed_start && p.state.velocity.allFinite() && p.state.acceleration.allFinite();
    if (s.fixed) {
      s.velocity = p.state.velocity * T;
      s.acceleration = p.state.acceleration * (T * T);
    }
    trajectory->set_start(s);
    p.r.trajectory_start = s;
  }

  void set_time_scale(PlanCall& p, double T) {
    set_start(p, T);
    p.r.attempted_start = p.r.trajectory_start;
    p.r.duration_s = T;
    context.duration = T;
  }

  /// The warm start's route: the unflown part of the previous plan, local frame (empty: none).
  std::vector<Vec3> warm_route(const PlanCall& p) {
    std::vector<Vec3> route;
    const PlanResult* previous = p.warm.previous;
    if (!p.fixed_start || !options.warm_start || previous == nullptr || !previous->success ||
        !(previous->duration_s > 0.0)) {
      return route;
    }
    route = planner::remaining_positions(*trajectory, *previous, p.warm.elapsed_s, 12);
    for (Vec3& point : route) point -= p.start;
    return route;
  }

  /// The stages for context.waypoints over the time scales (planner::search_time_scale): each
  /// solve is validated and appended to `solved`. Returns whether x holds the last entry (false
  /// when a solve failed, which ends the series).
  bool solve_time_scales(PlanCall& p, const std::vector<Vec3>& route, int detour, std::vector<Solved>& solved) {
    const Vec3 goal_local = context.goal;
    const planner::TimeScaleLimits limits{options.nominal_speed, verdict.v_max, verdict.a_max};
    const auto solve = [&](double T, int n, double& stretch) {
      set_time_scale(p, T);
      p.r.stages.clear();
      x = trajectory->straight_line(goal_local, 1.0);
      p.r.warm_started = !route.empty() && planner::fit_route(*trajectory, route, goal_local, x);
      if (!stages.run(context, x, p.field, p.r)) return false;
      validator.validate(*trajectory, x, goal_local, p.field, p.validation_field, p.r);
      stretch = planner::stretch_factor(
          planner::speed_profile(*trajectory, x, validator.arc().length(), T, options.limits_horizon_s, limits), limits);
      solved.push_back(Solved{T, stretch, planner::geometry_passes(p.r, verdict), x, p.r.stages, p.r.warm_started, n,
                              detour, static_cast<int>(context.waypoints.size()), goal_local, p.r.validation});
      return true;
    };
    return planner::search_time_scale(planner::initial_time_scale(context.chord_length, limits), solve);
  }

  /// Via points beside the closest sample of `failed` (planner::detour_vias).
  std::vector<Vec3> vias_beside(PlanCall& p, const Solved& failed) {
    const Validation& v = failed.validation;
    if (!(v.samples > 0) || !v.min_clearance_position.allFinite()) return {};
    set_start(p, failed.T);
    Vec3 tangent = trajectory->derivative(failed.x, v.min_clearance_tau, 1);
    tangent = tangent.norm() > 1e-9 ? tangent.normalized() : (p.r.goal.goal - p.start).normalized();
    planner::DetourQuery query = planner::detour_query(config, options);
    query.start = p.start;
    query.closest = v.min_clearance_position;
    query.tangent = tangent;
    query.field = &p.field;
    query.path = &p.path.waypoints;
    return planner::detour_vias(query, scratch);
  }

  static bool none_safe(const std::vector<Solved>& solved) {
    return std::none_of(solved.begin(), solved.end(), [](const Solved& s) { return s.safe; });
  }

  /// The detours after the plan's own solves all failed (fit()): through each via point beside
  /// the first solve short of the clearance to the local goal; then, where the call allows it,
  /// to the via point itself. Solved until one is safe; returns whether x holds the last solve.
  bool solve_detours(PlanCall& p, std::vector<Solved>& solved, bool current) {
    const auto short_of_clearance = std::find_if(solved.begin(), solved.end(),
                                                 [](const Solved& s) { return !s.validation.clearance_met; });
    if (short_of_clearance == solved.end()) return current;
    return detour_round(p, solved, current, *short_of_clearance, context.goal_is_final, kDetourRounds);
  }

  /// One round of detours round `failed`, a solve of context.waypoints. A detour to the local
  /// goal that clears this obstacle but comes short at another one (among a few poles) is bent
  /// once more beside that one in the next round, `rounds` in all, before the plan gives up.
  /// `failed` is a copy: the detours' solves are appended to `solved`, which may hold it.
  bool detour_round(PlanCall& p, std::vector<Solved>& solved, bool current, const Solved failed, bool goal_is_final,
                    int rounds) {
    const std::vector<Vec3> waypoints = context.waypoints;
    const std::size_t at = planner::via_index(context.waypoint_taus, failed.validation.min_clearance_tau);
    const std::vector<Vec3> vias = vias_beside(p, failed);
    // A detour to the local goal short of the clearance somewhere else: its waypoints and solve.
    std::vector<std::pair<std::vector<Vec3>, Solved>> short_elsewhere;
    for (int to_via = 0; to_via <= (p.detour_to_via ? 1 : 0); ++to_via) {
      for (std::size_t k = 0; k < vias.size() && none_safe(solved); ++k) {
        ++p.r.detours_tried;
        context.waypoints = planner::detour_waypoints(waypoints, at, vias[k], to_via != 0);
        context.goal = context.waypoints.back();
        context.goal_is_final = goal_is_final && !to_via;
        planner::set_waypoint_taus(context);
        const std::size_t first = solved.size();
        current = solve_time_scales(p, {}, static_cast<int>(k) + 1, solved);
        if (to_via || rounds <= 1) continue;
        for (std::size_t i = first; i < solved.size(); ++i) {
          const Validation& v = solved[i].validation;
          if (!v.clearance_met && (v.min_clearance_position - failed.validation.min_clearance_position).norm() >
                                      kDetourElsewhere) {
            short_elsewhere.emplace_back(context.waypoints, solved[i]);
            break;
          }
        }
      }
    }
    for (const auto& [detour_waypoints, detour_failed] : short_elsewhere) {
      if (!none_safe(solved)) break;
      context.waypoints = detour_waypoints;
      context.goal = context.waypoints.back();
      context.goal_is_final = goal_is_final;
      planner::set_waypoint_taus(context);
      current = detour_round(p, solved, current, detour_failed, goal_is_final, rounds - 1);
    }
    return current;
  }

  /// Keeps the safe solve that needed the least stretch; with none safe, the plan's own attempt
  /// among its first `own` solves (a failed detour is not what the plan reports).
  void keep_best(PlanCall& p, const std::vector<Solved>& solved, std::size_t own, bool current) {
    const bool any_safe = !none_safe(solved);
    const auto best = std::min_element(solved.begin(), any_safe ? solved.end() : solved.begin() + static_cast<std::ptrdiff_t>(own),
                                       [](const Solved& a, const Solved& b) {
                                         return a.safe != b.safe ? a.safe : a.stretch < b.stretch;
                                       });
    p.r.detour = best->detour;
    p.r.num_waypoints = best->waypoints;
    p.r.time_scale_solves = best->solves;
    context.goal = best->goal;
    p.r.end = p.start + best->goal;
    if (current && best + 1 == solved.end()) return;
    x = best->x;
    p.r.stages = best->stages;
    p.r.warm_started = best->warm;
    p.r.attempted_parameters = best->x;
    p.r.status = PlanStatus::kSolverFailed;  // cleared: that solve stands
    p.r.message.clear();
    set_time_scale(p, best->T);
  }

  /// The pipeline's stages in order from the straight line (or the warm start), over the plan's
  /// time scales (planner::search_time_scale: a short plan is not a fast one; a fixed start
  /// velocity scales with T and changes the shape, so the solve that needed the least stretch
  /// is kept), then the detours (PlannerOptions::detours) when no solve keeps the clearance.
  bool fit(PlanCall& p) {
    context.origin_world = p.start;
    context.goal = p.r.goal.goal - p.start;
    planner::collect_waypoints(p, context);
    const std::vector<Vec3> route = warm_route(p);
    // Each solve is validated: a safe solve is preferred to a less stretched unsafe one (a
    // longer T lengthens the curve a fixed start velocity draws, which can meet an obstacle).
    std::vector<Solved> solved;
    bool current = solve_time_scales(p, route, 0, solved);
    if (solved.empty()) return false;
    const std::size_t own = solved.size();  // the solves of the plan's own waypoints
    if (options.detours > 0 && none_safe(solved)) current = solve_detours(p, solved, current);
    keep_best(p, solved, own, current);
    return true;
  }

  /// The trajectories r samples itself with; a failed plan (or one at its goal) holds position:
  /// a free start with all parameters zero is p(tau) = 0.
  void finish(PlanResult& r) {
    r.attempted_trajectory = with_start(r.attempted_start);
    if (!r.success || r.status == PlanStatus::kAtGoal) {
      r.trajectory_start = TrajectoryStart{};
      trajectory->set_start(r.trajectory_start);
      r.parameters = Eigen::VectorXd::Zero(trajectory->num_parameters());
      r.trajectory = hold;
    } else {
      r.trajectory = same(r.trajectory_start, r.attempted_start) ? r.attempted_trajectory
                                                                  : with_start(r.trajectory_start);
    }
    r.coefficients = r.trajectory->coefficients(r.parameters);
  }
};

Planner::Planner(const PipelineConfig& config, const PluginRegistry& registry, PlannerOptions options) {
  planner::check_options(options, config);
  impl_ = std::make_unique<Impl>(config, registry, options);
}

Planner::~Planner() = default;

const Trajectory& Planner::trajectory() const { return *impl_->trajectory; }
const PipelineConfig& Planner::config() const { return impl_->config; }
const PlannerOptions& Planner::options() const { return impl_->options; }

PlanResult Planner::plan(const Vec3& start, const GlobalPath& path, const DistanceField& planning_field) {
  VehicleState state;
  state.position = start;
  return plan_from(state, false, path, planning_field, WarmStart{}, nullptr, PlanRequest{});
}

PlanResult Planner::plan(const VehicleState& state, const GlobalPath& path, const DistanceField& planning_field,
                         const WarmStart& warm, const DistanceField* validation_field, const PlanRequest& request) {
  return plan_from(state, true, path, planning_field, warm, validation_field, request);
}

PlanResult Planner::plan_from(const VehicleState& state, bool fixed_start, const GlobalPath& path,
                              const DistanceField& planning_field, const WarmStart& warm,
                              const DistanceField* validation_field, const PlanRequest& request) {
  const auto begin = std::chrono::steady_clock::now();
  Impl& m = *impl_;
  PlanResult r;
  r.start = state.position;
  r.start_state = state;
  r.robot_radius = m.config.robot_radius;
  r.v_max = m.verdict.v_max;
  r.a_max = m.verdict.a_max;
  planner::CountingField field(planning_field, r.field);
  PlanCall p{state.position, path, field, r, state, fixed_start, warm, validation_field,
             request.detour_to_via.value_or(m.options.detour_to_via)};
  m.set_start(p, 1.0);
  r.attempted_start = r.trajectory_start;

  if (planner::check_start(p, m.config, m.options.escape, m.scratch) && planner::select_goal(p, m.config, *m.selector) &&
      m.fit(p)) {
    m.validator.validate(*m.trajectory, m.x, m.context.goal, field, validation_field, r);
    if (planner::accept(r, m.verdict)) r.parameters = m.x;
  }
  m.context.initial_parameters = nullptr;
  r.success = r.status == PlanStatus::kOk || r.status == PlanStatus::kAtGoal;
  m.finish(r);
  r.loop_time_ms = ms_since(begin);
  return r;
}

}  // namespace c3to
