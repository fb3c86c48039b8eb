// c3to_replay (also `c3to replay`): a recorded flight through a pipeline, offline and in
// lock-step. The rosbag's clouds, odometry, acceleration and global path are read in their
// recorded order: every cloud is integrated into the pipeline's field and waited for
// (MapUpdater::wait_until_current), and every replanning period of the recording's time the
// planner plans from the recorded state, warm-started from its previous plan. The flown
// samples are the recording's odometry (a replay cannot fly its own plans). The outputs are
// those of `c3to fly` (write_flight_outputs): flight.json, flight.csv, plans.jsonl, world.json,
// report.md; with --scenario the clearances are the scenario's ground truth, without it the
// planning field's distance. A separate program so that the c3to tool does not link rosbag.

#include "ros_convert.hpp"
#include "c3to/timing.hpp"

#include "c3to/builtin.hpp"
#include "c3to/error.hpp"
#include "c3to/flight.hpp"
#include "c3to/flight_loop.hpp"
#include "c3to/flight_mapper.hpp"
#include "c3to/flight_record.hpp"
#include "c3to/pipeline.hpp"
#include "c3to/plugin_registry.hpp"
#include "c3to/scenario.hpp"
#include "c3to/version.hpp"
#include "c3to/world.hpp"

#include <CLI/CLI.hpp>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>

namespace c3to::ros1 {
namespace {

struct ReplayOptions {
  std::string bag, pipeline, scenario, out = "out/replay", frame = "map";
  std::string cloud = "/cloud", odometry = "/odom", acceleration = "/acceleration", path = "/global_path";
  double replan = 0.5, speed = 1.0, goal_tolerance = 0.3;
  std::vector<std::string> plugin_paths;
};

using Clock = std::chrono::steady_clock;

// The replay's loop: the recording's states and clouds in, plans (and what the recording flew)
// recorded. A replay cannot fly its own plans: the loop plans from each recorded state.
class Replay {
 public:
  Replay(const ReplayOptions& o, const PipelineConfig& config, const PluginRegistry& registry, const Scenario& scenario,
         bool ground_truth, FlightResult& r)
      : o_(o),
        truth_(ground_truth ? scenario.truth() : nullptr),
        source_(create_field(config, registry)),
        options_(options_for(o)),
        loop_(config, registry, scenario.path, options_),
        mapper_(source_->map_updater(), false),
        record_(init(r, config, ground_truth ? scenario.robot_radius : config.robot_radius, loop_.limits())),
        field_(source_->snapshot()) {}

  void path(const GlobalPath& path) {
    loop_.set_path(path, record_.result().samples.empty() ? path.waypoints.front()
                                                          : record_.result().samples.back().state.position);
  }
  void cloud(SensorScan scan, const ros::Time& stamp) { mapper_.submit(std::move(scan), stamp.toSec()); }

  /// The recorded state at `stamp`: a plan at each replanning period of the recording's time.
  void state(const VehicleState& state, const ros::Time& stamp) {
    if (begin_.isZero()) begin_ = stamp;
    const double t = (stamp - begin_).toSec();
    // The scenario's path, until the bag gives one. A new snapshot that shows the plan flown
    // unsafe brings the next plan forward (FlightOptions::replan_when_invalidated).
    const bool due = t + 1e-9 >= next_plan_;
    const FieldPtr newest = due ? nullptr : source_->snapshot();
    const bool brought_forward = newest && loop_.plan_invalidated(*newest, t);
    if (!loop_.path().waypoints.empty() && (due || brought_forward)) {
      if (due) next_plan_ += o_.replan * std::max(1.0, std::floor((t - next_plan_) / o_.replan) + 1.0);
      field_ = source_->snapshot();
      const double scan_t = mapper_.reflected_time();
      const double age = std::isfinite(scan_t) ? stamp.toSec() - scan_t : 0.0;
      FlightPlan plan = loop_.replan(state, t, field_, nullptr, age);
      plan.brought_forward = brought_forward;
      record_.add_plan(std::move(plan), truth_.get(), field_.get());
    }
    FlightResult& r = record_.result();
    const FlightSample sample = flight::observe(t, state, truth_.get(), field_.get());
    if (!r.samples.empty()) r.distance_m += (sample.state.position - r.samples.back().state.position).norm();
    if (sample.clearance_m < r.robot_radius_m && ++r.collisions == 1) {
      char text[200];
      std::snprintf(text, sizeof(text), "clearance %.3f m < robot radius %.3f m at t = %.2f s", sample.clearance_m,
                    r.robot_radius_m, sample.t);
      r.message = text;
    }
    record_.add(sample);
    loop_.track(state.position, t, r.distance_m);  // the projection the next plan aims from
  }

