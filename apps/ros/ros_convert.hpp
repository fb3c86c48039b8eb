#pragma once
// Conversions between ROS 1 messages and c3to types, with the checks every node applies to what
// it receives. A check that fails returns false and says why in `error` (the node logs it,
// throttled, and drops the message); nothing here throws for a bad message.

#include "c3to/distance_field.hpp"
#include "c3to/field_changes.hpp"
#include "c3to/flight_motion.hpp"
#include "c3to/mapping_thread.hpp"
#include "c3to/pipeline.hpp"
#include "c3to/plugin_registry.hpp"
#include "c3to/planner.hpp"
#include "c3to/types.hpp"

#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/AccelStamped.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Empty.h>
#include <std_msgs/UInt8MultiArray.h>
#include <trajectory_msgs/MultiDOFJointTrajectory.h>
#include <visualization_msgs/MarkerArray.h>

#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace c3to::ros1 {

/// The topics, frame and rates every node shares; read from the node's private parameters
/// (`~name`), each with the default below. docs/ros.md lists them.
struct NodeTopics {
  std::string frame = "map";                ///< ~frame_id: the world frame of clouds, odometry, paths
  std::string cloud = "cloud";              ///< ~cloud_topic: sensor_msgs/PointCloud2
  std::string odometry = "odom";            ///< ~odom_topic: nav_msgs/Odometry (the vehicle's pose and velocity)
  std::string acceleration = "acceleration";///< ~accel_topic: geometry_msgs/AccelStamped (optional)
  std::string path = "global_path";         ///< ~path_topic: nav_msgs/Path, the global path
  std::string field_updated = "field_updated";  ///< ~field_updated_topic: diagnostic_msgs/DiagnosticArray
  std::string field_changes = "field_changes";  ///< ~field_changes_topic: std_msgs/UInt8MultiArray
  std::string field_resync = "field_changes_resync";  ///< ~field_resync_topic: std_msgs/Empty, a full export asked for
  std::string trajectory = "trajectory";    ///< ~trajectory_topic: trajectory_msgs/MultiDOFJointTrajectory
  static NodeTopics from_params(const ros::NodeHandle& private_node);
};

/// Reads `name` from the private node handle; `fallback` when it is not set.
std::string param(const ros::NodeHandle& node, const std::string& name, const std::string& fallback);
double param(const ros::NodeHandle& node, const std::string& name, double fallback);
/// A required string parameter: empty (and an error logged) when it is missing.
std::string required_param(const ros::NodeHandle& node, const std::string& name);

/// A node's main body: its exit status, or 2 after logging a c3to::Error as fatal, 3 after any
/// other exception (an internal error). `name` prefixes the log line ("c3to planner").
int run_node(const char* name, const std::function<int()>& body);
/// Loads ~pipeline into `config`, its classes found on ~plugin_paths and the default search path
/// (open_plugins). False, with an error logged, when ~pipeline is not set; throws c3to::Error
/// for a bad pipeline.
bool load_node_pipeline(const ros::NodeHandle& private_node, PluginRegistry& registry, PipelineConfig& config);
/// The field parameter that names a file the field starts from (~snapshot_param; default `model`
/// for siren_field, else `map_file`): the planner gives it each snapshot to load, and a mapping
/// node whose pipeline sets it (a prior map from `c3to survey`) publishes that map at once.
std::string snapshot_param(const ros::NodeHandle& private_node, const std::string& field_class);
/// Unregisters from the master and leaves with status 0 without running destructors: SIGINT must
/// stop a node within a second, and freeing a large map (or waiting out a snapshot load, which
/// cannot be interrupted) takes longer on a loaded machine.
[[noreturn]] void leave_now();

/// Counts dropped messages per kind of message and logs each kind of problem once (the reason
/// without its digits: a later stamp is the same problem), then at most once every 10 s.
class DropLog {
 public:
  /// Logs "<what> dropped: <why>" (throttled per `what`) and counts it.
  void drop(const std::string& what, const std::string& why);
  const std::map<std::string, long>& counts() const { return counts_; }
  long total() const;

 private:
  std::map<std::string, long> counts_;
  std::map<std::string, ros::WallTime> logged_;
};

