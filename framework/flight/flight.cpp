// fly(): the closed loop of sensing, mapping (and training), planning and following.

#include "c3to/flight.hpp"
#include "c3to/timing.hpp"

#include "c3to/error.hpp"
#include "global_route.hpp"
#include "path_progress.hpp"
#include "c3to/flight_loop.hpp"
#include "c3to/flight_mapper.hpp"
#include "c3to/flight_record.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <tuple>
#include <thread>
#include <variant>

namespace c3to {

namespace {

using Clock = std::chrono::steady_clock;

// A flight needs a path to fly that it can join through its local window (the goal selector
// aims at the path in it): a path that starts kilometres away would be flown to at the nominal
// speed, with global replans over the whole box between them, and end at the time limit.
void check_path(const PipelineConfig& config, const Scenario& scenario) {
  if (scenario.goal_only) return;
  if (scenario.path.waypoints.empty()) throw Error(scenario.source + ": the scenario has no global path to fly");
  flight::PathProgress join;
  join.reset(scenario.path.waypoints, scenario.start);
  const Vec3 nearest = join.point();
  const Vec3 w = config.local_window_size;
  if (Aabb::from_centre(scenario.start, w).contains(nearest)) return;
  char text[400];
  std::snprintf(text, sizeof(text), ": the start [%.3f, %.3f, %.3f] is %.3f m from its global path (nearest point "
                "[%.3f, %.3f, %.3f]), outside the local window around it (%.1f x %.1f x %.1f m, the pipeline's "
                "local_window): a flight joins its path inside that window; begin the path near the start (or give "
                "only a goal)", scenario.start.x(), scenario.start.y(), scenario.start.z(),
                (nearest - scenario.start).norm(), nearest.x(), nearest.y(), nearest.z(), w.x(), w.y(), w.z());
  throw Error(scenario.source + text);
}

// A start inside an obstacle, or a goal the robot cannot occupy, makes no flight (it would end
// as no_progress or oscillation, far from the cause): said before anything is built. A start
// closer than the robot radius is a flight: the planner escapes from it.
void check_start_and_goal(const Scenario& scenario, const GroundTruth& truth) {
  const Vec3 goal = scenario.goal_only || scenario.path.waypoints.empty() ? scenario.goal
                                                                          : scenario.path.waypoints.back();
  for (const auto& [name, point, least] : {std::tuple<const char*, Vec3, double>{"start", scenario.start, 0.0},
                                           {"goal", goal, scenario.robot_radius}}) {
    const double d = truth.distance(point);
    if (d >= least) continue;
    char text[200];
    std::snprintf(text, sizeof(text), ": the %s [%.3f, %.3f, %.3f] is %.3f m from the ground truth's obstacles (%s; "
                  "robot radius %.3f m)", name, point.x(), point.y(), point.z(), d,
                  d < 0.0 ? "inside an obstacle" : "the robot does not fit there", scenario.robot_radius);
    throw Error(scenario.source + text);
  }
}

// A field with a `seed` (a trained network's initialisation and sampling) takes the flight's,
// so that a flight's seed decides everything random in it.
PipelineConfig seeded(PipelineConfig config, std::uint64_t seed) {
  for (ComponentConfig* c : {&config.field, config.field_teacher ? &*config.field_teacher : nullptr}) {
    if (c && c->params.has("seed") && std::holds_alternative<std::int64_t>(c->params.values().at("seed"))) {
      c->params.set("seed", static_cast<std::int64_t>(seed));
    }
  }
  return config;
}

Pose sensor_pose(const VehicleState& state, const Pose& mount) {
  Pose body;
  body.position = state.position;
  Pose sensor;
  sensor.position = body.transform(mount.position);
  sensor.orientation = body.orientation * mount.orientation;
  return sensor;
}

// The flight's end at the sample just recorded: a collision, the goal, a stall or the time
// limit; false while it flies on.
bool ends(FlightResult& r, const FlightSample& sample, long k, long max_steps, const Scenario& scenario,
          const FlightOptions& options, flight::LocalLoop& loop) {
  if (!(sample.clearance_m >= scenario.robot_radius)) {
    ++r.collisions;
    r.status = k == 0 ? FlightStatus::kStartInCollision : FlightStatus::kCollision;
    char text[200];
    std::snprintf(text, sizeof(text), "ground-truth clearance %.3f m < robot radius %.3f m at t = %.2f s",
                  sample.clearance_m, scenario.robot_radius, sample.t);
    r.message = text;
    return true;
  }
  if ((sample.state.position - loop.path().waypoints.back()).norm() <= options.goal_tolerance_m) {
    r.status = FlightStatus::kReachedGoal;
    r.message = "reached the goal";
    return true;
  }
  if (const std::optional<flight::Stall> stall = loop.track(sample.state.position, sample.t, r.distance_m)) {
    r.status = stall->status;
    r.message = stall->message;
    return true;
  }
  if (k >= max_steps) {
    r.message = "time limit reached";
    return true;
  }
  return false;
}

FlightProgress progress_line(double t, const VehicleState& state, const FlightResult& r, const FlightOptions& options,
                             const flight::LocalLoop& loop, Clock::time_point wall_begin) {
  FlightProgress line;
  line.time_s = t;
  line.max_time_s = options.max_time_s;
  line.distance_to_goal_m = (state.position - loop.path().waypoints.back()).norm();
  line.path_left_m = loop.path_left(state.position);
  line.nominal_speed = options.nominal_speed;
  line.plans = r.plans;
  line.wall_s = std::chrono::duration<double>(Clock::now() - wall_begin).count();
  return line;
}

// What is left once the loop ends: the dynamic limits' verdict, the route's figures.
void finish(FlightResult& r, const flight::LocalLoop& loop) {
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
  r.brakes = loop.brakes();
  r.global_plans = loop.route().plans();
  r.global_plan_failures = loop.route().failures();
  r.global_path = loop.route().path();
  r.global_plan_message = loop.route().message();
}

}  // namespace

FlightResult fly(const PipelineConfig& pipeline, const PluginRegistry& registry, const Scenario& scenario,
                 const FlightOptions& options) {
  check_flight_options(options, "flight options");
  const PipelineConfig config = for_scenario(pipeline, scenario);
  check_path(config, scenario);
  // The ground truth: the scenario's primitives, mesh or OctoMap, what the sensor sees and every
  // clearance is measured on.
  const GroundTruthPtr truth = scenario.truth();
  check_start_and_goal(scenario, *truth);
  const auto wall_begin = Clock::now();
  flight::LocalLoop loop(config, registry, scenario, options);

  FlightResult r;
  r.scenario = scenario.name;
  r.pipeline = config.source;
  r.seed = options.seed;
  r.robot_radius_m = scenario.robot_radius;
  r.v_max = loop.limits().v_max;
  r.a_max = loop.limits().a_max;
  // The flight's persistent field: built once, fed by the LiDAR for the whole flight.
  const FieldAndTeacher built = create_field_and_teacher(seeded(config, options.seed), registry);
  const std::shared_ptr<FieldSource> source = built.field;
  const std::shared_ptr<FieldSource> guard = options.teacher_guard ? built.teacher : nullptr;
  if (!loop.plan_on_prior_map(scenario)) {
    r.status = FlightStatus::kNoGlobalPath;
    r.message = "no global path on the prior map: " + loop.route().message();
    r.global_plans = loop.route().plans();
    r.global_plan_failures = loop.route().failures();
    return r;
  }
  LidarOptions lidar_options = options.lidar;
  lidar_options.seed = options.seed;
  Lidar lidar(lidar_options);
  MapUpdater* updater = source->map_updater();
  // The prior map, surveyed before take-off (the unmapped obstacles are not in it).
  if (updater && options.prior_survey_spacing_m > 0.0) {
    const auto survey_begin = Clock::now();
    LidarOptions survey_lidar = options.prior_survey_lidar;
    survey_lidar.seed = options.seed;
    r.survey_scans = survey_prior_map(*updater, scenario, loop.path().waypoints, options.prior_survey_spacing_m,
                                      survey_lidar, options.lidar_mount);
    r.survey_wall_s = std::chrono::duration<double>(Clock::now() - survey_begin).count();
  }

  flight::Mapper mapper(updater, options.realtime);
  flight::FlightRecord record(r);
  VehicleState state{scenario.start, scenario.start_velocity, Vec3::Zero()};
  // The field serves the local window around the vehicle (a rolling EDT box moves with it).
  auto update_region = [&] {
    const auto begin = Clock::now();
    source->set_region_of_interest(Aabb::from_centre(state.position, config.local_window_size));
    record.region_update_ms.push_back(ms_since(begin));
  };
  update_region();
  FieldPtr field = source->snapshot();
  r.status = FlightStatus::kTimeLimit;

  const double dt = options.step_s;
  const long sensor_steps = std::max(1L, std::lround(1.0 / (options.lidar_rate_hz * dt)));
  const long plan_steps = std::max(1L, std::lround(options.replanning_period_s / dt));
  const long max_steps = static_cast<long>(std::ceil(options.max_time_s / dt));
  auto pace_begin = wall_begin;  // real time: the simulated clock's wall origin
  for (long k = 0;; ++k) {
    const double t = static_cast<double>(k) * dt;
    if (options.realtime) std::this_thread::sleep_until(pace_begin + std::chrono::duration<double>(t));
    if (k > 0 && (k % sensor_steps == 0 || k % plan_steps == 0)) update_region();
    // 1. Sense and map: the scan at the vehicle's pose goes to the field's map updater.
    if (mapper.maps() && k % sensor_steps == 0) {
      mapper.submit(lidar.capture(*truth, sensor_pose(state, options.lidar_mount)), t);
      if (k == 0 && mapper.realtime()) {
        // Take-off waits for the first map, as a vehicle would: the clock starts once the
        // field reflects the first scan.
        mapper.wait_until_reflected(t);
        pace_begin = Clock::now();
      }
    }
    // 2. Plan at the replanning period from the vehicle's state, on the newest snapshot, and
    // at once when a scan shows the plan flown unsafe (FlightOptions::replan_when_invalidated).
    const bool brought_forward = k % plan_steps != 0 && mapper.maps() && k % sensor_steps == 0 &&
                                 loop.plan_invalidated(*source->snapshot(), t);
    if (k % plan_steps == 0 || brought_forward) {
      // The scan time first: the snapshot taken after it reflects at least that scan. Before the
      // field reflects any scan, its snapshot is the map at take-off.
      const double scan_t = mapper.reflected_time();
      field = source->snapshot();
      const double age = !mapper.maps() ? 0.0 : std::isfinite(scan_t) ? t - scan_t : t;
      FlightPlan plan = loop.replan(state, t, field, guard ? guard->snapshot() : nullptr, age);
      plan.brought_forward = brought_forward;
      record.add_plan(std::move(plan), truth.get(), field.get());
      if (options.progress) options.progress(progress_line(t, state, r, options, loop, wall_begin));
    }
    // 3. Record the vehicle against the ground truth; end on a collision, the goal, a stall.
    FlightSample sample = flight::observe(t, state, truth.get(), field.get());
    sample.braking = loop.motion()->braking();
    record.add(sample);
    if (ends(r, sample, k, max_steps, scenario, options, loop)) break;
    // 4. Follow: a plan that runs out before the next one brakes from its end state.
    const VehicleState next = loop.state_at(static_cast<double>(k + 1) * dt);
    r.distance_m += (next.position - state.position).norm();
    state = next;
  }
  mapper.finish(record);
  finish(r, loop);
  r.field_memory_bytes = static_cast<double>(source->memory_bytes());
  record.finish(wall_begin);
  return r;
}

}  // namespace c3to
