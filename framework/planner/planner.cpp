#include "c3to/planner.hpp"
#include "c3to/timing.hpp"

#include "c3to/error.hpp"
#include "planner/arc_length.hpp"
#include "planner/time_scale.hpp"
#include "planner/warm_start.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>

namespace c3to {

namespace {

using Clock = std::chrono::steady_clock;

/// Forwards to a field and counts every batched query, so that a plan reports all of them
/// (goal selection, stages, validation) in one place.
class CountingField final : public DistanceField {
 public:
  CountingField(const DistanceField& inner, FieldQueryStats& stats) : inner_(inner), stats_(stats) {}
  Aabb bounds() const override { return inner_.bounds(); }
  std::uint64_t revision() const override { return inner_.revision(); }
  std::string describe() const override { return inner_.describe(); }

 protected:
  void evaluate_batch(const Points& points, FieldSamples& out, bool with_gradients) const override {
    const auto begin = Clock::now();
    inner_.evaluate(points, out, with_gradients);
    stats_.time_ms += ms_since(begin);
    ++stats_.calls;
    stats_.points += points.cols();
  }

 private:
  const DistanceField& inner_;
  FieldQueryStats& stats_;
};

/// The plan status of a goal selector's failure (found goals never reach this).
PlanStatus goal_failure_status(GoalStatus status) {
  switch (status) {
    case GoalStatus::kInvalidPath: return PlanStatus::kInvalidPath;
    case GoalStatus::kNoWaypointInWindow: return PlanStatus::kNoWaypointInWindow;
    default: return PlanStatus::kNoSafeGoal;
  }
}

bool is_found(GoalStatus status) {
  return status == GoalStatus::kOk || status == GoalStatus::kSteppedBack || status == GoalStatus::kBestClearance ||
         status == GoalStatus::kAtGoal || status == GoalStatus::kBackToPath;
}

bool is_known(PointStatus status) { return status == PointStatus::kObserved; }

std::string metres(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3f m", value);
  return text;
}

std::string position(const Vec3& p) {
  char text[96];
  std::snprintf(text, sizeof(text), "[%.3f, %.3f, %.3f]", p.x(), p.y(), p.z());
  return text;
}

/// At most this many validation intervals (1 km at 5 cm): a finite but absurd trajectory must not
/// exhaust memory; Validation::spacing_m then says how far apart the samples really were.
constexpr int kMaxValidationIntervals = 20000;

/// Solves per plan while its time scale is stretched (Impl::fit).
constexpr int kMaxTimeScaleSolves = 4;

template <class Interface>
std::unique_ptr<Interface> create(const PluginRegistry& registry, const std::string& name, const Params& params,
                                  const std::string& where) {
  try {
    return registry.create<Interface>(name, params);
  } catch (const Error& e) {
    throw Error(where + ": " + e.what());
  }
}

}  // namespace

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk: return "ok";
    case PlanStatus::kAtGoal: return "at_goal";
    case PlanStatus::kInvalidStart: return "invalid_start";
    case PlanStatus::kStartUnknown: return "start_unknown";
    case PlanStatus::kStartInCollision: return "start_in_collision";
    case PlanStatus::kInvalidPath: return "invalid_path";
    case PlanStatus::kNoWaypointInWindow: return "no_waypoint_in_window";
    case PlanStatus::kNoSafeGoal: return "no_safe_goal";
    case PlanStatus::kNonFinite: return "non_finite";
    case PlanStatus::kSolverFailed: return "solver_failed";
    case PlanStatus::kInCollision: return "in_collision";
    case PlanStatus::kEntersUnknown: return "enters_unknown";
    case PlanStatus::kGoalNotReached: return "goal_not_reached";
    case PlanStatus::kDynamicLimits: return "dynamic_limits_exceeded";
  }
  return "?";
}

struct Planner::Impl {
  struct Stage {
    std::string name;
    std::unique_ptr<Optimizer> solver;
    std::unique_ptr<StageProblem> problem;
  };

  PipelineConfig config;
  PlannerOptions options;
  std::unique_ptr<Trajectory> trajectory;
  // A second instance of the parameterisation for sample() and sample_at(), which set its start
  // to each result's: sampling never changes the planning trajectory, and may run beside plan()
  // on another thread.
  std::unique_ptr<Trajectory> sampler;
  std::mutex sampler_mutex;
  /// The sampler with the start constraint `parameters` belong to: the result's, or its
  /// attempted trajectory's (throws c3to::Error when neither fits). Call with sampler_mutex held.
  const Trajectory& sampler_for(const PlanResult& result, const Eigen::VectorXd& parameters) {
    sampler->set_start(result.trajectory_start);
    if (parameters.size() != sampler->num_parameters()) sampler->set_start(result.attempted_start);
    if (parameters.size() != sampler->num_parameters()) {
      throw Error("planner: " + std::to_string(parameters.size()) + " parameters to sample, the trajectory has " +
                  std::to_string(sampler->num_parameters()));
    }
    return *sampler;
  }
  std::unique_ptr<GoalSelector> selector;
  std::vector<Stage> stages;