/// The x/y/z of a PointCloud2 (FLOAT32 or FLOAT64 fields, any point step and order, either
/// endianness of this machine only). Fails for a missing x, y or z field, a field of another
/// type, an empty cloud, or a data size that does not match width x height x point_step.
/// Non-finite points are skipped and counted in `non_finite` (a cloud of only such points fails).
bool read_cloud(const sensor_msgs::PointCloud2& msg, std::vector<Vec3>& points, std::size_t& non_finite,
                std::string& error);
/// A dense cloud with FLOAT64 x, y, z (the simulated LiDAR's points, without rounding).
sensor_msgs::PointCloud2 make_cloud(const std::vector<Vec3>& points, const std::string& frame, const ros::Time& stamp);

/// A pose and a velocity in the world frame from an Odometry message. Fails when its frame is
/// not `frame`, a value is not finite or the quaternion is not unit (|q| off by more than 1e-3).
/// The twist is in child_frame_id, as ROS specifies: it is rotated into the world frame.
bool read_odometry(const nav_msgs::Odometry& msg, const std::string& frame, Pose& pose, Vec3& velocity,
                   std::string& error);
nav_msgs::Odometry make_odometry(const VehicleState& state, const std::string& frame, const std::string& child_frame,
                                 const ros::Time& stamp);
geometry_msgs::AccelStamped make_acceleration(const Vec3& acceleration, const std::string& frame,
                                              const ros::Time& stamp);

/// The waypoints of a Path. Fails when the path's frame (or a pose's own non-empty frame) is not
/// `frame`, when it is empty, or when a position is not finite.
bool read_path(const nav_msgs::Path& msg, const std::string& frame, GlobalPath& path, std::string& error);
nav_msgs::Path make_path(const std::vector<Vec3>& waypoints, const std::string& frame, const ros::Time& stamp);

/// The vehicle's state as the nodes see it: the newest odometry (in order) plus the newest
/// acceleration, and the clouds put into the world frame with the sensor pose of the odometry
/// nearest their stamp.
class StateInput {
 public:
  explicit StateInput(std::string frame) : frame_(std::move(frame)) {}
  /// Fails for a bad message (read_odometry) or one not newer than the last accepted.
  bool add_odometry(const nav_msgs::Odometry& msg, std::string& error);
  /// Fails for a frame other than the world frame or a non-finite value.
  bool add_acceleration(const geometry_msgs::AccelStamped& msg, std::string& error);
  /// The cloud in the world frame and the sensor pose. The cloud's frame is the world frame or
  /// the odometry's child frame (points relative to the body); the sensor is at the body pose of
  /// the odometry nearest the cloud's stamp (within `max_pose_age_s`, default 0.2 s).
  bool cloud(const sensor_msgs::PointCloud2& msg, PointCloud& world_cloud, Pose& sensor, std::size_t& non_finite,
             std::string& error) const;
  /// The newest state: position and velocity of the newest odometry, the acceleration of the
  /// newest AccelStamped not older than 0.2 s before it (else zero). False before any odometry.
  bool state(VehicleState& state, ros::Time& stamp) const;
  double max_pose_age_s = 0.2;

 private:
  struct Stamped {
    ros::Time stamp;
    Pose pose;
    Vec3 velocity;
  };
  std::string frame_, child_frame_;
  std::deque<Stamped> odometry_;  // the last few seconds, oldest first
  Vec3 acceleration_ = Vec3::Zero();
  ros::Time acceleration_stamp_;
};

/// Clouds wait until the odometry that arrived with them has been read (the callbacks of one spin
/// come in arrival order across topics): push() from the cloud callback, read_all() after each
/// spin. The newest two wait; a node that falls behind maps the newest.
class CloudQueue {
 public:
  void push(const sensor_msgs::PointCloud2::ConstPtr& msg) {
    clouds_.push_back(msg);
    if (clouds_.size() > 2) clouds_.pop_front();
  }
  /// Each waiting cloud in order, put into the world frame by `input` and handed to
  /// submit(stamp, cloud, sensor); a cloud that cannot be read, and the non-finite points of one
  /// that can (they are dropped from it), are reported to `drops`.
  void read_all(const StateInput& input, DropLog& drops,
                const std::function<void(const ros::Time&, PointCloud&&, const Pose&)>& submit) {
    for (; !clouds_.empty(); clouds_.pop_front()) {
      const sensor_msgs::PointCloud2& msg = *clouds_.front();
      PointCloud cloud;
      Pose sensor;
      std::size_t non_finite = 0;
      std::string error;
      if (!input.cloud(msg, cloud, sensor, non_finite, error)) {
        drops.drop("cloud", error);
        continue;
      }
      if (non_finite > 0) drops.drop("non-finite cloud points", std::to_string(non_finite) + " NaN or infinite points");
      submit(msg.header.stamp, std::move(cloud), sensor);
    }
  }

