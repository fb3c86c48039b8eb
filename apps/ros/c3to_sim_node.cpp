// c3to_sim_node: a simulated vehicle for a ROS graph, from a scenario file. In real time it
// publishes the global path, odometry and acceleration at the follower rate, and LiDAR clouds of
// the scenario's ground truth (c3to::Lidar, the flight's default sensor) at ~lidar_rate_hz; it
// follows the newest trajectory it receives exactly in time. It measures what a closed loop
// must show against the ground truth: when trajectories arrive, their continuity at each switch,
// their clearance and the vehicle's, and writes a JSON summary (~summary) and, with ~bag, a
// rosbag of everything it published and received (the input of `c3to replay`).
//
// ~mode: malformed publishes one of each kind of bad message a node must drop (a cloud without
// z, an empty cloud, NaN points, a frame mismatch, a path in another frame, odometry out of
// order), then good ones, and records whether the planner still plans. docs/ros.md.

#include "ros_convert.hpp"

#include "c3to/error.hpp"
#include "c3to/flight.hpp"
#include "c3to/scenario.hpp"
#include "c3to/sensor_sim.hpp"

#include <rosbag/bag.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>

namespace c3to::ros1 {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

class SimNode {
 public:
  SimNode(ros::NodeHandle& node, ros::NodeHandle& priv, Scenario scenario)
      : topics_(NodeTopics::from_params(priv)), scenario_(std::move(scenario)), truth_(scenario_.truth()) {
    summary_file_ = param(priv, "summary", std::string("c3to_sim_summary.json"));
    bag_file_ = param(priv, "bag", std::string());
    max_time_ = param(priv, "max_time_s", 60.0);
    step_ = param(priv, "step_s", 0.02);
    lidar_period_ = 1.0 / param(priv, "lidar_rate_hz", 10.0);
    subscribers_ = static_cast<int>(param(priv, "wait_for_subscribers", 1.0));
    LidarOptions lidar = default_flight_lidar();
    lidar.seed = static_cast<std::uint64_t>(param(priv, "seed", 1.0));
    lidar_ = std::make_unique<Lidar>(lidar);
    cloud_pub_ = node.advertise<sensor_msgs::PointCloud2>(topics_.cloud, 2);
    odom_pub_ = node.advertise<nav_msgs::Odometry>(topics_.odometry, 50);
    accel_pub_ = node.advertise<geometry_msgs::AccelStamped>(topics_.acceleration, 50);
    path_pub_ = node.advertise<nav_msgs::Path>(topics_.path, 1, /*latch=*/true);
    trajectory_sub_ = node.subscribe(topics_.trajectory, 10, &SimNode::on_trajectory, this);
    diagnostics_sub_ = node.subscribe("/diagnostics", 50, &SimNode::on_diagnostics, this);
    if (!bag_file_.empty()) bag_.open(bag_file_, rosbag::bagmode::Write);
    state_.position = scenario_.start;
    state_.velocity = scenario_.start_velocity;
  }

  /// Waits until `wait_for_subscribers` nodes listen to the clouds (or 30 s).
  bool wait_for_graph() {
    const ros::WallTime limit = ros::WallTime::now() + ros::WallDuration(30.0);
    while (ros::ok() && static_cast<int>(cloud_pub_.getNumSubscribers()) < subscribers_) {
      if (ros::WallTime::now() > limit) return false;
      ros::spinOnce();
      ros::WallDuration(0.05).sleep();
    }
    ros::WallDuration(0.5).sleep();  // the other topics' connections come up meanwhile
    return ros::ok();
  }

  void fly() {
    const ros::Time begin = ros::Time::now();
    publish(path_pub_, topics_.path, make_path(scenario_.path.waypoints, topics_.frame, begin));
    const Vec3 goal = scenario_.path.waypoints.back();
    ros::WallTime next_step = ros::WallTime::now();
    double next_scan = 0.0;
    while (ros::ok()) {
      ros::spinOnce();
      const ros::Time now = ros::Time::now();
      const double t = (now - begin).toSec();
      if (trajectory_) state_ = trajectory_->at((now - trajectory_->stamp).toSec());
      const double clearance = truth_->distance(state_.position);
      min_vehicle_clearance_ = std::min(min_vehicle_clearance_, clearance);
      if (clearance < scenario_.robot_radius) ++collisions_;
      publish(odom_pub_, topics_.odometry, make_odometry(state_, topics_.frame, "base_link", now));
      publish(accel_pub_, topics_.acceleration, make_acceleration(state_.acceleration, topics_.frame, now));
      if (t >= next_scan) {
        Pose body;
        body.position = state_.position;
        const SensorScan scan = lidar_->capture(*truth_, lidar_->sensor_pose(body));
        publish(cloud_pub_, topics_.cloud, make_cloud(scan.cloud.points, topics_.frame, now));
        next_scan += lidar_period_;
      }
      if ((state_.position - goal).norm() <= 0.3) {
        reached_goal_ = true;
        break;
      }
      if (t > max_time_) break;
      time_s_ = t;
      next_step += ros::WallDuration(step_);
      ros::WallTime::sleepUntil(next_step);
    }
    time_s_ = (ros::Time::now() - begin).toSec();
    first_trajectory_s_ = first_trajectory_.isZero() ? -1.0 : (first_trajectory_ - begin).toSec();
  }

