// c3to_planner_node: the local planner on a ROS 1 graph. It plans at ~rate_hz from the newest
// odometry (position, velocity; acceleration from ~accel_topic) along the newest global path,
// and publishes each plan as a MultiDOFJointTrajectory that starts at the odometry's stamp. It
// runs `c3to fly`'s loop core (flight::LocalLoop): the same replanning rules (nearer local goals,
// ~nearer_goal_attempts; via points for a vehicle stuck at rest, ~detour_to_via_when_stuck; a new
// global path for a stuck vehicle when the pipeline has a global_planner,
// ~global_replan_when_stuck), the same warm start, progress and stall rule along the path, and
// the same braking along the rest of the last safe trajectory after a failed plan. The field is
// the pipeline's own, fed by the clouds (~field: in_process), or a copy of a c3to_mapping_node's
// field kept up to date by the changes it publishes (~field: changes), or the snapshots a
// mapping node writes, reloaded on each "field updated" message (~field: snapshots).
// docs/ros.md.

#include "field_change_applier.hpp"
#include "ros_convert.hpp"

#include "c3to/builtin.hpp"
#include "c3to/error.hpp"
#include "c3to/flight.hpp"
#include "c3to/flight_loop.hpp"
#include "c3to/pipeline.hpp"
#include "c3to/planner.hpp"
#include "c3to/plugin_registry.hpp"

#include <std_msgs/ColorRGBA.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

namespace c3to::ros1 {
namespace {

std_msgs::ColorRGBA colour(double r, double g, double b, double a = 1.0) {
  std_msgs::ColorRGBA c;
  c.r = static_cast<float>(r);
  c.g = static_cast<float>(g);
  c.b = static_cast<float>(b);
  c.a = static_cast<float>(a);
  return c;
}

geometry_msgs::Point point(const Vec3& v) {
  geometry_msgs::Point p;
  p.x = v.x();
  p.y = v.y();
  p.z = v.z();
  return p;
}

// Loads field snapshots on its own thread, so that planning goes on (on the previous snapshot)
// while a file is read and its field built. Only the newest requested revision is loaded.
class SnapshotLoader {
 public:
  using Create = std::function<std::shared_ptr<FieldSource>(const std::string& file)>;
  explicit SnapshotLoader(Create create) : create_(std::move(create)), thread_([this] { loop(); }) {}
  ~SnapshotLoader() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  /// Asks for `file` (ignored unless newer than what is loaded or asked for).
  void request(const std::string& file, std::uint64_t revision, double stamp_s) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (revision <= std::max(requested_revision_, loaded_revision_)) return;
      requested_ = file;
      requested_revision_ = revision;
      requested_stamp_ = stamp_s;
    }
    wake_.notify_all();
  }
  /// The newest loaded source (null before the first), how many loads succeeded, the last error.
  std::shared_ptr<FieldSource> current() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return loaded_;
  }
  long loads() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return loads_;
  }
  std::uint64_t loaded_revision() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return loaded_revision_;
  }
  /// The stamp (seconds) of the newest scan the loaded snapshot reflects; 0 for none.
  double loaded_stamp() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return loaded_stamp_;
  }

  std::string take_error() {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::exchange(error_, std::string());
  }

 private:
  void loop() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      wake_.wait(lock, [this] { return stop_ || !requested_.empty(); });
      if (stop_) return;
      const std::string file = std::exchange(requested_, std::string());
      const std::uint64_t revision = requested_revision_;
      const double stamp_s = requested_stamp_;
      lock.unlock();
      std::shared_ptr<FieldSource> source;
      std::string error;
      const auto begin = std::chrono::steady_clock::now();
      try {
        source = create_(file);
      } catch (const std::exception& e) {
        error = std::string("cannot load ") + file + ": " + e.what();
      }
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
      lock.lock();
      if (source) {
        loaded_ = std::move(source);
        loaded_revision_ = revision;
        loaded_stamp_ = stamp_s;
        ++loads_;
        ROS_INFO("c3to planner: loaded field snapshot %s (revision %llu) in %.0f ms", file.c_str(),
                 static_cast<unsigned long long>(revision), ms);
      } else {
        error_ = error;
      }
    }
  }

  Create create_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::string requested_, error_;
  std::uint64_t requested_revision_ = 0, loaded_revision_ = 0;
  double requested_stamp_ = 0.0, loaded_stamp_ = 0.0;
  std::shared_ptr<FieldSource> loaded_;
  long loads_ = 0;
  bool stop_ = false;
  std::thread thread_;  // last: starts after the members it uses
};