 private:
  std::deque<sensor_msgs::PointCloud2::ConstPtr> clouds_;
};

/// The mapping thread of a node (flight::MappingThread): the newest two clouds wait (as
/// CloudQueue's), each is integrated until the field reflects it, a failed update is logged
/// (throttled) and mapping goes on (the field keeps its last good snapshot; a SIREN whose round
/// failed marks it stale), no per-scan times are kept, and `every_period` (if any) is called on
/// that thread every `period_s` seconds (MappingThreadOptions). A node's main thread only spins
/// and so answers SIGINT at once; it calls detach() before it leaves.
std::unique_ptr<flight::MappingThread> start_node_mapping(
    MapUpdater& updater, double period_s = 0.0,
    std::function<void(long integrated, double newest_stamp_s)> every_period = {});
/// A cloud in the world frame and its sensor pose as a scan for the mapping thread (a ROS cloud
/// says nothing of the rays that returned nothing: no free rays).
SensorScan node_scan(PointCloud&& cloud, const Pose& sensor);
/// The stamp (seconds) of the newest cloud `mapping` reflects; 0 before the first (a ROS time
/// cannot be negative).
double reflected_stamp(const flight::MappingThread& mapping);

/// A trajectory message of `motion` sampled every `dt` seconds from 0 to `until` (both
/// included): transforms, velocities and accelerations, time_from_start from `stamp`.
trajectory_msgs::MultiDOFJointTrajectory make_trajectory(const flight::Motion& motion, double until, double dt,
                                                         const std::string& frame, const ros::Time& stamp);
/// The same positions as a Path (for RViz and tools that read paths).
nav_msgs::Path trajectory_path(const trajectory_msgs::MultiDOFJointTrajectory& trajectory);

/// A received trajectory, for a follower: state at a time since its stamp, linear in time between
/// its points (held at the last point beyond its end).
struct SampledTrajectory {
  ros::Time stamp;
  std::vector<double> t;
  std::vector<VehicleState> states;
  bool empty() const { return t.empty(); }
  VehicleState at(double seconds) const;
};
/// Fails for a frame other than `frame`, no points, non-increasing times or non-finite values.
bool read_trajectory(const trajectory_msgs::MultiDOFJointTrajectory& msg, const std::string& frame,
                     SampledTrajectory& out, std::string& error);

/// The "field updated" message: one DiagnosticStatus named "c3to field snapshot" whose values
/// are file, revision and field (the class), stamped with the snapshot's time.
diagnostic_msgs::DiagnosticArray make_field_updated(const std::string& file, std::uint64_t revision,
                                                    const std::string& field_class, const ros::Time& stamp);
bool read_field_updated(const diagnostic_msgs::DiagnosticArray& msg, std::string& file, std::uint64_t& revision,
                        std::string& error);

/// The "field changes" message: a UInt8MultiArray whose data are the bytes of
/// FieldSource::export_changes (their envelope names the class, base and new revision) and
/// whose layout has five dimensions, each carrying a number in its size (the message type has no
/// header of its own): {"field_changes": the byte count (stride: the same)}, {"stamp_sec"},
/// {"stamp_nsec"}: the stamp of the newest scan the field reflects (0 for a prior map that
/// reflects none), {"base_revision"}, {"revision"}. No bytes (base == revision): the field is
/// unchanged at that revision and reflects the scans up to the stamp.
std_msgs::UInt8MultiArray make_field_changes(FieldChanges&& changes, const ros::Time& stamp);
/// Fails for another layout, a byte count that does not match it, bytes whose envelope does not
/// read (c3to::read_change_header) or names other revisions than the layout. `header` gets the
/// envelope's header (no bytes: an empty class and base == revision from the layout); the
/// payload is checked by the field that applies it.
bool read_field_changes(const std_msgs::UInt8MultiArray& msg, ChangeHeader& header, ros::Time& stamp,
                        std::string& error);

}  // namespace c3to::ros1