  /// The recording's verdict: a collision, at the goal, or short of it.
  void finish(Clock::time_point wall_begin) {
    FlightResult& r = record_.result();
    if (r.samples.empty()) throw Error(o_.bag + ": no usable odometry on " + o_.odometry + " in frame '" + o_.frame + "'");
    if (loop_.path().waypoints.empty()) throw Error(o_.bag + ": no usable global path on " + o_.path + " in frame '" + o_.frame + "'");
    mapper_.finish(record_);
    const double to_goal = (r.samples.back().state.position - loop_.path().waypoints.back()).norm();
    if (r.collisions > 0) {
      r.status = FlightStatus::kCollision;
    } else if (to_goal <= o_.goal_tolerance) {
      r.status = FlightStatus::kReachedGoal;
      r.message = "the recording reached the goal";
    } else {
      r.status = FlightStatus::kTimeLimit;
      r.message = "the recording ended " + std::to_string(to_goal) + " m from the goal";
    }
    r.success = r.status == FlightStatus::kReachedGoal;
    r.brakes = loop_.brakes();
    record_.finish(wall_begin);
  }

 private:
  // The plans' time scale is bounded as in c3to fly: on what is flown before the next plan.
  static FlightOptions options_for(const ReplayOptions& o) {
    FlightOptions options;
    options.nominal_speed = o.speed;
    options.replanning_period_s = o.replan;
    options.goal_tolerance_m = o.goal_tolerance;
    return options;
  }
  static FlightResult& init(FlightResult& r, const PipelineConfig& config, double robot_radius,
                            const flight::LoopLimits& limits) {
    r.pipeline = config.source;
    r.robot_radius_m = robot_radius;
    r.v_max = limits.v_max;
    r.a_max = limits.a_max;
    return r;
  }

