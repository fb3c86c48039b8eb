#pragma once
// A closed-loop flight: the vehicle senses its ground truth with a simulated LiDAR, the
// pipeline's field integrates the scans (a neural field forwards them to its teacher and
// trains), the planner replans from the vehicle's full state at a fixed period, and the vehicle
// follows each plan until the next one, braking when a plan fails. Every metric is measured
// against the ground truth, never against the planning field.
//
//   PluginRegistry& registry = default_registry();
//   PipelineConfig config = load_pipeline("ceres.yaml", registry);
//   Scenario scenario = load_scenario("s1_flight.yaml");
//   FlightOptions options;            // lock-step, 10 Hz LiDAR, replan every 0.5 s
//   options.seed = 3;
//   FlightResult flight = fly(config, registry, scenario, options);
//   std::cout << flight.summary();
//
// Lock-step mode (the default) is deterministic for a seed: sensing, map update, training and
// planning happen at fixed simulated times, each waiting for the previous step
// (MapUpdater::wait_until_current). Real-time mode (`realtime`) runs mapping and training on
// their own thread; take-off waits until the field reflects the first scan, then the planner
// takes the newest snapshot without waiting, and each plan records the age of the scan its
// snapshot reflects.
//
// The flight builds the field once (create_field) and keeps it for the whole flight: a map is
// built once per flight, not once per plan.

