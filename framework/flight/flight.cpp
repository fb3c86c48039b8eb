// fly(): the closed loop of sensing, mapping (and training), planning and following.

#include "c3to/flight.hpp"
#include "c3to/timing.hpp"

#include "c3to/error.hpp"
#include "global_route.hpp"
#include "mapping_thread.hpp"
#include "path_progress.hpp"
#include "c3to/flight_motion.hpp"
#include "c3to/flight_record.hpp"
#include "c3to/flight_replanner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <tuple>
#include <thread>
#include <variant>

namespace c3to {

const char* to_string(FlightStatus status) {
  switch (status) {
    case FlightStatus::kReachedGoal: return "reached_goal";
    case FlightStatus::kCollision: return "collision";
    case FlightStatus::kTimeLimit: return "time_limit";
    case FlightStatus::kNoProgress: return "no_progress";
    case FlightStatus::kOscillation: return "oscillation";
    case FlightStatus::kStartInCollision: return "start_in_collision";
    case FlightStatus::kDynamicLimits: return "dynamic_limits_exceeded";
    case FlightStatus::kNoGlobalPath: return "no_global_path";
  }
  return "?";
}

SeriesStats SeriesStats::of(std::vector<double> values) {
  SeriesStats s;
  s.count = static_cast<int>(values.size());
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  auto quantile = [&](double q) {
    const double position = q * static_cast<double>(values.size() - 1);
    const auto below = static_cast<std::size_t>(std::floor(position));
    const std::size_t above = std::min(below + 1, values.size() - 1);
    return values[below] + (position - static_cast<double>(below)) * (values[above] - values[below]);
  };
  s.median = quantile(0.5);
  s.p95 = quantile(0.95);
  s.max = values.back();
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  return s;
}

namespace {

using Clock = std::chrono::steady_clock;

void check_options(const FlightOptions& o) {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw Error(std::string("flight options: ") + what);
  };
  require(o.step_s > 0.0 && std::isfinite(o.step_s), "step_s must be > 0");
  require(o.replanning_period_s > 0.0 && std::isfinite(o.replanning_period_s), "replanning_period_s must be > 0");
  require(o.max_time_s > 0.0 && std::isfinite(o.max_time_s), "max_time_s must be > 0");
  require(o.nominal_speed > 0.0, "nominal_speed must be > 0");
  require(o.goal_tolerance_m > 0.0, "goal_tolerance_m must be > 0");
  require(o.lidar_rate_hz > 0.0, "lidar_rate_hz must be > 0");
  require(o.braking_deceleration > 0.0, "braking_deceleration must be > 0");
  require(o.braking_jerk > 0.0, "braking_jerk must be > 0 (infinite: no jerk limit)");
  require(o.v_max > 0.0 && o.a_max > 0.0, "v_max and a_max must be > 0");
  require(o.stall_time_s > 0.0 && o.stall_progress_m > 0.0, "stall_time_s and stall_progress_m must be > 0");
  require(o.global_planning_margin_m >= 0.0, "global_planning_margin_m must be >= 0");
  require(o.detour_to_via_when_stuck >= 0, "detour_to_via_when_stuck must be >= 0 (0: never)");
  require(o.nearer_goal_attempts >= 0 && o.nearer_goal_attempts <= 8, "nearer_goal_attempts must be 0 to 8 (0: never)");
  require(o.global_replan_when_stuck >= 0, "global_replan_when_stuck must be >= 0 (0: never)");
}

}  // namespace

bool pipeline_dynamic_limits(const PipelineConfig& config, double& v_max, double& a_max) {
  bool found = false;
  for (const StageConfig& stage : config.stages) {
    for (const CostConfig& cost : stage.costs) {
      if (cost.term != "dynamic_limits") continue;
      v_max = cost.params.real("v_max");
      a_max = cost.params.real("a_max");
      found = true;
    }
  }
  return found;
}