  void malformed() {
    const ros::Time now = ros::Time::now();
    // Odometry first, so that the clouds below fail for their own fault, not for a missing pose.
    VehicleState at_start;
    at_start.position = scenario_.start;
    publish(odom_pub_, topics_.odometry, make_odometry(at_start, topics_.frame, "base_link", now));
    ros::WallDuration(0.2).sleep();
    // One at a time, so that no subscriber queue drops one of them.
    auto paced = [this](ros::Publisher& publisher, const std::string& topic, const auto& msg) {
      publish(publisher, topic, msg);
      ros::WallDuration(0.1).sleep();
    };
    for (int repeat = 0; repeat < 2; ++repeat) {  // twice: each problem must be logged once
      const ros::Time stamp = ros::Time::now();
      sensor_msgs::PointCloud2 no_z = make_cloud({scenario_.start + Vec3(2, 0, 0)}, topics_.frame, now);
      no_z.fields.pop_back();
      paced(cloud_pub_, topics_.cloud, no_z);
      paced(cloud_pub_, topics_.cloud, make_cloud({}, topics_.frame, now));
      const double nan = std::numeric_limits<double>::quiet_NaN();
      paced(cloud_pub_, topics_.cloud, make_cloud({Vec3(nan, 0, 0), Vec3(0, nan, 1)}, topics_.frame, now));
      paced(cloud_pub_, topics_.cloud, make_cloud({scenario_.start + Vec3(2, 0, 0)}, "elsewhere", now));
      paced(path_pub_, topics_.path, make_path(scenario_.path.waypoints, "elsewhere", stamp));
      nav_msgs::Path mixed = make_path(scenario_.path.waypoints, topics_.frame, stamp);
      mixed.poses.back().header.frame_id = "elsewhere";
      paced(path_pub_, topics_.path, mixed);
      paced(odom_pub_, topics_.odometry,
              make_odometry(at_start, topics_.frame, "base_link", now - ros::Duration(1.0)));  // out of order
      VehicleState bad = at_start;
      bad.velocity.x() = nan;
      paced(odom_pub_, topics_.odometry, make_odometry(bad, topics_.frame, "base_link", stamp));
    }
    // Then good messages: the planner must still plan.
    fly();
  }

  void write_summary(const std::string& mode) {
    nlohmann::json j;
    j["mode"] = mode;
    j["scenario"] = scenario_.name;
    j["robot_radius_m"] = scenario_.robot_radius;
    j["time_s"] = time_s_;
    j["reached_goal"] = reached_goal_;
    j["trajectories"] = trajectories_;
    j["trajectories_rejected"] = rejected_;
    j["first_trajectory_s"] = first_trajectory_s_;
    j["max_trajectory_gap_s"] = max_gap_s_;
    j["max_position_jump_m"] = max_jump_[0];
    j["max_velocity_jump"] = max_jump_[1];
    j["max_acceleration_jump"] = max_jump_[2];
    j["min_trajectory_clearance_m"] = std::isfinite(min_trajectory_clearance_) ? min_trajectory_clearance_ : -1.0;
    j["min_first_second_clearance_m"] =
        std::isfinite(min_first_second_clearance_) ? min_first_second_clearance_ : -1.0;
    j["min_vehicle_clearance_m"] = min_vehicle_clearance_;
    j["collision_steps"] = collisions_;
    j["planner"] = planner_diagnostics_;
    j["bag"] = bag_file_;
    std::ofstream out(summary_file_);
    out << j.dump(2) << "\n";
    if (!out) ROS_ERROR("c3to sim: cannot write %s", summary_file_.c_str());
  }

  void close() {
    if (bag_.isOpen()) bag_.close();
  }

 private:
  template <class Message>
  void publish(ros::Publisher& publisher, const std::string& topic, const Message& msg) {
    publisher.publish(msg);
    record(topic, msg);
  }
  template <class Message>
  void record(const std::string& topic, const Message& msg) {
    if (bag_.isOpen()) bag_.write(ros::names::resolve(topic), ros::Time::now(), msg);
  }