#include "c3to/option_table.hpp"
#include "c3to/pipeline.hpp"
#include "c3to/planner.hpp"
#include "c3to/scenario.hpp"
#include "c3to/sensor_sim.hpp"

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace c3to {

struct FlightProgress {
  double time_s = 0.0;             ///< simulated time
  double max_time_s = 0.0;         ///< the limit
  double distance_to_goal_m = 0.0;
  /// The vehicle's distance to its projection on the global path plus the path's length left
  /// from the projection (a vehicle beside the path's end still has the way to it to fly).
  double path_left_m = 0.0;
  double nominal_speed = 1.0;      ///< m/s, the flight's (FlightOptions::nominal_speed)
  int plans = 0;
  double wall_s = 0.0;             ///< wall-clock seconds since fly() began
};

/// The flight's default LiDAR (see FlightOptions::lidar).
inline LidarOptions default_flight_lidar() {
  LidarOptions o;
  o.horizontal_samples = 360;
  o.max_range = 30.0;
  return o;
}

/// The prior survey's default sensor (see FlightOptions::prior_survey_lidar): 32 rings over the
/// whole sphere (-90 to +90 degrees), 360 azimuth steps, 0.2 - 30 m. A prior map is a complete
/// map of the known space, floor and ceiling included, unlike the flight LiDAR's +-15 degrees.
inline LidarOptions default_survey_lidar() {
  LidarOptions o;
  o.channels = 32;
  o.vertical_fov_min_deg = -90.0;
  o.vertical_fov_max_deg = 90.0;
  o.horizontal_samples = 360;
  o.max_range = 30.0;
  return o;
}

/// Physical bounds of the flight options (flight_option_table()), shared by `c3to fly`'s
/// options, a bench file's `flight:` section and fly(), so that all accept and refuse the same
/// values.
inline constexpr double kMaxFlightTime = 86400.0;      ///< s, max_time_s (a simulated day)
inline constexpr double kMaxReplanningPeriod = 3600.0; ///< s, replanning_period_s
inline constexpr double kMaxSpeed = 100.0;             ///< m/s, nominal_speed
inline constexpr double kMaxRangeNoise = 10.0;         ///< m, a LiDAR's range_noise_stddev

struct FlightOptions {
  /// Simulated seconds per follower step (default 0.02): the vehicle state and its ground-truth
  /// clearance are recorded at this period. In (0, 1].
  double step_s = 0.02;
  /// Seconds between plans (default 0.5). Rounded to whole steps. In [step_s, 3600]: at most
  /// one plan per step.
  double replanning_period_s = 0.5;
  /// Simulated time limit in seconds (default 60). In (0, 86400].
  double max_time_s = 60.0;
  /// m/s (default 1.0, in (0, 100]): the planner's nominal speed (PlannerOptions::nominal_speed).
  double nominal_speed = 1.0;
  /// Metres (default 0.3): the flight reached its goal when the vehicle is this close to the
  /// global path's last waypoint.
  double goal_tolerance_m = 0.3;
  /// The LiDAR (default: a VLP-16's 16 rings over +-15 degrees, 0.2 - 30 m, but 360 azimuth
  /// steps per ring (1 degree) instead of its 1800, which keeps mapping to milliseconds per scan;
  /// set lidar.horizontal_samples = 1800 for the real sensor's density). Its rate sets the
  /// sensing period: one scan every 1 / lidar_rate_hz seconds.
  LidarOptions lidar = default_flight_lidar();
  double lidar_rate_hz = 10.0;   ///< scans per second (default 10), in (0, 1 / step_s]: at most one per step
  Pose lidar_mount;              ///< the sensor in the body frame (default identity, level)
  /// Deceleration of a braking manoeuvre in m/s^2 when the pipeline has no `dynamic_limits`
  /// term (default 3), at most a_max; with one, its a_max is used.
  double braking_deceleration = 3.0;
  /// m/s^3 (default 30, > 0; infinite: the deceleration steps on at once): how fast a braking
  /// manoeuvre's acceleration changes from the vehicle's to -deceleration and back to 0 at rest
  /// (flight::BrakingMotion), so that braking begins and ends without an acceleration step.
  double braking_jerk = 30.0;
  /// Let a plan end at a detour's via point short of the local goal (PlannerOptions::
  /// detour_to_via; default false). On a noisy forest it took a vehicle that hovered before two
  /// poles round them, but on S1/S2 it sent vehicles up to via points over unseen pole tops and
  /// out of the local window (docs/flight_results.md), so flights leave it off.
  bool detour_to_via = false;
  /// A vehicle stuck at rest before an obstacle plans with detour_to_via: when the last
  /// `detour_to_via_when_stuck` plans (default 2) failed and the vehicle is at rest (below
  /// 0.05 m/s), the next plan may end at a detour's via point beside the obstacle, from where
  /// the sensor sees past it; a failed plan at rest otherwise repeats identically. 0: never;
  /// at most 1000.
  int detour_to_via_when_stuck = 2;
  /// The teacher judges its student's trajectories (default true): in a pipeline with a
  /// `field.teacher` (the voxel ESDF a SIREN learns from), every trajectory optimised on the
  /// network is validated on the teacher where the teacher observed (Planner::plan's
  /// validation_field). One that comes closer than robot_radius to what the teacher observed is
  /// refused (in_collision, then the nearer local goals), one the network reads closer than
  /// robot_radius where the teacher reads it clear passes. A network can overestimate where its
  /// teacher knows better (a floor below the vehicle read 0.6 m when 0.07 m away) and
  /// underestimate too (an indoor door read too narrow to pass held a vehicle before it until
  /// the flight stalled); the guard costs one teacher query per validation sample. false: the
  /// planning field alone decides, as in the paper.
  bool teacher_guard = true;
  /// Nearer local goals (default 3, 0 to 8; 0: never, the paper's one plan): when a plan fails
  /// in its optimised trajectory (in_collision, enters_unknown, goal_not_reached,
  /// dynamic_limits_exceeded, solver_failed, non_finite: typically a trajectory that cuts the
  /// corner before a door), up to this many plans are made again, in the same step, towards
  /// nearer waypoints of the path: the furthest waypoint in sight (every waypoint up to it seen
  /// along a straight line that keeps robot_radius from what the field observed), half way to
  /// the failed goal (then a quarter ... when more attempts are allowed), and the waypoint after
  /// the nearest one last. The first that succeeds
  /// with every validation sample in observed space is flown (a nearer goal turns the vehicle
  /// harder, and where the field only guesses — unknown space read as free — braking is safer);
  /// only when none does does the vehicle brake. Each attempt costs about one plan.
  int nearer_goal_attempts = 3;
  /// A stuck vehicle has its global path planned again from where it is, on the current map
  /// (the pipeline's global_planner; nothing without one): when the last
  /// `global_replan_when_stuck` plans (default 4) failed with the vehicle below 0.05 m/s, or the
  /// flight made no progress along the path for half of stall_time_s (a vehicle hovering before
  /// a stepped-back goal plans successfully, and is stuck all the same). Once per stop: the
  /// vehicle must get going again before it asks again. 0: never; at most 1000.
  int global_replan_when_stuck = 4;
  /// Replan at once when the newest snapshot shows the plan being flown unsafe (default true):
  /// at every scan between two plans the rest of the trajectory followed is checked on the
  /// field (LocalLoop::plan_invalidated), and a point observed closer to an obstacle than the
  /// planning radius (or unknown, where the pipeline reads unknown space as occupied) brings
  /// the next plan forward to this step, instead of flying on into what the scan showed until
  /// the period ends (Fast-Planner's rule). false: plans at the period only, as in the paper.
  bool replan_when_invalidated = true;
  /// Limits the flown samples are checked against when the pipeline has no `dynamic_limits`
  /// term (defaults 2 m/s and 3 m/s^2, those of dynamic_limits); with one, its own. They also
  /// bound every plan's time scale (PlannerOptions::v_max / a_max), and a flight whose flown
  /// samples break them ends as kDynamicLimits, not a success.
  double v_max = 2.0;
  double a_max = 3.0;
  /// No progress: when the global path's length left (from the vehicle's projection onto the
  /// path, which follows the vehicle along the path: a path that turns away from its goal or
  /// loops back near its start is progress all the way) has not shrunk by `stall_progress_m`
  /// (default 0.25 m) within `stall_time_s` (default 8 s) the flight ends with kNoProgress, or
  /// with kOscillation when the vehicle flew more than 4 x stall_progress_m in that time. On a new
  /// global path (a replan) progress is measured along it from there on, within the same time.
  double stall_time_s = 8.0;
  double stall_progress_m = 0.25;
  /// Metres (default 0: off, the map starts empty; >= 0). When > 0 the prior map
  /// (Scenario::prior_map(): the ground truth without its `mapped: false` primitives) is surveyed
  /// before take-off: LiDAR scans of it from poses this far apart along the global path go to
  /// the map updater, as a map built on an earlier flight would.
  double prior_survey_spacing_m = 0.0;
  /// The sensor of the prior survey (default default_survey_lidar(): the whole sphere), mounted
  /// level at each survey pose. Noise-free unless set; its seed is the flight's.
  LidarOptions prior_survey_lidar = default_survey_lidar();
  /// Metres (default 3): a goal-only scenario's global path is planned (the pipeline's
  /// global_planner) over the box around start and goal grown by this much on every side.
  double global_planning_margin_m = 3.0;
  /// Warm start each plan from the unflown part of the previous one (default true).
  bool warm_start = true;
  /// Seed (default 1): the LiDAR noise and anything random in the flight; it also replaces the
  /// `seed` parameter of the pipeline's field and teacher when their class has one (siren_field:
  /// the network's initialisation and its training samples).
  std::uint64_t seed = 1;
  /// Real time (default false): mapping and training on their own thread, paced to wall time
  /// from the moment the field reflects the first scan. A map updater's error is rethrown as
  /// c3to::Error, as in lock-step.
  bool realtime = false;
  /// Called once per plan, for a progress line (default: none).
  std::function<void(const FlightProgress&)> progress;
};

/// FlightOptions' table (c3to/option_table.hpp): each option's name, member, unit, default,
/// range and doc, written once. Its ranges are the one validation of FlightOptions
/// (check_flight_options), and a bench file's `flight:` block (c3to/bench.hpp) is read through
/// it. The names are the members' but for prior_survey_m (prior_survey_spacing_m):
///   step_s, replanning_period_s, max_time_s, nominal_speed, goal_tolerance_m, lidar_rate_hz,
///   braking_deceleration, detour_to_via, detour_to_via_when_stuck, teacher_guard,
///   nearer_goal_attempts, global_replan_when_stuck, replan_when_invalidated, v_max, a_max,
///   stall_time_s, stall_progress_m, prior_survey_m, global_planning_margin_m, warm_start.
/// Not in it: the LiDARs and their mount (LidarOptions, checked by the sensor), braking_jerk
/// (infinity is a value: no jerk limit; check_flight_options checks it > 0), seed, realtime and
/// progress (any value goes).
/// A bench file's `flight:` block takes max_time_s, replanning_period_s, step_s, lidar_rate_hz,
/// prior_survey_m, nearer_goal_attempts, detour_to_via_when_stuck, global_replan_when_stuck,
/// replan_when_invalidated and teacher_guard; the bench sets nominal_speed, v_max, a_max (`dynamic_limits`), the LiDAR and
/// the seed itself.
const OptionTable<FlightOptions>& flight_option_table();

/// Throws c3to::Error "<origin>: '<name>' must be <what the table accepts>, got <value>" for
/// the first option out of its range, then for the checks between options: replanning_period_s
/// >= step_s and lidar_rate_hz <= 1 / step_s (plans and scans happen on whole steps, at most one
/// per step), and braking_jerk > 0. fly() calls it with origin "flight options".
void check_flight_options(const FlightOptions& options, const std::string& origin);

enum class FlightStatus {
  kReachedGoal,       ///< within goal_tolerance_m of the last waypoint, no collision (success)
  kCollision,         ///< the ground-truth clearance fell below the robot radius
  kTimeLimit,         ///< max_time_s passed
  kNoProgress,        ///< the path length left stalled while the vehicle hovered (FlightOptions::stall_time_s)
  kOscillation,       ///< the path length left stalled while the vehicle kept moving
  kStartInCollision,  ///< the start's ground-truth clearance is below the robot radius
  kDynamicLimits,     ///< reached the goal, but flown samples broke v_max or a_max (no success)
  kNoGlobalPath,      ///< a goal-only scenario: the global planner found no path on the prior map
};

/// "reached_goal", "collision", "time_limit", "no_progress", "oscillation", "start_in_collision",
/// "dynamic_limits_exceeded", "no_global_path".
const char* to_string(FlightStatus status);

/// The vehicle at one follower step.
struct FlightSample {
  double t = 0.0;
  VehicleState state;
  double clearance_m = 0.0;  ///< ground truth
  bool braking = false;
  PointStatus field_status = PointStatus::kObserved;  ///< the planning field's status here
};

/// One plan of the flight.
struct FlightPlan {
  double t = 0.0;                 ///< simulated time of the plan
  PlanResult result;
  std::vector<TrajectorySample> samples;  ///< of the planned trajectory (the fallback on failure)
  /// Simulated time since the newest scan the planning snapshot reflects (since take-off before
  /// the first; 0 for a static field). In lock-step below the scan period; in real time it
  /// grows with the mapping thread's lag.
  double snapshot_age_s = 0.0;
  std::uint64_t field_revision = 0;
  double velocity_jump = 0.0;     ///< |v(0) of this plan - the vehicle's v| (successful plans)
  double acceleration_jump = 0.0; ///< the same for the acceleration
  /// The jumps relative to max(|v|, 1e-3) and max(|a|, 1e-3) of the vehicle.
  double velocity_jump_relative = 0.0, acceleration_jump_relative = 0.0;
  Aabb window;                    ///< the local window, world frame
  bool braking = false;           ///< the plan failed and the vehicle brakes
  /// Plans made towards nearer local goals after this step's first failed
  /// (FlightOptions::nearer_goal_attempts); `result` is the one that succeeded, or the first.
  int nearer_goal_attempts = 0;
  bool global_replan = false;     ///< the global path was planned again for a vehicle stuck at rest
  /// Made before its period: the newest scan showed the plan flown unsafe
  /// (FlightOptions::replan_when_invalidated).
  bool brought_forward = false;
  bool stuck = false;             ///< planned for a vehicle stuck at rest (via points allowed)
  /// Trajectories of this step whose verdict the guard field changed (flight::GuardCounts).
  int guard_vetoes = 0, guard_passes = 0;
  /// Ground truth along the planned trajectory: the smallest clearance and its figures.
  double ground_truth_min_clearance_m = std::numeric_limits<double>::quiet_NaN();
  /// The planning field against the ground truth at the same samples: the largest
  /// |field distance - true distance| and the largest overestimate (field - truth, > 0 means the
  /// field reads obstacles farther than they are: the unsafe direction).
  double field_error_max_m = std::numeric_limits<double>::quiet_NaN();
  double field_overestimate_max_m = std::numeric_limits<double>::quiet_NaN();
};

/// Median, 95th percentile and maximum of a series (0 when empty).
struct SeriesStats {
  double median = 0.0, p95 = 0.0, max = 0.0, mean = 0.0;
  int count = 0;
  static SeriesStats of(std::vector<double> values);
};

struct FlightResult {
  bool success = false;            ///< status kReachedGoal: no collision, no dynamic-limit violation
  FlightStatus status = FlightStatus::kTimeLimit;
  std::string message;
  std::string scenario, pipeline;
  std::uint64_t seed = 0;
  double robot_radius_m = 0.0;

  int collisions = 0;              ///< follower steps with clearance below the robot radius
  double time_s = 0.0;             ///< simulated flight time
  double distance_m = 0.0;         ///< flown path length
  int plans = 0, plans_failed = 0;
  int brakes = 0;                  ///< braking manoeuvres begun (a failed plan, or a plan that ran
                                   ///< out before the next one)
  int stuck_plans = 0;             ///< plans made with detour_to_via for a vehicle stuck at rest
                                   ///< (FlightOptions::detour_to_via_when_stuck)
  int nearer_goal_plans = 0;       ///< plans flown towards a nearer local goal (nearer_goal_attempts)
  int stuck_global_replans = 0;    ///< global paths planned again for a vehicle stuck at rest
  int plans_brought_forward = 0;   ///< plans made before their period: a scan showed the plan
                                   ///< flown unsafe (FlightOptions::replan_when_invalidated)
  int teacher_vetoes = 0;          ///< trajectories the teacher refused where the network read them clear
  int teacher_passes = 0;          ///< trajectories the teacher passed where the network read them too close
                                   ///< (both: FlightOptions::teacher_guard)
  double min_clearance_m = 0.0, mean_clearance_m = 0.0;  ///< ground truth over the flown samples
  SeriesStats loop_time_ms;        ///< Planner::plan wall time per plan
  SeriesStats map_update_ms;       ///< MapUpdater::integrate per scan
  /// FieldSource::memory_bytes at the end of the flight: the map (or network) and its distance
  /// field as built from the flight's scans; 0 for a field that reports none.
  double field_memory_bytes = 0.0;
  SeriesStats training_ms;         ///< wait_until_current per scan (the neural field's training)
  SeriesStats snapshot_age_s;      ///< per plan (FlightPlan::snapshot_age_s)
  /// FieldSource::set_region_of_interest per call (before each scan and each plan): ~0 unless
  /// the field moves a rolling box (octomap_field's rolling_margin), then the box's rebuild.
  SeriesStats region_update_ms;
  int scans_dropped = 0;           ///< real time: scans the busy mapping thread never started
  int scans = 0;                   ///< in flight (the prior survey's scans not counted)
  int survey_scans = 0;            ///< scans of the prior map before take-off
  double survey_wall_s = 0.0;      ///< wall time of the survey (mapping and training included)
  double max_velocity = 0.0, max_acceleration = 0.0;  ///< over the flown samples
  double v_max = 0.0, a_max = 0.0;                     ///< the limits checked
  int dynamic_limit_violations = 0;                    ///< flown samples above v_max or a_max
  /// Largest |v| / |a| jump between the vehicle and a new plan's start, absolute and relative
  /// to max(|v|, 1e-3) (continuity: 0 up to rounding).
  double max_velocity_jump = 0.0, max_acceleration_jump = 0.0;
  double max_velocity_jump_relative = 0.0, max_acceleration_jump_relative = 0.0;
  double unknown_share = 0.0;      ///< flown samples in the planning field's unknown/outside space
  /// The largest FlightPlan::field_overestimate_max_m over the plans (the planning field reading
  /// more clearance than the ground truth has along a planned trajectory).
  double field_overestimate_max_m = 0.0;
  /// Wall-clock seconds inside fly(): building the field, the prior survey and the closed loop
  /// (a lock-step flight on an exact field takes milliseconds for seconds of flight).
  double wall_time_s = 0.0;
  /// Wall-clock seconds of the whole command when its caller measures it (`c3to fly`: from its
  /// start, the plugins' loading and the pipeline's parsing included, up to writing the
  /// outputs); 0 when not measured (written to flight.json and the report only when > 0).
  double command_wall_time_s = 0.0;
  /// A goal-only scenario: global plans made (the first on the prior map, then one each time
  /// the map showed the rest of the path blocked), those that found no path, and the last path
  /// (for a scenario with its own path: 0, 0 and that path).
  int global_plans = 0, global_plan_failures = 0;
  GlobalPath global_path;
  std::string global_plan_message;  ///< the global planner's answer to the last global plan

  std::vector<FlightSample> samples;
  std::vector<FlightPlan> plan_log;

  /// A multi-line human summary.
  std::string summary() const;
};

/// The v_max / a_max of the pipeline's `dynamic_limits` term (the last one configured) into
/// v_max / a_max; false, leaving them as they are, when the pipeline has none. A flight, the ROS
/// planner node and `c3to replay` bound their plans' time scale and braking with these (else
/// with FlightOptions' v_max / a_max).
bool pipeline_dynamic_limits(const PipelineConfig& config, double& v_max, double& a_max);

/// Flies `scenario` with `config` (whose classes `registry` holds), wired to the scenario by
/// for_scenario() (its ground truth, the vehicle's radius, ${scenario}). Throws c3to::Error for bad
/// options, a component that cannot be created, a start or goal the robot cannot occupy, or a
/// given global path whose nearest point to the start lies outside the local window around it
/// (the vehicle joins its path inside that window); everything that happens in flight is a
/// status.
/// Library: c3to::flight_sim (with survey_prior_map; the rest of this header is c3to::flight).
FlightResult fly(const PipelineConfig& config, const PluginRegistry& registry, const Scenario& scenario,
                 const FlightOptions& options = {});

/// The global path of a goal-only scenario as fly() plans its first one: the pipeline's
/// global_planner on the scenario's prior map (Scenario::prior_map()),
/// over the box around start and goal grown by `margin_m`, resampled to waypoints at most
/// 0.5 m apart. `c3to plan` plans a goal-only scenario's local trajectory along it. Throws
/// c3to::Error naming the pipeline when it has no global_planner, or the planner's message when
/// it finds no path.
GlobalPath plan_on_prior_map(const PipelineConfig& config, const PluginRegistry& registry, const Scenario& scenario,
                             double margin_m = FlightOptions{}.global_planning_margin_m);

/// The prior survey of fly() (FlightOptions::prior_survey_spacing_m), on its own: scans of what
/// the scenario's prior map knows (Scenario::prior_map(): its ground-truth file and its mapped
/// primitives) with `lidar` mounted at `mount` on the waypoints, one every `spacing_m`
/// metres of path (the first and the last included), each integrated and waited for. Returns the
/// number of scans. `c3to survey` saves the field it builds, so that a field can start from the
/// prior map outside a flight (a ROS mapping node, `c3to replay`). Throws c3to::Error for
/// spacing_m <= 0 or no waypoints.
int survey_prior_map(MapUpdater& updater, const Scenario& scenario, const std::vector<Vec3>& waypoints,
                     double spacing_m, const LidarOptions& lidar, const Pose& mount = Pose());

/// Writes a flight's files into `directory` (created when missing):
///   flight.json   every figure of FlightResult (no per-sample arrays) plus `extra`'s keys
///   flight.csv    t,x,y,z,vx,vy,vz,ax,ay,az,clearance,braking,field_status per follower step
///   plans.jsonl   one JSON object per plan: status, message, start state, coefficients,
///                 duration, samples [t,x,y,z], local goal, stages, loop time, field queries,
///                 planning-field and ground-truth clearance, snapshot age, v/a jumps, window
///   world.json    the ground truth's primitives (for plots)
///   report.md     the summary as Markdown
/// `extra` is a JSON object text (e.g. provenance: revision, CPU) merged into flight.json; empty
/// for none. Throws c3to::Error naming the file it cannot write.
void write_flight_outputs(const FlightResult& flight, const Scenario& scenario, const std::string& directory,
                          const std::string& extra = "");

}  // namespace c3to