FlightResult fly(const PipelineConfig& pipeline, const PluginRegistry& registry, const Scenario& scenario,
                 const FlightOptions& options) {
  check_options(options);
  const PipelineConfig config = for_scenario(pipeline, scenario);
  if (scenario.path.waypoints.empty() && !scenario.goal_only) {
    throw Error(scenario.source + ": the scenario has no global path to fly");
  }
  if (!scenario.goal_only) {
    // The vehicle joins its path through the local window (the goal selector aims at the path
    // in it): a path that starts kilometres away would be flown to at the nominal speed, with
    // global replans over the whole box between them, and end at the time limit.
    flight::PathProgress join;
    join.reset(scenario.path.waypoints, scenario.start);
    const Vec3 nearest = join.point();
    const Vec3 w = config.local_window_size;
    if (!Aabb::from_centre(scenario.start, w).contains(nearest)) {
      char text[400];
      std::snprintf(text, sizeof(text), ": the start [%.3f, %.3f, %.3f] is %.3f m from its global path (nearest point "
                    "[%.3f, %.3f, %.3f]), outside the local window around it (%.1f x %.1f x %.1f m, the pipeline's "
                    "local_window): a flight joins its path inside that window; begin the path near the start (or give "
                    "only a goal)", scenario.start.x(), scenario.start.y(), scenario.start.z(),
                    (nearest - scenario.start).norm(), nearest.x(), nearest.y(), nearest.z(), w.x(), w.y(), w.z());
      throw Error(scenario.source + text);
    }
  }
  const auto wall_begin = Clock::now();

  FlightResult r;
  r.scenario = scenario.name;
  r.pipeline = config.source;
  r.seed = options.seed;
  r.robot_radius_m = scenario.robot_radius;
  r.v_max = options.v_max;
  r.a_max = options.a_max;
  double braking = options.braking_deceleration;
  if (pipeline_dynamic_limits(config, r.v_max, r.a_max)) braking = r.a_max;

  // The flight's persistent field: built once, fed by the LiDAR for the whole flight. A field
  // with a `seed` (a trained network's initialisation and sampling) takes the flight's, so that
  // a flight's seed decides everything random in it.
  PipelineConfig seeded = config;
  for (ComponentConfig* c : {&seeded.field, seeded.field_teacher ? &*seeded.field_teacher : nullptr}) {
    if (c && c->params.has("seed") && std::holds_alternative<std::int64_t>(c->params.values().at("seed"))) {
      c->params.set("seed", static_cast<std::int64_t>(options.seed));
    }
  }
  const FieldAndTeacher built = create_field_and_teacher(seeded, registry);
  const std::shared_ptr<FieldSource> source = built.field;
  const std::shared_ptr<FieldSource> guard = options.teacher_guard ? built.teacher : nullptr;
  MapUpdater* updater = source->map_updater();
  PlannerOptions planner_options;
  planner_options.nominal_speed = options.nominal_speed;
  planner_options.v_max = r.v_max;  // the flight's limits also bound each plan's time scale
  planner_options.a_max = r.a_max;
  // The vehicle flies each plan until the next one (two periods: margin for a late plan).
  planner_options.limits_horizon_s = 2.0 * options.replanning_period_s;
  planner_options.detour_to_via = options.detour_to_via;
  flight::Replanner replanner(config, registry, planner_options, options);
  LidarOptions lidar_options = options.lidar;
  lidar_options.seed = options.seed;
  Lidar lidar(lidar_options);
  // The ground truth: the scenario's primitives, mesh or OctoMap, what the sensor sees and every
  // clearance is measured on.
  const GroundTruthPtr truth = scenario.truth();
  const auto clearance = [&truth](const Vec3& p) { return truth->distance(p); };
  // A start inside an obstacle, or a goal the robot cannot occupy, makes no flight (it would end
  // as no_progress or oscillation, far from the cause): said before anything is built. A start
  // closer than the robot radius is a flight: the planner escapes from it.
  const Vec3 mission_goal = scenario.goal_only || scenario.path.waypoints.empty() ? scenario.goal
                                                                                 : scenario.path.waypoints.back();
  for (const auto& [name, point, least] : {std::tuple<const char*, Vec3, double>{"start", scenario.start, 0.0},
                                           {"goal", mission_goal, scenario.robot_radius}}) {
    const double d = clearance(point);
    if (!(d >= least)) {
      char text[200];
      std::snprintf(text, sizeof(text), ": the %s [%.3f, %.3f, %.3f] is %.3f m from the ground truth's obstacles (%s; "
                    "robot radius %.3f m)", name, point.x(), point.y(), point.z(), d,
                    d < 0.0 ? "inside an obstacle" : "the robot does not fit there", scenario.robot_radius);
      throw Error(scenario.source + text);
    }
  }
  // The global path: the scenario's, or planned on the prior map (a goal-only scenario).
  flight::GlobalRoute route(config, registry, scenario, options.global_planning_margin_m);
  if (!route.plan_on_prior_map(scenario)) {
    r.status = FlightStatus::kNoGlobalPath;
    r.message = "no global path on the prior map: " + route.message();
    r.global_plans = route.plans();
    r.global_plan_failures = route.failures();
    return r;
  }
  const Vec3 goal = route.path().waypoints.back();

  const double dt = options.step_s;
  const long sensor_steps = std::max(1L, std::lround(1.0 / (options.lidar_rate_hz * dt)));
  const long plan_steps = std::max(1L, std::lround(options.replanning_period_s / dt));
  const long max_steps = static_cast<long>(std::ceil(options.max_time_s / dt));

  VehicleState state{scenario.start, scenario.start_velocity, Vec3::Zero()};
  std::unique_ptr<flight::Motion> motion;  // none until the first plan
  double motion_begin = 0.0;

  // The prior map, surveyed before take-off (the unmapped obstacles are not in it).
  if (updater && options.prior_survey_spacing_m > 0.0) {
    const auto survey_begin = Clock::now();
    LidarOptions survey_lidar = options.prior_survey_lidar;
    survey_lidar.seed = options.seed;
    r.survey_scans = survey_prior_map(*updater, scenario, route.path().waypoints, options.prior_survey_spacing_m,
                                      survey_lidar, options.lidar_mount);
    r.survey_wall_s = std::chrono::duration<double>(Clock::now() - survey_begin).count();
  }

  std::unique_ptr<flight::MappingThread> mapping;
  if (updater && options.realtime) mapping = std::make_unique<flight::MappingThread>(*updater);
  flight::FlightRecord record(r);
  // The field serves the local window around the vehicle (a rolling EDT box moves with it).
  auto update_region = [&](const Vec3& position) {
    const auto begin = Clock::now();
    source->set_region_of_interest(Aabb::from_centre(position, config.local_window_size));
    record.region_update_ms.push_back(ms_since(begin));
  };
  update_region(state.position);
  double last_scan_t = -std::numeric_limits<double>::infinity();
  FieldPtr field = source->snapshot();

  // Progress is the path length left (a loop's straight-line distance to the goal grows on its
  // way out), measured against the current global path.
  flight::PathProgress progress;
  progress.reset(route.path().waypoints, state.position);
  int progress_revision = route.revision();
  Vec3 progress_position = state.position;
  double best_remaining = progress.remaining();
  double improved_at = 0.0, flown_at_improvement = 0.0;
  bool finished = false;
  r.status = FlightStatus::kTimeLimit;

  auto pace_begin = wall_begin;  // real time: the simulated clock's wall origin
  for (long k = 0; !finished; ++k) {
    const double t = static_cast<double>(k) * dt;
    if (options.realtime) std::this_thread::sleep_until(pace_begin + std::chrono::duration<double>(t));
    if (k > 0 && (k % sensor_steps == 0 || k % plan_steps == 0)) update_region(state.position);

    // 1. Sense and map: the scan at the vehicle's pose goes to the field's map updater.
    if (updater && k % sensor_steps == 0) {
      Pose body;
      body.position = state.position;
      Pose sensor;
      sensor.position = body.transform(options.lidar_mount.position);
      sensor.orientation = body.orientation * options.lidar_mount.orientation;
      SensorScan scan = lidar.capture(*truth, sensor);
      ++r.scans;
      if (mapping) {
        mapping->submit(std::move(scan), t);
        if (k == 0) {
          // Take-off waits for the first map, as a vehicle would: the clock starts once the
          // field reflects the first scan.
          mapping->wait_until_completed(t);
          pace_begin = Clock::now();
        }
      } else {
        const auto begin = Clock::now();
        updater->integrate_with_free_rays(scan.cloud, scan.free_ray_ends, scan.sensor);
        record.map_update_ms.push_back(ms_since(begin));
        const auto wait_begin = Clock::now();
        updater->wait_until_current();
        record.training_ms.push_back(ms_since(wait_begin));
        last_scan_t = t;
      }
    }

    // 2. Plan at the replanning period from the vehicle's state, on the newest snapshot.
    if (k % plan_steps == 0) {
      // The scan time first: the snapshot taken after it reflects at least that scan.
      if (mapping) last_scan_t = mapping->completed_scan_time();
      field = source->snapshot();
      FlightPlan plan;
      plan.t = t;
      plan.window = Aabb::from_centre(state.position, config.local_window_size);
      // Before the field reflects any scan, its snapshot is the map at take-off.
      plan.snapshot_age_s = !updater ? 0.0 : std::isfinite(last_scan_t) ? t - last_scan_t : t;
      if (field) {
        plan.field_revision = field->revision();
        WarmStart warm;
        const auto* planned = dynamic_cast<const flight::PlannedMotion*>(motion.get());
        if (planned && options.warm_start) warm = WarmStart{&planned->result(), t - motion_begin};
        const bool stalling = t - improved_at > 0.5 * options.stall_time_s;
        replanner.set_guard(guard ? guard->snapshot() : nullptr);
        flight::Replan replan = replanner.plan(state, route, progress, *field, warm, stalling);
        r.teacher_vetoes += replan.guard.vetoes;
        r.teacher_passes += replan.guard.passes;
        if (replan.stuck) ++r.stuck_plans;
        plan.nearer_goal_attempts = replan.nearer_goal_attempts;
        plan.global_replan = replan.global_replan;
        if (replan.nearer_goal_attempts > 0 && replan.result.success) ++r.nearer_goal_plans;
        if (replan.global_replan) ++r.stuck_global_replans;
        plan.result = std::move(replan.result);
      } else {
        plan.result.message = "the field has no snapshot yet";
      }
      ++r.plans;
      record.loop_ms.push_back(plan.result.loop_time_ms);
      record.snapshot_age_s.push_back(plan.snapshot_age_s);
      const PlanResult& pr = plan.result;
      if (pr.success && pr.status == PlanStatus::kOk && pr.duration_s > 0.0) {
        auto next = std::make_unique<flight::PlannedMotion>(pr);
        const VehicleState start = next->at(0.0);
        plan.velocity_jump = (start.velocity - state.velocity).norm();
        plan.acceleration_jump = (start.acceleration - state.acceleration).norm();
        r.max_velocity_jump = std::max(r.max_velocity_jump, plan.velocity_jump);
        r.max_acceleration_jump = std::max(r.max_acceleration_jump, plan.acceleration_jump);
        r.max_velocity_jump_relative =
            std::max(r.max_velocity_jump_relative, plan.velocity_jump / std::max(state.velocity.norm(), 1e-3));
        r.max_acceleration_jump_relative = std::max(r.max_acceleration_jump_relative,
                                                    plan.acceleration_jump / std::max(state.acceleration.norm(), 1e-3));
        motion = std::move(next);
        motion_begin = t;
      } else if (!pr.success) {
        ++r.plans_failed;
        if (!motion || !motion->braking()) {
          // Brake along the rest of the last safe trajectory.
          const auto* planned = dynamic_cast<const flight::PlannedMotion*>(motion.get());
          std::vector<Vec3> path;
          if (planned) path = planned->remaining_path(t - motion_begin, 0.05);
          motion = std::make_unique<flight::BrakingMotion>(state, std::move(path), braking, options.braking_jerk);
          motion_begin = t;
          ++r.brakes;
        }
        plan.braking = true;
      }
      if (pr.duration_s > 0.0 || pr.success) {
        plan.samples = pr.sample(41);
        double worst = std::numeric_limits<double>::infinity();
        Points at(3, static_cast<Eigen::Index>(plan.samples.size()));
        std::vector<double> true_distance(plan.samples.size());
        for (std::size_t i = 0; i < plan.samples.size(); ++i) {
          true_distance[i] = clearance(plan.samples[i].position);
          worst = std::min(worst, true_distance[i]);
          at.col(static_cast<Eigen::Index>(i)) = plan.samples[i].position;
        }
        plan.ground_truth_min_clearance_m = worst;
        if (field) {
          // How far the planning field is from the truth where this plan goes.
          FieldSamples read;
          field->evaluate(at, read, false);
          double error = 0.0, over = -std::numeric_limits<double>::infinity();
          for (std::size_t i = 0; i < true_distance.size(); ++i) {
            const double d = read.distance[static_cast<Eigen::Index>(i)] - true_distance[i];
            error = std::max(error, std::abs(d));
            over = std::max(over, d);
          }
          plan.field_error_max_m = error;
          plan.field_overestimate_max_m = over;
          r.field_overestimate_max_m = std::max(r.field_overestimate_max_m, over);
        }
      }
      // At the local goal already (or no snapshot): keep the motion, or hold from the start.
      if (!motion) motion = std::make_unique<flight::BrakingMotion>(state, std::vector<Vec3>{}, braking, options.braking_jerk);
      r.plan_log.push_back(std::move(plan));
      if (options.progress) {
        FlightProgress line;
        line.time_s = t;
        line.max_time_s = options.max_time_s;
        line.distance_to_goal_m = (state.position - goal).norm();
        // From the vehicle, not from its projection: a vehicle beside the path's end still has
        // the way to it to fly.
        line.path_left_m = progress.remaining() + (state.position - progress.point()).norm();
        line.path_length_m = progress.length();
        line.nominal_speed = options.nominal_speed;
        line.plans = r.plans;
        line.wall_s = std::chrono::duration<double>(Clock::now() - wall_begin).count();
        options.progress(line);
      }
    }

    // 3. Record the vehicle against the ground truth; end on a collision, the goal, a stall.
    FlightSample sample;
    sample.t = t;
    sample.state = state;
    sample.clearance_m = clearance(state.position);
    sample.braking = motion->braking();
    if (field) {
      FieldSamples at;
      field->evaluate(Points(state.position), at, false);
      sample.field_status = at.status[0];
    } else {
      sample.field_status = PointStatus::kUnknown;
    }
    record.add(sample);
    const double to_goal = (state.position - goal).norm();
    if (!(sample.clearance_m >= scenario.robot_radius)) {
      ++r.collisions;
      r.status = k == 0 ? FlightStatus::kStartInCollision : FlightStatus::kCollision;
      char text[200];
      std::snprintf(text, sizeof(text), "ground-truth clearance %.3f m < robot radius %.3f m at t = %.2f s", sample.clearance_m,
                    scenario.robot_radius, t);
      r.message = text;
      break;
    }
    if (to_goal <= options.goal_tolerance_m) {
      r.status = FlightStatus::kReachedGoal;
      r.message = "reached the goal";
      break;
    }
    // The projection may move as far as the vehicle flew since the last step, and a little more
    // for a path that bends away from the vehicle's line.
    progress.update(state.position, (state.position - progress_position).norm() + 1.0);
    progress_position = state.position;
    if (route.revision() != progress_revision) {
      // A new global path (the replanner has put the projection on it): progress counts along
      // it from here on, within the same stall time (a planner that keeps finding paths the
      // vehicle cannot follow must not fly forever).
      progress_revision = route.revision();
      best_remaining = progress.remaining();
    }
    if (progress.remaining() < best_remaining - options.stall_progress_m) {
      best_remaining = progress.remaining();
      improved_at = t;
      flown_at_improvement = r.distance_m;
    } else if (t - improved_at > options.stall_time_s) {
      const double flown = r.distance_m - flown_at_improvement;
      r.status = flown > 4.0 * options.stall_progress_m ? FlightStatus::kOscillation : FlightStatus::kNoProgress;
      char text[240];
      std::snprintf(text, sizeof(text),
                    "no progress for %.1f s: %.2f m of path left (%.2f m from the goal), flew %.2f m meanwhile",
                    options.stall_time_s, progress.remaining(), to_goal, flown);
      r.message = text;
      break;
    }
    if (k >= max_steps) {
      r.message = "time limit reached";
      break;
    }

    // 4. Follow: a plan that runs out before the next one brakes from its end state.
    const double next_t = static_cast<double>(k + 1) * dt;
    if (next_t - motion_begin > motion->duration()) {
      const double end = motion->duration();
      motion = std::make_unique<flight::BrakingMotion>(motion->at(end), std::vector<Vec3>{}, braking, options.braking_jerk);
      motion_begin += end;
      ++r.brakes;
    }
    const VehicleState next = motion->at(next_t - motion_begin);
    r.distance_m += (next.position - state.position).norm();
    state = next;
  }

  if (mapping) {
    mapping->stop();
    r.scans_dropped = mapping->dropped();
    record.map_update_ms = mapping->integrate_ms();
    record.training_ms = mapping->wait_ms();
  }
  if (r.status == FlightStatus::kReachedGoal && r.dynamic_limit_violations > 0) {
    char text[240];
    std::snprintf(text, sizeof(text),
                  "reached the goal, but %d flown samples break the dynamic limits (max %.3f m/s, v_max %.3f; "
                  "max %.3f m/s^2, a_max %.3f)",
                  r.dynamic_limit_violations, r.max_velocity, r.v_max, r.max_acceleration, r.a_max);
    r.status = FlightStatus::kDynamicLimits;
    r.message = text;
  }
  r.success = r.status == FlightStatus::kReachedGoal && r.collisions == 0;
  r.global_plans = route.plans();
  r.global_plan_failures = route.failures();
  r.global_path = route.path();
  r.global_plan_message = route.message();
  r.field_memory_bytes = static_cast<double>(source->memory_bytes());
  record.finish(wall_begin);
  return r;
}

}  // namespace c3to
