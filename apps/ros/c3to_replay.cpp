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
  const GroundTruthPtr truth = ground_truth ? scenario.truth() : nullptr;
  const std::shared_ptr<FieldSource> source = create_field(config, registry);
  MapUpdater* updater = source->map_updater();
  FlightResult r;
  r.pipeline = config.source;
  r.robot_radius_m = ground_truth ? scenario.robot_radius : config.robot_radius;
  const FlightOptions flight_defaults;
  r.v_max = flight_defaults.v_max;
  r.a_max = flight_defaults.a_max;
  pipeline_dynamic_limits(config, r.v_max, r.a_max);
  // The plans' time scale is bounded as in c3to fly: on what is flown before the next plan.
  PlannerOptions planner_options;
  planner_options.nominal_speed = o.speed;
  planner_options.v_max = r.v_max;
  planner_options.a_max = r.a_max;
  planner_options.limits_horizon_s = 2.0 * o.replan;
  Planner planner(config, registry, planner_options);
  StateInput input(o.frame);
  DropLog drops;
  GlobalPath path = scenario.path;
  bool have_path = !path.waypoints.empty();  // the scenario's, until the bag gives one
  flight::FlightRecord record(r);
  ros::Time begin, last_scan;
  double next_plan = 0.0;
  PlanResult previous;  // the last successful plan, for the warm start (a copy: plan_log grows)
  bool have_previous = false;
  double previous_t = 0.0;
  FieldPtr field = source->snapshot();

  for (const rosbag::MessageInstance& m : view) {
    std::string error;
    if (m.getTopic() == o.path) {
      const auto msg = m.instantiate<nav_msgs::Path>();
      GlobalPath read;
      if (!msg || !read_path(*msg, o.frame, read, error)) {
        drops.drop("global path", msg ? error : "not a nav_msgs/Path");
        continue;
      }
      path = read;
      have_path = true;
      if (!ground_truth) {
        scenario.path = read;
        scenario.start = read.waypoints.front();
      }
    } else if (m.getTopic() == o.acceleration) {
      const auto msg = m.instantiate<geometry_msgs::AccelStamped>();
      if (!msg || !input.add_acceleration(*msg, error)) drops.drop("acceleration", msg ? error : "not an AccelStamped");
    } else if (m.getTopic() == o.cloud) {
      const auto msg = m.instantiate<sensor_msgs::PointCloud2>();
      PointCloud cloud;
      Pose sensor;
      std::size_t non_finite = 0;
      if (!msg || !input.cloud(*msg, cloud, sensor, non_finite, error)) {
        drops.drop("cloud", msg ? error : "not a sensor_msgs/PointCloud2");
        continue;
      }
      if (!updater) continue;
      const auto t0 = Clock::now();
      updater->integrate(cloud, sensor);
      record.map_update_ms.push_back(ms_since(t0));
      const auto t1 = Clock::now();
      updater->wait_until_current();
      record.training_ms.push_back(ms_since(t1));
      last_scan = msg->header.stamp;
      ++r.scans;
    } else if (m.getTopic() == o.odometry) {
      const auto msg = m.instantiate<nav_msgs::Odometry>();
      if (!msg || !input.add_odometry(*msg, error)) {
        drops.drop("odometry", msg ? error : "not a nav_msgs/Odometry");
        continue;
      }
      FlightSample sample;
      ros::Time stamp;
      input.state(sample.state, stamp);
      if (begin.isZero()) begin = stamp;
      sample.t = (stamp - begin).toSec();
      // Plan at the replanning period of the recording's time.
      if (have_path && sample.t + 1e-9 >= next_plan) {
        next_plan += o.replan * std::max(1.0, std::floor((sample.t - next_plan) / o.replan) + 1.0);
        field = source->snapshot();
        FlightPlan plan;
        plan.t = sample.t;
        plan.window = Aabb::from_centre(sample.state.position, config.local_window_size);
        plan.snapshot_age_s = last_scan.isZero() ? 0.0 : (stamp - last_scan).toSec();
        if (field) {
          plan.field_revision = field->revision();
          plan.result = planner.plan(sample.state, path, *field, WarmStart{have_previous ? &previous : nullptr, sample.t - previous_t});
        } else {
          plan.result.message = "the field has no snapshot yet";
        }
        const PlanResult& pr = plan.result;
        ++r.plans;
        record.loop_ms.push_back(pr.loop_time_ms);
        record.snapshot_age_s.push_back(plan.snapshot_age_s);
        if (!pr.success) {
          ++r.plans_failed;
          plan.braking = true;
        }
        if (pr.duration_s > 0.0 || pr.success) {
          plan.samples = pr.sample(41);
          double worst = std::numeric_limits<double>::infinity();
          for (const TrajectorySample& s : plan.samples) {
            worst = std::min(worst, ground_truth ? truth->distance(s.position)
                                                 : field->distance(s.position));
          }
          plan.ground_truth_min_clearance_m = worst;
        }
        if (pr.success && pr.status == PlanStatus::kOk && pr.duration_s > 0.0) {
          previous = pr;
          have_previous = true;
          previous_t = sample.t;
        }
        r.plan_log.push_back(std::move(plan));
      }
      if (field) {
        FieldSamples at;
        field->evaluate(Points(sample.state.position), at, false);
        sample.field_status = at.status[0];
        sample.clearance_m = ground_truth ? truth->distance(sample.state.position) : at.distance[0];
      } else {
        sample.field_status = PointStatus::kUnknown;
        sample.clearance_m = ground_truth ? truth->distance(sample.state.position) : 0.0;
      }
      if (!r.samples.empty()) r.distance_m += (sample.state.position - r.samples.back().state.position).norm();
      if (sample.clearance_m < r.robot_radius_m && ++r.collisions == 1) {
        char text[200];
        std::snprintf(text, sizeof(text), "clearance %.3f m < robot radius %.3f m at t = %.2f s", sample.clearance_m,
                      r.robot_radius_m, sample.t);
        r.message = text;
      }
      record.add(sample);
    }
  }
  for (const auto& [what, count] : drops.counts()) {
    std::cerr << "replay: " << count << " " << what << " message(s) dropped (see the warnings above)\n";
  }
  if (r.samples.empty()) throw Error(o.bag + ": no usable odometry on " + o.odometry + " in frame '" + o.frame + "'");
  if (!have_path) throw Error(o.bag + ": no usable global path on " + o.path + " in frame '" + o.frame + "'");
  const double to_goal = (r.samples.back().state.position - path.waypoints.back()).norm();
  if (r.collisions > 0) {
    r.status = FlightStatus::kCollision;
  } else if (to_goal <= o.goal_tolerance) {
    r.status = FlightStatus::kReachedGoal;
    r.message = "the recording reached the goal";
  } else {
    r.status = FlightStatus::kTimeLimit;
    r.message = "the recording ended " + std::to_string(to_goal) + " m from the goal";
  }
  r.success = r.status == FlightStatus::kReachedGoal;
  record.finish(wall_begin);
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