/// An integer parameter in [0, most] (ROS parameters read as doubles here).
int count_param(const ros::NodeHandle& node, const std::string& name, int fallback, int most) {
  const double value = param(node, name, static_cast<double>(fallback));
  if (!(value >= 0.0 && value <= most) || value != std::floor(value)) {
    throw Error("parameter ~" + name + " must be an integer from 0 to " + std::to_string(most));
  }
  return static_cast<int>(value);
}

class PlannerNode {
 public:
  PlannerNode(ros::NodeHandle& node, ros::NodeHandle& priv, PipelineConfig config, PluginRegistry& registry)
      : topics_(NodeTopics::from_params(priv)),
        config_(std::move(config)),
        registry_(registry),
        input_(topics_.frame) {
    FlightOptions flight;
    flight.braking_jerk = param(priv, "braking_jerk", flight.braking_jerk);
    flight.nearer_goal_attempts = count_param(priv, "nearer_goal_attempts", flight.nearer_goal_attempts, 8);
    flight.detour_to_via_when_stuck = count_param(priv, "detour_to_via_when_stuck", flight.detour_to_via_when_stuck, 1000);
    flight.global_replan_when_stuck = count_param(priv, "global_replan_when_stuck", flight.global_replan_when_stuck, 1000);
    priv.param("replan_when_invalidated", flight.replan_when_invalidated, flight.replan_when_invalidated);
    if (!(flight.braking_jerk > 0.0)) throw Error("parameter ~braking_jerk must be > 0 m/s^3");
    period_ = 1.0 / std::max(1e-3, param(priv, "rate_hz", 2.0));
    // As in c3to fly: the plans' time scale keeps the pipeline's dynamic_limits (else 2 m/s and
    // 3 m/s^2) on what is flown before the next plan, and braking decelerates at that a_max.
    flight.replanning_period_s = period_;
    flight.nominal_speed = param(priv, "nominal_speed", 1.0);
    if (!(flight.nominal_speed > 0.0)) throw Error("parameter ~nominal_speed must be > 0 m/s");
    loop_ = std::make_unique<flight::LocalLoop>(config_, registry_, GlobalPath(), flight);
    sample_dt_ = std::max(1e-3, param(priv, "sample_dt", 0.05));
    tracking_tolerance_ = std::max(0.0, param(priv, "tracking_tolerance_m", 0.2));
    max_snapshot_age_ = param(priv, "max_snapshot_age_s", 3.0);
    if (!(max_snapshot_age_ > 0.0)) throw Error("parameter ~max_snapshot_age_s must be > 0 s (.inf: no limit)");
    const std::string mode = param(priv, "field", std::string("in_process"));
    if (mode != "in_process" && mode != "changes" && mode != "snapshots") {
      throw Error("parameter ~field is '" + mode + "', expected 'in_process', 'changes' or 'snapshots'");
    }
    snapshot_param_ = snapshot_param(priv, config_.field.plugin);
    if (mode == "in_process") {
      FieldAndTeacher built = create_field_and_teacher(config_, registry_);
      source_ = built.field;
      // As in c3to fly: the teacher (the voxel ESDF a SIREN learns from) validates every
      // trajectory where it observed (FlightOptions::teacher_guard).
      bool guard = flight.teacher_guard;
      priv.param("teacher_guard", guard, guard);
      if (guard) teacher_ = built.teacher;
      if (MapUpdater* updater = source_->map_updater()) worker_ = start_node_mapping(*updater);
      cloud_sub_ = node.subscribe(topics_.cloud, 2, &CloudQueue::push, &clouds_);
    } else if (mode == "changes") {
      // One source from the pipeline (its prior map too, so that its resolution is the mapping
      // node's), without the teacher: the mapping node's changes replace and update its map.
      PipelineConfig config = config_;
      config.field_teacher.reset();
      source_ = create_field(config, registry_);
      resync_pub_ = node.advertise<std_msgs::Empty>(topics_.field_resync, 1);
      applier_ = std::make_unique<FieldChangeApplier>(source_, [this] { resync_pub_.publish(std_msgs::Empty()); });
      changes_sub_ = node.subscribe(topics_.field_changes, 10, &PlannerNode::on_field_changes, this);
    } else {
      loader_ = std::make_unique<SnapshotLoader>([this](const std::string& file) {
        PipelineConfig config = config_;
        config.field_teacher.reset();  // a loaded snapshot is not trained further here
        config.field.params.set(snapshot_param_, file);
        return create_field(config, registry_);
      });
      updated_sub_ = node.subscribe(topics_.field_updated, 10, &PlannerNode::on_field_updated, this);
    }
    odom_sub_ = node.subscribe(topics_.odometry, 50, &PlannerNode::on_odometry, this);
    accel_sub_ = node.subscribe(topics_.acceleration, 50, &PlannerNode::on_acceleration, this);
    path_sub_ = node.subscribe(topics_.path, 2, &PlannerNode::on_path, this);
    trajectory_pub_ = node.advertise<trajectory_msgs::MultiDOFJointTrajectory>(topics_.trajectory, 10);
    trajectory_path_pub_ = node.advertise<nav_msgs::Path>(topics_.trajectory + "_path", 10);
    markers_pub_ = node.advertise<visualization_msgs::MarkerArray>("markers", 10);
    diagnostics_pub_ = node.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10);
    ROS_INFO("c3to planner: pipeline %s, field %s (%s), planning at %.2f Hz in frame '%s'", config_.source.c_str(),
             config_.field.plugin.c_str(), mode.c_str(), 1.0 / period_, topics_.frame.c_str());
  }

  /// Spins and plans on this thread; the map (in process) integrates on the worker's.
  void run() {
    ros::WallTime next = ros::WallTime::now();
    while (ros::ok()) {
      ros::spinOnce();
      integrate_clouds();
      // At the period, and at once when a new snapshot shows the plan flown unsafe.
      const bool due = ros::WallTime::now() >= next;
      if (due || newest_snapshot_invalidates()) {
        plan();
        if (due) next += ros::WallDuration(period_);
        if (ros::WallTime::now() > next) next = ros::WallTime::now();  // a slow plan: no burst
      }
      ros::WallDuration(0.002).sleep();
    }
    if (worker_) worker_->detach();  // main() leaves without waiting for a map operation
  }

 private:
  void integrate_clouds() {
    clouds_.read_all(input_, drops_, [this](const ros::Time& stamp, PointCloud&& cloud, const Pose& sensor) {
      if (worker_) worker_->submit(node_scan(std::move(cloud), sensor), stamp.toSec());
    });
  }
  void on_odometry(const nav_msgs::Odometry::ConstPtr& msg) {
    std::string error;
    if (!input_.add_odometry(*msg, error)) drops_.drop("odometry", error);
  }
  void on_acceleration(const geometry_msgs::AccelStamped::ConstPtr& msg) {
    std::string error;
    if (!input_.add_acceleration(*msg, error)) drops_.drop("acceleration", error);
  }
  void on_path(const nav_msgs::Path::ConstPtr& msg) {
    std::string error;
    GlobalPath path;
    if (!read_path(*msg, topics_.frame, path, error)) return drops_.drop("global path", error);
    // A path published again unchanged keeps the vehicle's progress along it (and its stall count).
    if (path.waypoints == loop_->path().waypoints) return;
    VehicleState state;
    ros::Time stamp;
    loop_->set_path(path, input_.state(state, stamp) ? state.position : path.waypoints.front());
  }
  void on_field_updated(const diagnostic_msgs::DiagnosticArray::ConstPtr& msg) {
    std::string file, error;
    std::uint64_t revision = 0;
    if (!read_field_updated(*msg, file, revision, error)) return drops_.drop("field updated", error);
    loader_->request(file, revision, msg->header.stamp.toSec());
  }

  /// Whether the newest snapshot shows the plan flown unsafe (LocalLoop::plan_invalidated, which
  /// checks each snapshot once; FlightOptions::replan_when_invalidated), as c3to fly and c3to
  /// replay ask at every new map.
  bool newest_snapshot_invalidates() {
    VehicleState state;
    ros::Time stamp;
    if (!input_.state(state, stamp)) return false;
    const std::shared_ptr<FieldSource> source = loader_ ? loader_->current() : source_;
    const FieldPtr field = source ? source->snapshot() : nullptr;
    return field && loop_->plan_invalidated(*field, stamp.toSec());
  }

  void on_field_changes(const std_msgs::UInt8MultiArray::ConstPtr& msg) {
    ChangeHeader header;
    ros::Time stamp;
    std::string error;
    if (!read_field_changes(*msg, header, stamp, error)) return drops_.drop("field changes", error);
    applier_->push(msg, header, stamp);
  }

  void plan() {
    VehicleState state;
    ros::Time stamp;
    if (!input_.state(state, stamp) || loop_->path().waypoints.empty()) return;
    if (loader_) {
      source_ = loader_->current();
      if (const std::string error = loader_->take_error(); !error.empty()) drops_.drop("field updated", error);
    }
    if (applier_) {
      if (const std::string error = applier_->take_error(); !error.empty()) drops_.drop("field changes", error);
      // Before the first change its own source holds no scan of the mapping node's.
      if (applier_->counters().applied == 0) {
        ROS_INFO_THROTTLE(5.0, "c3to planner: waiting for the mapping node's field (a full export on %s)",
                          topics_.field_changes.c_str());
        return;
      }
    }
    // As c3to fly does: a field whose distances cover a box (a rolling EDT) serves the local
    // window round the vehicle, not the whole map it loaded.
    if (source_ && state.position.allFinite()) {
      const Aabb region = Aabb::from_centre(state.position, config_.local_window_size);
      // A copy of the mapping node's field moves its box on the applier's thread, between two
      // changes: planning does not wait behind a change being applied.
      if (applier_) {
        applier_->set_region_of_interest(region);
      } else {
        source_->set_region_of_interest(region);
      }
    }
    const FieldPtr field = source_ ? source_->snapshot() : nullptr;
    if (!field) {
      ROS_INFO_THROTTLE(5.0, "c3to planner: waiting for the first field snapshot");
      return;
    }
    const double t = stamp.toSec();
    if (const flight::Motion* motion = loop_->motion()) {
      // While the vehicle tracks the trajectory it was sent (a plan or a braking manoeuvre), the
      // next one starts from that trajectory's state at the odometry's stamp, so consecutive
      // trajectories join in position, velocity and acceleration whatever the latency of the
      // odometry and of the acceleration topic; a vehicle that has left it is replanned from its
      // odometry.
      const VehicleState expected = motion->at(t - loop_->motion_begin());
      if ((expected.position - state.position).norm() <= tracking_tolerance_) state = expected;
    }
    if (flown_from_) flown_m_ += (state.position - *flown_from_).norm();
    flown_from_ = state.position;
    if (const auto stall = loop_->track(state.position, t, flown_m_)) {
      ROS_WARN_THROTTLE(5.0, "c3to planner: %s", stall->message.c_str());
    }
    const int brakes = loop_->brakes();
    // A map that lags the sensor may lack what the vehicle is about to meet.
    const double age = snapshot_age(stamp);
    if (age > max_snapshot_age_) {
      last_status_ = "stale_field";
      if (!loop_->motion()) {
        ROS_INFO_THROTTLE(5.0, "c3to planner: waiting for a field snapshot that reflects a scan of the last %g s",
                          max_snapshot_age_);
      } else {
        ++stale_;
        ROS_WARN_THROTTLE(2.0, "c3to planner: the field snapshot reflects no scan of the last %g s (~max_snapshot_age_s); braking",
                          max_snapshot_age_);
        loop_->brake(state, t);
        if (loop_->brakes() != brakes) publish_braking(PlanResult(), state, *field);
      }
      publish_diagnostics(field->revision());
      return;
    }
    const FlightPlan step = loop_->replan(state, t, field, teacher_ ? teacher_->snapshot() : nullptr, age);
    const PlanResult& result = step.result;
    ++plans_;
    last_status_ = to_string(result.status);
    last_loop_ms_ = result.loop_time_ms;
    if (result.success && result.status == PlanStatus::kOk && result.duration_s > 0.0) {
      publish(result.duration_s, result, state, *field);
    } else if (!result.success) {
      ++failures_;
      ROS_WARN_THROTTLE(2.0, "c3to planner: plan failed (%s): %s; braking", last_status_.c_str(), result.message.c_str());
      if (loop_->brakes() != brakes) publish_braking(result, state, *field);
    }  // else at the local goal: the last plan stands
    publish_diagnostics(field->revision());
  }

  /// Seconds from the newest scan the field reflects to `now` (0 for a field that takes no scans).
  double snapshot_age(const ros::Time& now) const {
    if (loader_) return now.toSec() - loader_->loaded_stamp();
    if (applier_) return now.toSec() - applier_->counters().stamp_s;
    if (worker_) return now.toSec() - reflected_stamp(*worker_);
    return 0.0;
  }

  /// Publishes the braking manoeuvre just begun, up to a second past its stop.
  void publish_braking(const PlanResult& result, const VehicleState& state, const DistanceField& field) {
    const auto* braking = dynamic_cast<const flight::BrakingMotion*>(loop_->motion());
    publish(braking ? braking->stop_time() + 1.0 : 1.0, result, state, field);
  }

  void publish(double until, const PlanResult& result, const VehicleState& state, const DistanceField& field) {
    const auto trajectory = make_trajectory(*loop_->motion(), until, sample_dt_, topics_.frame,
                                            ros::Time(loop_->motion_begin()));
    trajectory_pub_.publish(trajectory);
    trajectory_path_pub_.publish(trajectory_path(trajectory));
    publish_markers(trajectory, result, state, field);
  }

  void publish_markers(const trajectory_msgs::MultiDOFJointTrajectory& trajectory, const PlanResult& result,
                       const VehicleState& state, const DistanceField& field) {
    visualization_msgs::MarkerArray array;
    visualization_msgs::Marker line;
    line.header = trajectory.header;
    line.ns = "trajectory";
    line.type = visualization_msgs::Marker::LINE_STRIP;
    line.pose.orientation.w = 1.0;
    line.scale.x = 0.05;
    line.color = loop_->motion()->braking() ? colour(1, 0.3, 0) : colour(0, 0.6, 1);
    for (const auto& p : trajectory.points) line.points.push_back(point({p.transforms[0].translation.x,
                                                                        p.transforms[0].translation.y,
                                                                        p.transforms[0].translation.z}));
    array.markers.push_back(line);

    visualization_msgs::Marker window = line;
    window.ns = "local_window";
    window.type = visualization_msgs::Marker::CUBE;
    window.points.clear();
    window.pose.position = point(state.position);
    window.scale.x = config_.local_window_size.x();
    window.scale.y = config_.local_window_size.y();
    window.scale.z = config_.local_window_size.z();
    window.color = colour(0.5, 0.5, 0.5, 0.15);
    array.markers.push_back(window);

    visualization_msgs::Marker goal = window;
    goal.ns = "local_goal";
    goal.type = visualization_msgs::Marker::SPHERE;
    goal.pose.position = point(result.goal.goal);
    goal.scale.x = goal.scale.y = goal.scale.z = 0.2;
    goal.color = result.goal.found ? colour(0, 1, 0) : colour(1, 0, 0);
    array.markers.push_back(goal);

    // The clearance-coloured field slice at the vehicle's height over the local window.
    visualization_msgs::Marker slice = window;
    slice.ns = "esdf_slice";
    slice.type = visualization_msgs::Marker::POINTS;
    slice.pose = geometry_msgs::Pose();
    slice.pose.orientation.w = 1.0;
    slice.scale.x = slice.scale.y = 0.08;
    const double spacing = 0.2;
    const int nx = static_cast<int>(config_.local_window_size.x() / spacing);
    const int ny = static_cast<int>(config_.local_window_size.y() / spacing);
    Points grid(3, nx * ny);
    for (int i = 0; i < nx; ++i) {
      for (int j = 0; j < ny; ++j) {
        grid.col(i * ny + j) = state.position + Vec3((i + 0.5) * spacing - 0.5 * config_.local_window_size.x(),
                                                     (j + 0.5) * spacing - 0.5 * config_.local_window_size.y(), 0.0);
      }
    }
    FieldSamples samples;
    field.evaluate(grid, samples, false);
    for (int k = 0; k < grid.cols(); ++k) {
      if (samples.status[k] != PointStatus::kObserved) continue;
      const double c = std::clamp(samples.distance[k] / 2.0, 0.0, 1.0);  // red at 0 m, green from 2 m
      slice.points.push_back(point(grid.col(k)));
      slice.colors.push_back(colour(1.0 - c, c, 0.0));
    }
    array.markers.push_back(slice);
    markers_pub_.publish(array);
  }

  void publish_diagnostics(std::uint64_t revision) {
    diagnostic_msgs::DiagnosticArray msg;
    msg.header.stamp = ros::Time::now();
    diagnostic_msgs::DiagnosticStatus status;
    status.name = "c3to planner";
    status.hardware_id = config_.field.plugin;
    status.level = last_status_ == "ok" || last_status_ == "at_goal" ? diagnostic_msgs::DiagnosticStatus::OK
                                                                     : diagnostic_msgs::DiagnosticStatus::WARN;
    status.message = last_status_;
    auto add = [&](const std::string& key, const std::string& value) {
      diagnostic_msgs::KeyValue kv;
      kv.key = key;
      kv.value = value;
      status.values.push_back(kv);
    };
    add("status", last_status_);
    add("loop_time_ms", std::to_string(last_loop_ms_));
    add("plans", std::to_string(plans_));
    add("plans_failed", std::to_string(failures_));
    add("stale_field", std::to_string(stale_));
    add("field_revision", std::to_string(revision));
    add("snapshot_reloads", std::to_string(loader_ ? loader_->loads() : 0));
    if (loader_) add("snapshot_revision", std::to_string(loader_->loaded_revision()));
    if (applier_) {
      const FieldChangeApplier::Counters c = applier_->counters();
      add("field_changes_applied", std::to_string(c.applied));
      add("field_changes_full", std::to_string(c.full));
      add("field_changes_skipped", std::to_string(c.skipped));
      add("field_changes_revision", std::to_string(c.revision));
    }
    add("dropped_messages", std::to_string(drops_.total()));
    for (const auto& [what, count] : drops_.counts()) add("dropped " + what, std::to_string(count));
    msg.status.push_back(status);
    diagnostics_pub_.publish(msg);
  }

  NodeTopics topics_;
  PipelineConfig config_;
  PluginRegistry& registry_;
  StateInput input_;
  std::unique_ptr<flight::LocalLoop> loop_;
  double period_ = 0.5, sample_dt_ = 0.05;
  std::string snapshot_param_;
  std::shared_ptr<FieldSource> source_;
  std::shared_ptr<FieldSource> teacher_;  // null: no guard (no teacher, or ~teacher_guard false)
  std::unique_ptr<SnapshotLoader> loader_;  // ~field: snapshots
  std::unique_ptr<flight::MappingThread> worker_;  // ~field: in_process, a field that maps
  long plans_ = 0, failures_ = 0;
  double flown_m_ = 0.0;  // along the odometry, for the stall rule
  std::optional<Vec3> flown_from_;
  double tracking_tolerance_ = 0.2;
  double max_snapshot_age_ = 3.0;
  long stale_ = 0;  // plans not made on a stale field (braking instead)
  std::string last_status_ = "none";
  double last_loop_ms_ = 0.0;
  DropLog drops_;
  CloudQueue clouds_;
  ros::Subscriber cloud_sub_, odom_sub_, accel_sub_, path_sub_, updated_sub_, changes_sub_;
  ros::Publisher trajectory_pub_, trajectory_path_pub_, markers_pub_, diagnostics_pub_, resync_pub_;
  std::unique_ptr<FieldChangeApplier> applier_;  // ~field: changes; last: its thread publishes on resync_pub_
};

}  // namespace
}  // namespace c3to::ros1

int main(int argc, char** argv) {
  ros::init(argc, argv, "c3to_planner");
  ros::NodeHandle node, priv("~");
  return c3to::ros1::run_node("c3to planner", [&] {
    c3to::PluginRegistry registry;
    c3to::PipelineConfig config;
    if (!c3to::ros1::load_node_pipeline(priv, registry, config)) return 2;
    // A world file (primitives, mesh or OctoMap) that a field serving the exact world
    // (analytic_field) reads from its CreationContext; ${scenario} names it too.
    const std::string world = c3to::ros1::param(priv, "world", std::string());
    if (!world.empty()) {
      config.ground_truth = c3to::load_ground_truth(world);
      c3to::substitute(config, "scenario", world);
    }
    c3to::ros1::PlannerNode planner(node, priv, std::move(config), registry);
    planner.run();
    c3to::ros1::leave_now();  // it holds nothing to flush
  });
}