  void on_trajectory(const trajectory_msgs::MultiDOFJointTrajectory::ConstPtr& msg) {
    record(topics_.trajectory, *msg);
    SampledTrajectory next;
    std::string error;
    if (!read_trajectory(*msg, topics_.frame, next, error)) {
      ++rejected_;
      ROS_WARN("c3to sim: trajectory rejected: %s", error.c_str());
      return;
    }
    const ros::Time now = ros::Time::now();
    ++trajectories_;
    if (first_trajectory_.isZero()) first_trajectory_ = now;
    if (!last_trajectory_.isZero()) max_gap_s_ = std::max(max_gap_s_, (now - last_trajectory_).toSec());
    last_trajectory_ = now;
    // Continuity at the switch: where the vehicle is now against where the new one puts it.
    if (trajectory_) {
      const VehicleState before = trajectory_->at((now - trajectory_->stamp).toSec());
      const VehicleState after = next.at((now - next.stamp).toSec());
      max_jump_[0] = std::max(max_jump_[0], (after.position - before.position).norm());
      max_jump_[1] = std::max(max_jump_[1], (after.velocity - before.velocity).norm());
      max_jump_[2] = std::max(max_jump_[2], (after.acceleration - before.acceleration).norm());
    }
    // The whole trajectory may cross an obstacle the map has not seen yet (it is replanned long
    // before); the part flown before the next plan (its first second) must never.
    for (std::size_t i = 0; i < next.states.size(); ++i) {
      const double clearance = truth_->distance(next.states[i].position);
      min_trajectory_clearance_ = std::min(min_trajectory_clearance_, clearance);
      if (next.t[i] <= 1.0) min_first_second_clearance_ = std::min(min_first_second_clearance_, clearance);
    }
    trajectory_ = std::move(next);
  }

  void on_diagnostics(const diagnostic_msgs::DiagnosticArray::ConstPtr& msg) {
    record("/diagnostics", *msg);
    for (const auto& status : msg->status) {
      if (status.name != "c3to planner") continue;
      for (const auto& kv : status.values) planner_diagnostics_[kv.key] = kv.value;
    }
  }

  NodeTopics topics_;
  Scenario scenario_;
  GroundTruthPtr truth_;  // the scenario's whole ground truth: what the LiDAR sees and clearances are measured on
  std::string summary_file_, bag_file_;
  double max_time_ = 60.0, step_ = 0.02, lidar_period_ = 0.1;
  int subscribers_ = 1;
  std::unique_ptr<Lidar> lidar_;
  rosbag::Bag bag_;
  VehicleState state_;
  std::optional<SampledTrajectory> trajectory_;
  ros::Time first_trajectory_, last_trajectory_;
  double first_trajectory_s_ = -1.0, max_gap_s_ = 0.0, time_s_ = 0.0;
  double max_jump_[3] = {0.0, 0.0, 0.0};
  double min_trajectory_clearance_ = kInf, min_first_second_clearance_ = kInf, min_vehicle_clearance_ = kInf;
  long trajectories_ = 0, rejected_ = 0, collisions_ = 0;
  bool reached_goal_ = false;
  nlohmann::json planner_diagnostics_ = nlohmann::json::object();
  ros::Publisher cloud_pub_, odom_pub_, accel_pub_, path_pub_;
  ros::Subscriber trajectory_sub_, diagnostics_sub_;
};

}  // namespace
}  // namespace c3to::ros1

int main(int argc, char** argv) {
  ros::init(argc, argv, "c3to_sim");
  ros::NodeHandle node, priv("~");
  return c3to::ros1::run_node("c3to sim", [&] {
    const std::string scenario_file = c3to::ros1::required_param(priv, "scenario");
    if (scenario_file.empty()) return 2;
    const std::string mode = c3to::ros1::param(priv, "mode", std::string("fly"));
    if (mode != "fly" && mode != "malformed") {
      ROS_FATAL("c3to sim: parameter ~mode is '%s', expected 'fly' or 'malformed'", mode.c_str());
      return 2;
    }
    c3to::ros1::SimNode sim(node, priv, c3to::load_scenario(scenario_file));
    if (!sim.wait_for_graph()) {
      ROS_FATAL("c3to sim: nobody subscribed to the clouds within 30 s");
      return 1;
    }
    if (mode == "fly") sim.fly(); else sim.malformed();
    sim.close();
    sim.write_summary(mode);
    return 0;
  });
}