  // The pipeline's dynamic_limits (the last configured), checked in validation.
  double v_max = std::numeric_limits<double>::infinity();
  double a_max = std::numeric_limits<double>::infinity();

  // Reused across plans.
  PlanningContext context;
  Eigen::VectorXd x;
  Points points;
  FieldSamples samples;
  FieldSamples judged;  // the validation field's reading of the validation samples
  planner::ArcLengthTable arc;
  std::vector<double> taus;

  /// What one plan() call works on. Each step below either lets the plan go on (returns true)
  /// or ends it with a status (returns false after fail()).
  struct Plan {
    const Vec3& start;
    const GlobalPath& path;
    const DistanceField& field;  // the counting wrapper
    PlanResult& r;
    const VehicleState& state;   // start = state.position
    bool fixed_start;            // honour the state's velocity and acceleration (else the paper's free start)
    const WarmStart& warm;
    const DistanceField* validation_field;  // decides where it observed (null: the planning field alone)
    int nearest = -1;            // the path waypoint nearest the start, computed once
  };

  /// The trajectory's start constraint for time scale T (tau units): v T and a T^2.
  void set_start(Plan& p, double T) {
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

  /// The warm start's route: the unflown part of the previous plan, local frame (empty: none).
  std::vector<Vec3> warm_route(const Plan& p) {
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

  static bool fail(PlanResult& r, PlanStatus status, std::string message) {
    r.status = status;
    r.message = std::move(message);
    return false;
  }

  std::string last_termination(const PlanResult& r) const {
    return r.stages.empty() ? std::string("no stage") : r.stages.back().summary.termination;
  }

  /// The start is finite, in known space (unless unknown is free) and at least robot_radius
  /// from obstacles, or outside them for an escape: otherwise no trajectory from it can pass
  /// validation.
  bool check_start(Plan& p) {
    if (!p.start.allFinite()) return fail(p.r, PlanStatus::kInvalidStart, "the start position is not finite");
    if (p.fixed_start && !(p.state.velocity.allFinite() && p.state.acceleration.allFinite())) {
      return fail(p.r, PlanStatus::kInvalidStart, "the start velocity or acceleration is not finite");
    }
    points.resize(3, 1);
    points.col(0) = p.start;
    p.field.evaluate(points, samples, false);
    const double d = samples.distance[0];
    p.r.start_clearance = d;
    if (!is_known(samples.status[0]) && !config.unknown_is_free) {
      // Outside the bounds the fix is a field that covers the start: planning from space the
      // field does not describe (unknown_is_free) would only hide that.
      const bool outside = samples.status[0] == PointStatus::kOutside;
      std::string where = "unknown space";
      std::string hint = "set unknown_is_free: true in the pipeline to plan from it anyway";
      if (outside) {
        where = "space outside the field's bounds " + position(p.field.bounds().min) + " .. " +
                position(p.field.bounds().max);
        const char* keys = config.field.params.has("bounds_min") ? "bounds_min / bounds_max" : "e.g. bounds_margin";
        hint = "widen the field's bounds to contain it (" + std::string(keys) + " in the params of field '" +
               config.field.plugin + "')";
      }
      return fail(p.r, PlanStatus::kStartUnknown,
                  "the start " + position(p.start) + " lies in " + where + " (field status " +
                      to_string(samples.status[0]) + ", distance read " + metres(d) + "); " + hint);
    }
    // Within the robot radius but outside obstacles: an escape (see PlannerOptions::escape).
    if (options.escape && d > 0.0 && d < config.robot_radius) {
      p.r.escape = true;
      return true;
    }
    if (!(d >= config.robot_radius)) {
      return fail(p.r, PlanStatus::kStartInCollision,
                  d < 0.0 || !std::isfinite(d)
                      ? "the start lies inside an obstacle (field distance " + metres(d) + ")"
                      : "the start is " + metres(d) + " from an obstacle, closer than the robot radius " +
                            metres(config.robot_radius));
    }
    return true;
  }

  /// Goal selection: one nearest-waypoint search, shared with the waypoint collection.
  bool select(Plan& p) {
    const auto begin = Clock::now();
    const std::vector<Vec3>& w = p.path.waypoints;
    if (!w.empty()) {
      p.nearest = 0;
      for (std::size_t i = 1; i < w.size(); ++i) {
        if ((w[i] - p.start).squaredNorm() < (w[static_cast<std::size_t>(p.nearest)] - p.start).squaredNorm()) {
          p.nearest = static_cast<int>(i);
        }
      }
    }
    GoalQuery query;
    query.position = p.start;
    query.path = &p.path;
    query.window = Aabb::from_centre(p.start, config.local_window_size);
    query.field = &p.field;
    query.robot_radius = config.robot_radius;
    query.unknown_is_free = config.unknown_is_free;
    query.nearest_waypoint = p.nearest;
    p.r.goal = selector->select(query);
    p.r.goal_selection_ms = ms_since(begin);
    const LocalGoal& goal = p.r.goal;
    if (!is_found(goal.status)) {
      return fail(p.r, goal_failure_status(goal.status), std::string(to_string(goal.status)) + ": " + goal.message);
    }
    if (!goal.goal.allFinite()) {
      return fail(p.r, PlanStatus::kNoSafeGoal, "the goal selector returned a non-finite goal: " + goal.message);
    }
    if (goal.status == GoalStatus::kAtGoal || (goal.goal - p.start).norm() < 1e-6) {
      p.r.status = PlanStatus::kAtGoal;
      p.r.message = "the vehicle is at the local goal: hold position (" + goal.message + ")";
      return false;
    }
    return true;
  }

  /// The in-window waypoints the trajectory should pass, local frame, ending with the goal, and
  /// their taus by chord length.
  void collect_waypoints(const Plan& p) {
    context.waypoints.clear();
    const std::vector<Vec3>& w = p.path.waypoints;
    const LocalGoal& goal = p.r.goal;
    if (goal.waypoint_index >= 0 && p.nearest >= 0) {
      const auto nearest = static_cast<std::size_t>(p.nearest);
      const auto goal_index = static_cast<std::size_t>(goal.waypoint_index);
      for (std::size_t i = nearest; i < goal_index; ++i) {
        // The nearest waypoint may lie behind the vehicle: fit it only when it is still ahead.
        const bool ahead = i > nearest || (w[i + 1] - w[i]).dot(w[i] - p.start) > 0.0;
        if (ahead && (w[i] - p.start).norm() > 1e-6) context.waypoints.push_back(w[i] - p.start);
      }
    }
    context.waypoints.push_back(goal.goal - p.start);
    context.goal_is_final = !w.empty() && (goal.goal - w.back()).norm() < 1e-9;
    set_waypoint_taus();
  }

  /// One solve of the stages for one time scale, validated (fit()).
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

  /// Chord-length taus of context.waypoints (origin first) and context.chord_length.
  void set_waypoint_taus() {
    context.waypoint_taus.resize(context.waypoints.size());
    double total = 0.0;
    Vec3 previous = Vec3::Zero();
    for (std::size_t i = 0; i < context.waypoints.size(); ++i) {
      total += (context.waypoints[i] - previous).norm();
      context.waypoint_taus[i] = total;
      previous = context.waypoints[i];
    }
    for (double& tau : context.waypoint_taus) tau /= total;
    context.waypoint_taus.back() = 1.0;
    context.chord_length = total;
  }

  void set_time_scale(Plan& p, double T) {
    set_start(p, T);
    p.r.attempted_start = p.r.trajectory_start;
    p.r.duration_s = T;
    context.duration = T;
  }

  /// The stages for context.waypoints while the time scale is stretched (see fit()): each solve
  /// is validated and appended to `solved`. Returns whether x holds the last entry (false when
  /// a solve failed, which ends the series).
  bool solve_time_scales(Plan& p, const std::vector<Vec3>& route, int detour, std::vector<Solved>& solved) {
    const Vec3 goal_local = context.goal;
    const planner::TimeScaleLimits limits{options.nominal_speed, v_max, a_max};
    double T = std::max(context.chord_length, 1e-6) / std::min(options.nominal_speed, v_max);
    for (int attempt = 0; attempt < kMaxTimeScaleSolves; ++attempt) {
      set_time_scale(p, T);
      p.r.stages.clear();
      x = trajectory->straight_line(goal_local, 1.0);
      p.r.warm_started = !route.empty() && planner::fit_route(*trajectory, route, goal_local, x);
      if (!run_stages(p)) return false;
      validate(p);
      const double stretch =
          planner::stretch_factor(planner::speed_profile(*trajectory, x, arc.length(), T, options.limits_horizon_s), limits);
      solved.push_back(Solved{T, stretch, geometry_passes(p), x, p.r.stages, p.r.warm_started, attempt + 1, detour,
                              static_cast<int>(context.waypoints.size()), goal_local, p.r.validation});
      if (stretch <= 1.0) break;
      T *= 1.02 * stretch;  // a little beyond: the samples between the profile's may be faster
    }
    return true;
  }

  /// Via points for the detours (PlannerOptions::detours), local frame, in order of preference:
  /// beside the closest sample of `failed`, level across the trajectory on the side away from
  /// the obstacle (the field gradient's side), on the far side, then above or below (away first).
  std::vector<Vec3> detour_vias(Plan& p, const Solved& failed) {
    std::vector<Vec3> vias;
    const Validation& v = failed.validation;
    if (!(v.samples > 0) || !v.min_clearance_position.allFinite()) return vias;
    const Vec3 q = v.min_clearance_position;
    set_start(p, failed.T);
    Vec3 tangent = trajectory->derivative(failed.x, v.min_clearance_tau, 1);
    tangent = tangent.norm() > 1e-9 ? tangent.normalized() : (p.r.goal.goal - p.start).normalized();
    points.resize(3, 1);
    points.col(0) = q;
    p.field.evaluate(points, samples, true);
    // Level sides first: a LiDAR's rings see beside the vehicle, seldom above or below it (as
    // the goal selector's side search).
    Vec3 side = tangent.cross(Vec3::UnitZ());
    if (side.norm() < 1e-6) side = tangent.cross(Vec3::UnitX());
    side.normalize();
    Vec3 up = side.cross(tangent).normalized();
    const Vec3 gradient = samples.gradient.col(0).allFinite() ? Vec3(samples.gradient.col(0)) : Vec3::Zero();
    if (gradient.dot(side) < 0.0) side = -side;
    if (gradient.dot(up) < 0.0) up = -up;
    const Vec3 directions[] = {side, -side, up, -up};
    const double step = 0.1;
    const int steps = static_cast<int>(std::ceil(options.detour_max_offset / step));
    const Aabb window = Aabb::from_centre(p.start, config.local_window_size);
    const double wanted = config.robot_radius + options.detour_clearance;
    // From a via point the path must stay in reach: the local window around it (90 %, a margin
    // for the way there) holds the path's point nearest to it (on its segments: a sparse path's
    // waypoints may all lie far away), else the next plan has no goal.
    const std::vector<Vec3>& path = p.path.waypoints;
    const auto keeps_path_in_window = [&](const Vec3& via) {
      if (path.empty()) return true;
      Vec3 nearest = path.front();
      for (std::size_t i = 0; i + 1 < path.size(); ++i) {
        const Vec3 ab = path[i + 1] - path[i];
        const double along = ab.squaredNorm() > 0.0 ? std::clamp((via - path[i]).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
        const Vec3 point = path[i] + along * ab;
        if ((point - via).squaredNorm() < (nearest - via).squaredNorm()) nearest = point;
      }
      return Aabb::from_centre(via, 0.9 * config.local_window_size).contains(nearest);
    };
    for (int d = 0; d < std::min(options.detours, 4); ++d) {
      points.resize(3, steps);
      for (int k = 0; k < steps; ++k) points.col(k) = q + (k + 1) * step * directions[d];
      p.field.evaluate(points, samples, false);
      for (int k = 0; k < steps; ++k) {
        const bool known = is_known(samples.status[static_cast<std::size_t>(k)]) || config.unknown_is_free;
        if (!window.contains(points.col(k)) || !known || !keeps_path_in_window(points.col(k))) break;
        if (samples.distance[k] >= wanted) {
          vias.push_back(points.col(k) - p.start);
          break;
        }
      }
    }
    return vias;
  }

  /// Where a via point for the failed trajectory's tau goes among waypoints with chord taus `taus`.
  static std::size_t via_index(const std::vector<double>& taus, double tau) {
    std::size_t i = 0;
    while (i + 1 < taus.size() && taus[i] < tau) ++i;
    return i;
  }

  /// The pipeline's stages in order from the straight line (or the warm start); each starts from
  /// the previous result. The plan's one time scale is set here: T starts from the chord at the
  /// nominal speed and is stretched (the plan solved again) while the optimised trajectory's
  /// mean speed exceeds the nominal speed by more than 10 % or its sampled speed or acceleration
  /// breaks v_max / a_max, so that a short plan is not a fast one. A fixed start velocity scales
  /// with T and changes the shape, so the solve that needed the least stretch is kept. When no
  /// solve keeps the clearance, the detours (PlannerOptions::detours) are solved the same way
  /// until one does.
  bool fit(Plan& p) {
    context.origin_world = p.start;
    context.goal = p.r.goal.goal - p.start;
    collect_waypoints(p);
    const std::vector<Vec3> route = warm_route(p);
    // Each solve is validated: a safe solve is preferred to a less stretched unsafe one (a
    // longer T lengthens the curve a fixed start velocity draws, which can meet an obstacle).
    std::vector<Solved> solved;
    bool current = solve_time_scales(p, route, 0, solved);
    if (solved.empty()) return false;
    const std::size_t own = solved.size();  // the solves of the plan's own waypoints
    const auto safe = [](const Solved& s) { return s.safe; };
    const auto short_of_clearance = std::find_if(solved.begin(), solved.end(),
                                                 [](const Solved& s) { return !s.validation.clearance_met; });
    if (options.detours > 0 && std::none_of(solved.begin(), solved.end(), safe) && short_of_clearance != solved.end()) {
      const Solved failed = *short_of_clearance;
      const std::vector<Vec3> waypoints = context.waypoints;
      const bool goal_is_final = context.goal_is_final;
      const std::size_t at = via_index(context.waypoint_taus, failed.validation.min_clearance_tau);
      const std::vector<Vec3> vias = detour_vias(p, failed);
      // Through each via point to the local goal; then, where allowed, to the via point itself.
      for (int to_via = 0; to_via <= (options.detour_to_via ? 1 : 0); ++to_via) {
        for (std::size_t k = 0; k < vias.size() && std::none_of(solved.begin(), solved.end(), safe); ++k) {
          ++p.r.detours_tried;
          const auto before = waypoints.begin() + static_cast<std::ptrdiff_t>(at);
          context.waypoints.assign(waypoints.begin(), before);
          context.waypoints.push_back(vias[k]);
          if (!to_via) context.waypoints.insert(context.waypoints.end(), before, waypoints.end());
          context.goal = context.waypoints.back();
          context.goal_is_final = goal_is_final && !to_via;
          set_waypoint_taus();
          current = solve_time_scales(p, {}, static_cast<int>(k) + 1, solved);
        }
      }
    }
    // The safe solve that needed the least stretch; with none safe, the plan's own attempt (a
    // failed detour is not what the plan reports).
    const bool any_safe = std::any_of(solved.begin(), solved.end(), safe);
    const auto best = std::min_element(solved.begin(), any_safe ? solved.end() : solved.begin() + static_cast<std::ptrdiff_t>(own),
                                       [](const Solved& a, const Solved& b) {
                                         return a.safe != b.safe ? a.safe : a.stretch < b.stretch;
                                       });
    p.r.detour = best->detour;
    p.r.num_waypoints = best->waypoints;
    p.r.time_scale_solves = best->solves;
    context.goal = best->goal;
    p.r.end = p.start + best->goal;
    if (current && best + 1 == solved.end()) return true;
    x = best->x;
    p.r.stages = best->stages;
    p.r.warm_started = best->warm;
    p.r.attempted_parameters = best->x;
    p.r.status = PlanStatus::kSolverFailed;  // cleared: that solve stands
    p.r.message.clear();
    set_time_scale(p, best->T);
    arc.build(*trajectory, x);
    return true;
  }

  /// The validated trajectory keeps the clearance (Validation::clearance_met), stays in known
  /// space (unless unknown is free) and reaches the goal: accept()'s checks but the dynamic limits.
  bool geometry_passes(const Plan& p) const {
    const Validation& v = p.r.validation;
    return v.clearance_met && (v.unknown_samples == 0 || config.unknown_is_free) &&
           p.r.goal_error_m <= options.goal_tolerance;
  }

  bool run_stages(Plan& p) {
    context.initial_parameters = &x;
    for (Stage& stage : stages) {
      stage.problem->setup(context, p.field);
      StageResult s;
      s.name = stage.name;
      s.summary = stage.solver->solve(*stage.problem, x);
      s.field = stage.problem->field_stats();
      s.non_finite = stage.problem->non_finite_reason();
      p.r.stages.push_back(std::move(s));
      const StageResult& done = p.r.stages.back();
      p.r.attempted_parameters = x;
      if (!done.non_finite.empty()) {
        return fail(p.r, PlanStatus::kNonFinite, "stage '" + stage.name + "' (" + done.summary.solver +
                                                     ") stopped: " + done.non_finite + ": hold position");
      }
      if (!x.allFinite()) {
        return fail(p.r, PlanStatus::kSolverFailed, "stage '" + stage.name + "' (" + done.summary.solver +
                                                        ") returned non-finite parameters: " + done.summary.message);
      }
    }
    context.initial_parameters = nullptr;
    return true;
  }

  /// `taus` and world `points` along x no more than validation_spacing apart (`largest_gap` is the
  /// largest distance between neighbours). The arc-length table interpolates tau linearly inside
  /// its cells, which can stretch a gap by a few per cent where the speed changes: the spacing
  /// then shrinks by what was measured and the samples are placed again.
  void place_validation_samples(const Vec3& start, double& largest_gap) {
    arc.build(*trajectory, x);
    double spacing = options.validation_spacing;
    for (int attempt = 0; attempt < 4; ++attempt) {
      arc.spaced_taus(spacing, 1, kMaxValidationIntervals, taus);
      const auto n = static_cast<Eigen::Index>(taus.size());
      points.resize(3, n);
      largest_gap = 0.0;
      for (Eigen::Index k = 0; k < n; ++k) {
        points.col(k) = start + trajectory->derivative(x, taus[static_cast<std::size_t>(k)], 0);
        if (k > 0) largest_gap = std::max(largest_gap, (points.col(k) - points.col(k - 1)).norm());
      }
      if (largest_gap <= options.validation_spacing) return;
      spacing *= 0.999 * options.validation_spacing / largest_gap;
    }
  }

  /// Whether the validation samples' `distance` keep robot_radius: every sample, or for an
  /// escape the samples from the first that reaches it on (those before it may be closer, but
  /// not closer than the start, less the tolerance). `first_short_tau`: the first that breaks it.
  bool clearance_met(const Plan& p, const Eigen::VectorXd& distance, double& first_short_tau) const {
    const Eigen::Index n = distance.size();
    bool outside_radius = !p.r.escape;
    const double escape_floor = p.r.start_clearance - options.escape_tolerance;
    for (Eigen::Index k = 0; k < n; ++k) {
      const double d = distance[k];
      if (d >= config.robot_radius) {
        outside_radius = true;
        continue;
      }
      if (outside_radius || !(d >= escape_floor)) {
        first_short_tau = taus[static_cast<std::size_t>(k)];
        return false;
      }
    }
    return n > 0;
  }

  /// Samples the attempted trajectory every validation_spacing metres of arc on the planning
  /// field (the validation field where it observed): the figures stay in the result whatever
  /// the verdict.
  void validate(Plan& p) {
    const auto begin = Clock::now();
    Validation& v = p.r.validation;
    v = Validation{};
    place_validation_samples(p.start, v.spacing_m);
    const auto n = static_cast<Eigen::Index>(taus.size());
    p.field.evaluate(points, samples, false);
    v.samples = static_cast<int>(n);
    if (p.validation_field) {
      double unused = -1.0;
      v.planning_field_clearance_met = clearance_met(p, samples.distance, unused);
      p.validation_field->evaluate(points, judged, false);
      for (Eigen::Index k = 0; k < n; ++k) {
        const auto i = static_cast<std::size_t>(k);
        if (judged.status[i] != PointStatus::kObserved) continue;
        samples.distance[k] = judged.distance[k];
        samples.status[i] = PointStatus::kObserved;
        ++v.judged_samples;
      }
    }
    // Speed and acceleration on the same samples, for the plan's time scale.
    const double T = p.r.duration_s;
    p.r.max_speed = 0.0;
    p.r.max_acceleration = 0.0;
    const double tau_end = std::min(1.0, options.limits_horizon_s / T);
    for (double tau : taus) {
      if (tau > tau_end) break;
      const TrajectoryPoint point = trajectory->point(x, tau);
      p.r.max_speed = std::max(p.r.max_speed, point.velocity.norm() / T);
      p.r.max_acceleration = std::max(p.r.max_acceleration, point.acceleration.norm() / (T * T));
    }
    // A NaN distance ranks as the worst possible sample.
    const auto rank = [](double d) { return std::isnan(d) ? -std::numeric_limits<double>::infinity() : d; };
    Eigen::Index worst = 0;
    for (Eigen::Index k = 0; k < n; ++k) {
      if (rank(samples.distance[k]) < rank(samples.distance[worst])) worst = k;
      if (!is_known(samples.status[static_cast<std::size_t>(k)])) {
        if (v.unknown_samples == 0) v.first_unknown_tau = taus[static_cast<std::size_t>(k)];
        ++v.unknown_samples;
      }
    }
    v.clearance_met = clearance_met(p, samples.distance, v.first_short_tau);
    if (!p.validation_field) v.planning_field_clearance_met = v.clearance_met;
    v.min_clearance = samples.distance[worst];
    v.min_clearance_tau = taus[static_cast<std::size_t>(worst)];
    v.min_clearance_position = points.col(worst);
    v.min_clearance_status = samples.status[static_cast<std::size_t>(worst)];
    v.unknown_share = static_cast<double>(v.unknown_samples) / static_cast<double>(n);
    p.r.min_clearance_planned = v.min_clearance;
    p.r.min_clearance_tau = v.min_clearance_tau;
    p.r.goal_error_m = (trajectory->derivative(x, 1.0, 0) - context.goal).norm();
    p.r.validation_ms = ms_since(begin);
  }

  /// The verdict on the validated trajectory.
  bool accept(Plan& p) {
    const Validation& v = p.r.validation;
    const std::string where = " at tau " + std::to_string(v.min_clearance_tau) + " (world " +
                              position(v.min_clearance_position) + ")";
    const std::string ended = "; last stage ended by " + last_termination(p.r) + ": hold position";
    if (!v.clearance_met && p.r.escape) {
      return fail(p.r, PlanStatus::kInCollision,
                  "the escape from a start " + metres(p.r.start_clearance) + " from an obstacle (robot radius " +
                      metres(config.robot_radius) + ") comes closer than the start, or back within the radius, at tau " +
                      std::to_string(v.first_short_tau) + "; the closest sample is " + metres(v.min_clearance) + where +
                      ended);
    }
    if (!v.clearance_met) {
      return fail(p.r, PlanStatus::kInCollision,
                  v.min_clearance < 0.0 || !std::isfinite(v.min_clearance)
                      ? "the optimised trajectory enters an obstacle (field distance " + metres(v.min_clearance) + where +
                            ")" + ended
                      : "the optimised trajectory passes " + metres(v.min_clearance) + " from an obstacle" + where +
                            ", closer than the robot radius " + metres(config.robot_radius) + ended);
    }
    if (v.unknown_samples > 0 && !config.unknown_is_free) {
      return fail(p.r, PlanStatus::kEntersUnknown,
                  "the optimised trajectory leaves known space: " + std::to_string(v.unknown_samples) + " of " +
                      std::to_string(v.samples) + " validation samples are unknown or outside the field, the first at tau " +
                      std::to_string(v.first_unknown_tau) + ended);
    }
    if (!(p.r.goal_error_m <= options.goal_tolerance)) {
      return fail(p.r, PlanStatus::kGoalNotReached,
                  "the trajectory ends " + std::to_string(p.r.goal_error_m) + " m from the local goal (tolerance " +
                      std::to_string(options.goal_tolerance) + " m)" + ended);
    }
    // Sampled maxima: a limit met with equality (up to rounding) is not a violation.
    if (p.r.max_speed > v_max * (1.0 + 1e-6) || p.r.max_acceleration > a_max * (1.0 + 1e-6)) {
      char text[200];
      std::snprintf(text, sizeof(text),
                    "the trajectory breaks the dynamic limits: %.3f m/s (v_max %.3f), %.3f m/s^2 (a_max %.3f)",
                    p.r.max_speed, v_max, p.r.max_acceleration, a_max);
      return fail(p.r, PlanStatus::kDynamicLimits, text + ended);
    }
    p.r.status = PlanStatus::kOk;
    p.r.message = std::string("goal ") + to_string(p.r.goal.status) + ": " + p.r.goal.message;
    if (p.r.ends_at_via()) {
      p.r.message = "detour " + std::to_string(p.r.detour) + " ends at its via point " + position(p.r.end) +
                    ", short of the local goal (no trajectory to the goal kept the clearance); " + p.r.message;
    }
    return true;
  }
};

Planner::Planner(const PipelineConfig& config, const PluginRegistry& registry, PlannerOptions options)
    : impl_(std::make_unique<Impl>()) {
  if (!(options.validation_spacing > 0.0) || !std::isfinite(options.validation_spacing)) {
    throw Error("planner: validation_spacing must be a finite length > 0 m");
  }
  if (!(options.goal_tolerance > 0.0)) throw Error("planner: goal_tolerance must be > 0");
  if (!(options.nominal_speed > 0.0)) throw Error("planner: nominal_speed must be > 0");
  if (!(options.v_max > 0.0) || !(options.a_max > 0.0)) {
    throw Error("planner: v_max and a_max must be > 0 (infinite: no limit)");
  }
  if (!(options.limits_horizon_s > 0.0)) throw Error("planner: limits_horizon_s must be > 0 (infinite: the whole plan)");
  if (!(options.escape_tolerance >= 0.0) || !std::isfinite(options.escape_tolerance)) {
    throw Error("planner: escape_tolerance must be a finite length >= 0 m");
  }
  if (options.detours < 0 || options.detours > 4) throw Error("planner: detours must be 0 to 4");
  if (!(options.detour_clearance >= 0.0) || !std::isfinite(options.detour_clearance)) {
    throw Error("planner: detour_clearance must be a finite length >= 0 m");
  }
  if (!(options.detour_max_offset >= 0.1) || !std::isfinite(options.detour_max_offset)) {
    throw Error("planner: detour_max_offset must be a finite length >= 0.1 m");
  }
  if (!(config.robot_radius >= 0.0) || !std::isfinite(config.robot_radius)) {
    throw Error(config.source + ": robot_radius must be a finite length >= 0 m");
  }
  Impl& m = *impl_;
  m.config = config;
  m.options = options;
  m.trajectory = create<Trajectory>(registry, config.trajectory.plugin, config.trajectory.params, config.trajectory.where);
  m.sampler = create<Trajectory>(registry, config.trajectory.plugin, config.trajectory.params, config.trajectory.where);
  m.selector = create<GoalSelector>(registry, config.goal_selector.plugin, config.goal_selector.params,
                                    config.goal_selector.where);
  for (const StageConfig& stage : config.stages) {
    std::vector<WeightedTerm> terms;
    for (const CostConfig& cost : stage.costs) {
      terms.push_back(WeightedTerm{cost.term, create<CostTerm>(registry, cost.term, cost.params, cost.where),
                                   cost.weight, cost.constraint});
    }
    m.stages.push_back(Impl::Stage{stage.name,
                                   create<Optimizer>(registry, stage.solver.plugin, stage.solver.params, stage.solver.where),
                                   std::make_unique<StageProblem>(std::move(terms))});
  }
  m.context.trajectory = m.trajectory.get();
  // The limits of the time scale and of validation: the pipeline's dynamic_limits, else the options'.
  m.v_max = options.v_max;
  m.a_max = options.a_max;
  for (const StageConfig& stage : config.stages) {
    for (const CostConfig& cost : stage.costs) {
      if (cost.term != "dynamic_limits") continue;
      m.v_max = cost.params.real("v_max");
      m.a_max = cost.params.real("a_max");
    }
  }
}

Planner::~Planner() = default;

const Trajectory& Planner::trajectory() const { return *impl_->trajectory; }
const PipelineConfig& Planner::config() const { return impl_->config; }
const PlannerOptions& Planner::options() const { return impl_->options; }

PlanResult Planner::plan(const Vec3& start, const GlobalPath& path, const DistanceField& planning_field) {
  VehicleState state;
  state.position = start;
  return plan_from(state, false, path, planning_field, WarmStart{}, nullptr);
}

PlanResult Planner::plan(const VehicleState& state, const GlobalPath& path, const DistanceField& planning_field,
                         const WarmStart& warm, const DistanceField* validation_field) {
  return plan_from(state, true, path, planning_field, warm, validation_field);
}

PlanResult Planner::plan_from(const VehicleState& state, bool fixed_start, const GlobalPath& path,
                              const DistanceField& planning_field, const WarmStart& warm,
                              const DistanceField* validation_field) {
  const auto begin = Clock::now();
  Impl& m = *impl_;
  PlanResult r;
  r.start = state.position;
  r.start_state = state;
  r.robot_radius = m.config.robot_radius;
  r.v_max = m.v_max;
  r.a_max = m.a_max;
  CountingField field(planning_field, r.field);
  Impl::Plan p{state.position, path, field, r, state, fixed_start, warm, validation_field};
  m.set_start(p, 1.0);
  r.attempted_start = r.trajectory_start;

  if (m.check_start(p) && m.select(p) && m.fit(p)) {
    m.validate(p);
    if (m.accept(p)) r.parameters = m.x;
  }
  m.context.initial_parameters = nullptr;
  r.success = r.status == PlanStatus::kOk || r.status == PlanStatus::kAtGoal;
  if (!r.success || r.status == PlanStatus::kAtGoal) {
    // The fallback holds position: a free start with all parameters zero is p(tau) = 0.
    r.trajectory_start = TrajectoryStart{};
    m.trajectory->set_start(r.trajectory_start);
    r.parameters = Eigen::VectorXd::Zero(m.trajectory->num_parameters());
  }
  r.coefficients = m.trajectory->coefficients(r.parameters);
  r.loop_time_ms = ms_since(begin);
  return r;
}

std::vector<TrajectorySample> Planner::sample(const PlanResult& result, int count) const {
  return sample(result, result.parameters, count);
}

std::vector<TrajectorySample> Planner::sample(const PlanResult& result, const Eigen::VectorXd& parameters,
                                              int count) const {
  if (count < 2) throw Error("planner: sample count must be >= 2");
  const std::lock_guard<std::mutex> lock(impl_->sampler_mutex);
  const Trajectory& trajectory = impl_->sampler_for(result, parameters);
  const double T = result.duration_s > 0.0 ? result.duration_s : 1.0;
  std::vector<TrajectorySample> samples(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    TrajectorySample& s = samples[static_cast<std::size_t>(k)];
    s.tau = static_cast<double>(k) / (count - 1);
    s.t = s.tau * T;
    const TrajectoryPoint p = trajectory.point(parameters, s.tau);
    s.position = result.start + p.position;
    s.velocity = p.velocity / T;
    s.acceleration = p.acceleration / (T * T);
    s.jerk = p.jerk / (T * T * T);
  }
  return samples;
}

std::vector<std::vector<double>> Planner::coefficients(const PlanResult& result, const Eigen::VectorXd& parameters) const {
  const std::lock_guard<std::mutex> lock(impl_->sampler_mutex);
  return impl_->sampler_for(result, parameters).coefficients(parameters);
}

TrajectorySample Planner::sample_at(const PlanResult& result, double t) const {
  const double T = result.duration_s > 0.0 ? result.duration_s : 1.0;
  const std::lock_guard<std::mutex> lock(impl_->sampler_mutex);
  impl_->sampler->set_start(result.trajectory_start);
  TrajectorySample s;
  s.t = std::clamp(t, 0.0, T);
  s.tau = s.t / T;
  const TrajectoryPoint p = impl_->sampler->point(result.parameters, s.tau);
  s.position = result.start + p.position;
  s.velocity = p.velocity / T;
  s.acceleration = p.acceleration / (T * T);
  s.jerk = p.jerk / (T * T * T);
  return s;
}

}  // namespace c3to