  const ReplayOptions& o_;
  const GroundTruthPtr truth_;
  const std::shared_ptr<FieldSource> source_;
  const FlightOptions options_;
  flight::LocalLoop loop_;
  flight::Mapper mapper_;
  flight::FlightRecord record_;
  FieldPtr field_;
  ros::Time begin_;
  double next_plan_ = 0.0;
};

FlightResult replay(const ReplayOptions& o, const PipelineConfig& config, const PluginRegistry& registry,
                    Scenario& scenario, bool ground_truth) {
  rosbag::Bag bag;
  try {
    bag.open(o.bag, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw Error(o.bag + ": cannot read the rosbag: " + e.what());
  }
  rosbag::View view(bag, rosbag::TopicQuery({o.cloud, o.odometry, o.acceleration, o.path}));
  if (view.size() == 0) {
    throw Error(o.bag + ": no messages on the topics " + o.cloud + ", " + o.odometry + ", " + o.acceleration + ", " +
                o.path + " (--cloud-topic, --odom-topic, --accel-topic, --path-topic)");
  }
  const auto wall_begin = Clock::now();
  FlightResult r;
  Replay replay(o, config, registry, scenario, ground_truth, r);
  StateInput input(o.frame);
  DropLog drops;
  for (const rosbag::MessageInstance& m : view) {
    std::string error;
    if (m.getTopic() == o.path) {
      const auto msg = m.instantiate<nav_msgs::Path>();
      GlobalPath read;
      if (!msg || !read_path(*msg, o.frame, read, error)) {
        drops.drop("global path", msg ? error : "not a nav_msgs/Path");
        continue;
      }
      replay.path(read);
      if (!ground_truth) {
        scenario.path = read;
        scenario.start = read.waypoints.front();
      }
    } else if (m.getTopic() == o.acceleration) {
      const auto msg = m.instantiate<geometry_msgs::AccelStamped>();
      if (!msg || !input.add_acceleration(*msg, error)) drops.drop("acceleration", msg ? error : "not an AccelStamped");
    } else if (m.getTopic() == o.cloud) {
      const auto msg = m.instantiate<sensor_msgs::PointCloud2>();
      SensorScan scan;
      std::size_t non_finite = 0;
      if (!msg || !input.cloud(*msg, scan.cloud, scan.sensor, non_finite, error)) {
        drops.drop("cloud", msg ? error : "not a sensor_msgs/PointCloud2");
        continue;
      }
      replay.cloud(std::move(scan), msg->header.stamp);
    } else if (m.getTopic() == o.odometry) {
      const auto msg = m.instantiate<nav_msgs::Odometry>();
      if (!msg || !input.add_odometry(*msg, error)) {
        drops.drop("odometry", msg ? error : "not a nav_msgs/Odometry");
        continue;
      }
      VehicleState state;
      ros::Time stamp;
      input.state(state, stamp);
      replay.state(state, stamp);
    }
  }
  for (const auto& [what, count] : drops.counts()) {
    std::cerr << "replay: " << count << " " << what << " message(s) dropped (see the warnings above)\n";
  }
  replay.finish(wall_begin);
  return r;
}

int run(const ReplayOptions& o) {
  const std::filesystem::path out = std::filesystem::absolute(o.out);
  std::filesystem::create_directories(out);
  PluginRegistry registry;
  open_plugins(registry, o.plugin_paths);
  PipelineConfig config = load_pipeline(o.pipeline, registry);
  const bool ground_truth = !o.scenario.empty();
  Scenario scenario;
  if (ground_truth) {
    scenario = load_scenario(o.scenario);
    config = for_scenario(config, scenario);
  } else {
    scenario.name = std::filesystem::path(o.bag).stem().string();
    scenario.source = o.bag;
  }
  FlightResult flight = replay(o, config, registry, scenario, ground_truth);
  flight.scenario = scenario.name;
  const std::string extra = "{\"c3to_version\": \"" + std::string(kVersion) + "\", \"mode\": \"replay\", \"ground_truth\": " +
                            (ground_truth ? "true" : "false") + "}";
  write_flight_outputs(flight, scenario, out.string(), extra);
  std::cout << "Replay of " << o.bag << "\nPipeline " << config.source << "\n\n" << flight.summary()
            << "\nReport: " << (out / "report.md").string() << "\n";
  return flight.success ? 0 : 1;
}

}  // namespace
}  // namespace c3to::ros1

int main(int argc, char** argv) {
  c3to::ros1::ReplayOptions o;
  CLI::App app{"c3to replay: a rosbag's clouds, odometry and path through a pipeline, in lock-step; writes the "
               "outputs of c3to fly (flight.json, flight.csv, plans.jsonl, report.md)"};
  app.add_option("bag", o.bag, "the rosbag")->required()->check(CLI::ExistingFile);
  app.add_option("--pipeline", o.pipeline, "pipeline YAML")->required()->check(CLI::ExistingFile);
  app.add_option("--scenario", o.scenario, "scenario YAML: its ground truth for the clearances and for a field that serves it (and ${scenario})")
      ->check(CLI::ExistingFile);
  app.add_option("--out", o.out, "output directory")->capture_default_str();
  app.add_option("--frame", o.frame, "the world frame of the messages")->capture_default_str();
  app.add_option("--cloud-topic", o.cloud, "sensor_msgs/PointCloud2")->capture_default_str();
  app.add_option("--odom-topic", o.odometry, "nav_msgs/Odometry")->capture_default_str();
  app.add_option("--accel-topic", o.acceleration, "geometry_msgs/AccelStamped (optional)")->capture_default_str();
  app.add_option("--path-topic", o.path, "nav_msgs/Path, the global path")->capture_default_str();
  app.add_option("--replan-period", o.replan, "seconds of recording time between plans")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--speed", o.speed, "nominal speed in m/s")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--goal-tolerance", o.goal_tolerance, "metres from the last waypoint that count as the goal")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--plugin-path", o.plugin_paths, "extra plugin directory, searched first (repeatable)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  // rosbag's log macros need a time source; no ROS master is involved.
  ros::Time::init();
  try {
    return c3to::ros1::run(o);
  } catch (const c3to::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return 3;
  }
}
