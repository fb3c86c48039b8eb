#include "ros_convert.hpp"

#include "c3to/builtin.hpp"
#include "c3to/error.hpp"

#include <sensor_msgs/point_cloud2_iterator.h>

#include <algorithm>
#include <cmath>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace c3to::ros1 {

namespace {

bool finite(const Vec3& v) { return v.allFinite(); }

Vec3 vec(const geometry_msgs::Point& p) { return {p.x, p.y, p.z}; }
Vec3 vec(const geometry_msgs::Vector3& p) { return {p.x, p.y, p.z}; }
geometry_msgs::Vector3 vector3(const Vec3& v) {
  geometry_msgs::Vector3 m;
  m.x = v.x();
  m.y = v.y();
  m.z = v.z();
  return m;
}

// Reads one coordinate of a FLOAT32 or FLOAT64 field at `offset` bytes into a point.
double read_coordinate(const std::uint8_t* point, const sensor_msgs::PointField& field) {
  if (field.datatype == sensor_msgs::PointField::FLOAT64) {
    double v;
    std::memcpy(&v, point + field.offset, sizeof v);
    return v;
  }
  float v;
  std::memcpy(&v, point + field.offset, sizeof v);
  return v;
}

}  // namespace

std::string param(const ros::NodeHandle& node, const std::string& name, const std::string& fallback) {
  std::string value;
  return node.getParam(name, value) ? value : fallback;
}

double param(const ros::NodeHandle& node, const std::string& name, double fallback) {
  double value;
  if (node.getParam(name, value)) return value;
  int integer;
  return node.getParam(name, integer) ? integer : fallback;
}

std::string required_param(const ros::NodeHandle& node, const std::string& name) {
  std::string value;
  if (!node.getParam(name, value) || value.empty()) {
    ROS_ERROR("parameter ~%s is required (a string), it is not set", name.c_str());
    return "";
  }
  return value;
}

int run_node(const char* name, const std::function<int()>& body) {
  try {
    return body();
  } catch (const Error& e) {
    ROS_FATAL("%s: %s", name, e.what());
    return 2;
  } catch (const std::exception& e) {
    ROS_FATAL("%s: internal error: %s", name, e.what());
    return 3;
  }
}

bool load_node_pipeline(const ros::NodeHandle& private_node, PluginRegistry& registry, PipelineConfig& config) {
  const std::string pipeline = required_param(private_node, "pipeline");
  if (pipeline.empty()) return false;
  std::vector<std::string> plugin_paths;
  private_node.getParam("plugin_paths", plugin_paths);
  open_plugins(registry, plugin_paths);
  config = load_pipeline(pipeline, registry);
  return true;
}

std::string snapshot_param(const ros::NodeHandle& private_node, const std::string& field_class) {
  return param(private_node, "snapshot_param", std::string(field_class == "siren_field" ? "model" : "map_file"));
}

void leave_now() {
  ros::shutdown();
  std::fflush(nullptr);
  std::_Exit(0);
}

NodeTopics NodeTopics::from_params(const ros::NodeHandle& n) {
  NodeTopics t;
  t.frame = param(n, "frame_id", t.frame);
  t.cloud = param(n, "cloud_topic", t.cloud);
  t.odometry = param(n, "odom_topic", t.odometry);
  t.acceleration = param(n, "accel_topic", t.acceleration);
  t.path = param(n, "path_topic", t.path);
  t.field_updated = param(n, "field_updated_topic", t.field_updated);
  t.field_changes = param(n, "field_changes_topic", t.field_changes);
  t.field_resync = param(n, "field_resync_topic", t.field_resync);
  t.trajectory = param(n, "trajectory_topic", t.trajectory);
  return t;
}

void DropLog::drop(const std::string& what, const std::string& why) {
  ++counts_[what];
  // One log line per kind of problem: the reason without its numbers (stamps, counts).
  std::string key = what + ": ";
  for (const char c : why) {
    if (!std::isdigit(static_cast<unsigned char>(c))) key += c;
  }
  const ros::WallTime now = ros::WallTime::now();
  auto it = logged_.find(key);
  if (it == logged_.end() || (now - it->second).toSec() > 10.0) {
    ROS_WARN("%s dropped: %s (%ld so far)", what.c_str(), why.c_str(), counts_[what]);
    logged_[key] = now;
  }
}

long DropLog::total() const {
  long n = 0;
  for (const auto& [what, count] : counts_) n += count;
  return n;
}

bool read_cloud(const sensor_msgs::PointCloud2& msg, std::vector<Vec3>& points, std::size_t& non_finite,
                std::string& error) {
  points.clear();
  non_finite = 0;
  const sensor_msgs::PointField* axes[3] = {nullptr, nullptr, nullptr};
  for (const auto& f : msg.fields) {
    for (int i = 0; i < 3; ++i) {
      if (f.name == std::string(1, static_cast<char>('x' + i))) axes[i] = &f;
    }
  }
  for (int i = 0; i < 3; ++i) {
    const char name = static_cast<char>('x' + i);
    if (!axes[i]) {
      error = std::string("the cloud has no '") + name + "' field (expected FLOAT32 or FLOAT64 x, y, z)";
      return false;
    }
    const auto& f = *axes[i];
    const std::size_t size = f.datatype == sensor_msgs::PointField::FLOAT64 ? 8 : 4;
    if ((f.datatype != sensor_msgs::PointField::FLOAT32 && f.datatype != sensor_msgs::PointField::FLOAT64) ||
        f.count != 1 || f.offset + size > msg.point_step) {
      error = std::string("field '") + name + "' is not one FLOAT32 or FLOAT64 inside point_step";
      return false;
    }
  }
  if (msg.is_bigendian) {
    error = "big-endian clouds are not supported";
    return false;
  }
  const std::size_t count = static_cast<std::size_t>(msg.width) * msg.height;
  if (count == 0) {
    error = "the cloud is empty";
    return false;
  }
  if (msg.row_step < static_cast<std::size_t>(msg.width) * msg.point_step ||
      msg.data.size() < static_cast<std::size_t>(msg.row_step) * msg.height) {
    error = "data holds " + std::to_string(msg.data.size()) + " bytes, expected height x row_step = " +
            std::to_string(static_cast<std::size_t>(msg.row_step) * msg.height) + " (row_step >= width x point_step)";
    return false;
  }
  points.reserve(count);
  for (std::uint32_t row = 0; row < msg.height; ++row) {
    const std::uint8_t* begin = msg.data.data() + static_cast<std::size_t>(row) * msg.row_step;
    for (std::uint32_t col = 0; col < msg.width; ++col) {
      const std::uint8_t* point = begin + static_cast<std::size_t>(col) * msg.point_step;
      const Vec3 p(read_coordinate(point, *axes[0]), read_coordinate(point, *axes[1]), read_coordinate(point, *axes[2]));
      if (finite(p)) {
        points.push_back(p);
      } else {
        ++non_finite;
      }
    }
  }
  if (points.empty()) {
    error = "all " + std::to_string(count) + " points are NaN or infinite";
    return false;
  }
  return true;
}

sensor_msgs::PointCloud2 make_cloud(const std::vector<Vec3>& points, const std::string& frame, const ros::Time& stamp) {
  sensor_msgs::PointCloud2 msg;
  msg.header.frame_id = frame;
  msg.header.stamp = stamp;
  sensor_msgs::PointCloud2Modifier modifier(msg);
  modifier.setPointCloud2Fields(3, "x", 1, sensor_msgs::PointField::FLOAT64, "y", 1, sensor_msgs::PointField::FLOAT64,
                                "z", 1, sensor_msgs::PointField::FLOAT64);
  modifier.resize(points.size());
  msg.height = 1;
  msg.width = static_cast<std::uint32_t>(points.size());
  msg.is_dense = true;
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::memcpy(msg.data.data() + i * msg.point_step, points[i].data(), 3 * sizeof(double));
  }
  return msg;
}

bool read_odometry(const nav_msgs::Odometry& msg, const std::string& frame, Pose& pose, Vec3& velocity,
                   std::string& error) {
  if (msg.header.frame_id != frame) {
    error = "frame '" + msg.header.frame_id + "', expected '" + frame + "'";
    return false;
  }
  const auto& q = msg.pose.pose.orientation;
  const Eigen::Quaterniond orientation(q.w, q.x, q.y, q.z);
  pose.position = vec(msg.pose.pose.position);
  velocity = vec(msg.twist.twist.linear);
  if (!finite(pose.position) || !finite(velocity) || !orientation.coeffs().allFinite()) {
    error = "a position, orientation or velocity value is not finite";
    return false;
  }
  if (std::abs(orientation.norm() - 1.0) > 1e-3) {
    error = "the orientation quaternion has norm " + std::to_string(orientation.norm()) + ", expected 1";
    return false;
  }
  pose.orientation = orientation.normalized();
  velocity = pose.orientation * velocity;  // the twist is in child_frame_id
  return true;
}

nav_msgs::Odometry make_odometry(const VehicleState& state, const std::string& frame, const std::string& child_frame,
                                 const ros::Time& stamp) {
  nav_msgs::Odometry msg;
  msg.header.frame_id = frame;
  msg.header.stamp = stamp;
  msg.child_frame_id = child_frame;
  msg.pose.pose.position.x = state.position.x();
  msg.pose.pose.position.y = state.position.y();
  msg.pose.pose.position.z = state.position.z();
  msg.pose.pose.orientation.w = 1.0;  // the body stays level and looks along +x
  msg.twist.twist.linear = vector3(state.velocity);
  return msg;
}

geometry_msgs::AccelStamped make_acceleration(const Vec3& acceleration, const std::string& frame,
                                              const ros::Time& stamp) {
  geometry_msgs::AccelStamped msg;
  msg.header.frame_id = frame;
  msg.header.stamp = stamp;
  msg.accel.linear = vector3(acceleration);
  return msg;
}

bool read_path(const nav_msgs::Path& msg, const std::string& frame, GlobalPath& path, std::string& error) {
  if (msg.header.frame_id != frame) {
    error = "frame '" + msg.header.frame_id + "', expected '" + frame + "'";
    return false;
  }
  if (msg.poses.empty()) {
    error = "the path has no poses";
    return false;
  }
  GlobalPath out;
  for (std::size_t i = 0; i < msg.poses.size(); ++i) {
    const auto& pose = msg.poses[i];
    if (!pose.header.frame_id.empty() && pose.header.frame_id != frame) {
      error = "pose " + std::to_string(i) + " is in frame '" + pose.header.frame_id + "', expected '" + frame + "'";
      return false;
    }
    const Vec3 p = vec(pose.pose.position);
    if (!finite(p)) {
      error = "pose " + std::to_string(i) + " has a non-finite position";
      return false;
    }
    out.waypoints.push_back(p);
  }
  path = std::move(out);
  return true;
}

nav_msgs::Path make_path(const std::vector<Vec3>& waypoints, const std::string& frame, const ros::Time& stamp) {
  nav_msgs::Path msg;
  msg.header.frame_id = frame;
  msg.header.stamp = stamp;
  for (const Vec3& w : waypoints) {
    geometry_msgs::PoseStamped pose;
    pose.header = msg.header;
    pose.pose.position.x = w.x();
    pose.pose.position.y = w.y();
    pose.pose.position.z = w.z();
    pose.pose.orientation.w = 1.0;
    msg.poses.push_back(pose);
  }
  return msg;
}

bool StateInput::add_odometry(const nav_msgs::Odometry& msg, std::string& error) {
  Stamped s;
  if (!read_odometry(msg, frame_, s.pose, s.velocity, error)) return false;
  s.stamp = msg.header.stamp;
  if (!odometry_.empty() && !(s.stamp > odometry_.back().stamp)) {
    error = "stamp " + std::to_string(s.stamp.toSec()) + " s is not after the last one (" +
            std::to_string(odometry_.back().stamp.toSec()) + " s): out of order";
    return false;
  }
  child_frame_ = msg.child_frame_id;
  odometry_.push_back(s);
  while (odometry_.size() > 2 && (s.stamp - odometry_.front().stamp).toSec() > 5.0) odometry_.pop_front();
  return true;
}

bool StateInput::add_acceleration(const geometry_msgs::AccelStamped& msg, std::string& error) {
  if (msg.header.frame_id != frame_) {
    error = "frame '" + msg.header.frame_id + "', expected '" + frame_ + "'";
    return false;
  }
  const Vec3 a = vec(msg.accel.linear);
  if (!finite(a)) {
    error = "the acceleration is not finite";
    return false;
  }
  acceleration_ = a;
  acceleration_stamp_ = msg.header.stamp;
  return true;
}

bool StateInput::cloud(const sensor_msgs::PointCloud2& msg, PointCloud& world_cloud, Pose& sensor,
                       std::size_t& non_finite, std::string& error) const {
  const bool in_world = msg.header.frame_id == frame_;
  if (!in_world && (child_frame_.empty() || msg.header.frame_id != child_frame_)) {
    error = "frame '" + msg.header.frame_id + "', expected '" + frame_ + "' or the odometry's child frame '" +
            child_frame_ + "'";
    return false;
  }
  if (odometry_.empty()) {
    error = "no odometry yet: the sensor pose is unknown";
    return false;
  }
  const Stamped* nearest = &odometry_.back();
  for (const Stamped& s : odometry_) {
    if (std::abs((s.stamp - msg.header.stamp).toSec()) < std::abs((nearest->stamp - msg.header.stamp).toSec())) nearest = &s;
  }
  if (std::abs((nearest->stamp - msg.header.stamp).toSec()) > max_pose_age_s) {
    error = "no odometry within " + std::to_string(max_pose_age_s) + " s of the cloud's stamp " +
            std::to_string(msg.header.stamp.toSec()) + " s";
    return false;
  }
  std::vector<Vec3> points;
  if (!read_cloud(msg, points, non_finite, error)) return false;
  sensor = nearest->pose;
  world_cloud.points.clear();
  world_cloud.points.reserve(points.size());
  for (const Vec3& p : points) world_cloud.points.push_back(in_world ? p : sensor.transform(p));
  return true;
}

bool StateInput::state(VehicleState& state, ros::Time& stamp) const {
  if (odometry_.empty()) return false;
  const Stamped& s = odometry_.back();
  state.position = s.pose.position;
  state.velocity = s.velocity;
  const double age = (s.stamp - acceleration_stamp_).toSec();
  state.acceleration = acceleration_stamp_.isZero() || age > 0.2 || age < -0.2 ? Vec3::Zero() : acceleration_;
  stamp = s.stamp;
  return true;
}

std::unique_ptr<flight::MappingThread> start_node_mapping(
    MapUpdater& updater, double period_s, std::function<void(long integrated, double newest_stamp_s)> every_period) {
  flight::MappingThreadOptions options;
  options.queue_length = 2;
  options.record_times = false;
  options.on_error = [](const std::string& what) {
    ROS_ERROR_THROTTLE(10.0, "c3to: the map update failed: %s", what.c_str());
  };
  options.period_s = period_s;
  if (every_period) {
    options.every_period = [every_period = std::move(every_period)](long integrated, double newest_t) {
      every_period(integrated, std::max(0.0, newest_t));
    };
  }
  return std::make_unique<flight::MappingThread>(updater, std::move(options));
}

SensorScan node_scan(PointCloud&& cloud, const Pose& sensor) {
  SensorScan scan;
  scan.cloud = std::move(cloud);
  scan.sensor = sensor;
  return scan;
}

double reflected_stamp(const flight::MappingThread& mapping) { return std::max(0.0, mapping.completed_scan_time()); }

trajectory_msgs::MultiDOFJointTrajectory make_trajectory(const flight::Motion& motion, double until, double dt,
                                                         const std::string& frame, const ros::Time& stamp) {
  trajectory_msgs::MultiDOFJointTrajectory msg;
  msg.header.frame_id = frame;
  msg.header.stamp = stamp;
  msg.joint_names.push_back("base_link");
  const int steps = std::max(1, static_cast<int>(std::ceil(until / dt - 1e-9)));
  for (int k = 0; k <= steps; ++k) {
    const double t = std::min(until, k * dt);
    const VehicleState s = motion.at(t);
    trajectory_msgs::MultiDOFJointTrajectoryPoint point;
    geometry_msgs::Transform transform;
    transform.translation = vector3(s.position);
    transform.rotation.w = 1.0;
    geometry_msgs::Twist velocity;
    velocity.linear = vector3(s.velocity);
    geometry_msgs::Twist acceleration;
    acceleration.linear = vector3(s.acceleration);
    point.transforms.push_back(transform);
    point.velocities.push_back(velocity);
    point.accelerations.push_back(acceleration);
    point.time_from_start = ros::Duration(t);
    msg.points.push_back(point);
  }
  return msg;
}

nav_msgs::Path trajectory_path(const trajectory_msgs::MultiDOFJointTrajectory& trajectory) {
  std::vector<Vec3> positions;
  for (const auto& p : trajectory.points) positions.push_back(vec(p.transforms.front().translation));
  return make_path(positions, trajectory.header.frame_id, trajectory.header.stamp);
}

VehicleState SampledTrajectory::at(double seconds) const {
  if (seconds <= t.front()) return states.front();
  if (seconds >= t.back()) {
    // Past the end the follower holds the last position (the planner node publishes a new
    // trajectory long before one ends; a braking one ends at rest).
    VehicleState last = states.back();
    last.velocity.setZero();
    last.acceleration.setZero();
    return last;
  }
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), seconds) - t.begin());
  const double w = (seconds - t[i - 1]) / (t[i] - t[i - 1]);
  VehicleState s;
  s.position = (1.0 - w) * states[i - 1].position + w * states[i].position;
  s.velocity = (1.0 - w) * states[i - 1].velocity + w * states[i].velocity;
  s.acceleration = (1.0 - w) * states[i - 1].acceleration + w * states[i].acceleration;
  return s;
}

bool read_trajectory(const trajectory_msgs::MultiDOFJointTrajectory& msg, const std::string& frame,
                     SampledTrajectory& out, std::string& error) {
  if (msg.header.frame_id != frame) {
    error = "frame '" + msg.header.frame_id + "', expected '" + frame + "'";
    return false;
  }
  if (msg.points.empty()) {
    error = "the trajectory has no points";
    return false;
  }
  SampledTrajectory s;
  s.stamp = msg.header.stamp;
  for (std::size_t i = 0; i < msg.points.size(); ++i) {
    const auto& p = msg.points[i];
    if (p.transforms.empty()) {
      error = "point " + std::to_string(i) + " has no transform";
      return false;
    }
    VehicleState state;
    state.position = vec(p.transforms.front().translation);
    if (!p.velocities.empty()) state.velocity = vec(p.velocities.front().linear);
    if (!p.accelerations.empty()) state.acceleration = vec(p.accelerations.front().linear);
    const double t = p.time_from_start.toSec();
    if (!finite(state.position) || !finite(state.velocity) || !finite(state.acceleration) || !std::isfinite(t) ||
        (!s.t.empty() && !(t > s.t.back()))) {
      error = "point " + std::to_string(i) + " is not finite or not after the previous one";
      return false;
    }
    s.t.push_back(t);
    s.states.push_back(state);
  }
  out = std::move(s);
  return true;
}

diagnostic_msgs::DiagnosticArray make_field_updated(const std::string& file, std::uint64_t revision,
                                                    const std::string& field_class, const ros::Time& stamp) {
  diagnostic_msgs::DiagnosticArray msg;
  msg.header.stamp = stamp;
  diagnostic_msgs::DiagnosticStatus status;
  status.level = diagnostic_msgs::DiagnosticStatus::OK;
  status.name = "c3to field snapshot";
  status.message = "a new field snapshot";
  status.hardware_id = field_class;
  auto add = [&](const std::string& key, const std::string& value) {
    diagnostic_msgs::KeyValue kv;
    kv.key = key;
    kv.value = value;
    status.values.push_back(kv);
  };
  add("file", file);
  add("revision", std::to_string(revision));
  add("field", field_class);
  msg.status.push_back(status);
  return msg;
}

bool read_field_updated(const diagnostic_msgs::DiagnosticArray& msg, std::string& file, std::uint64_t& revision,
                        std::string& error) {
  for (const auto& status : msg.status) {
    if (status.name != "c3to field snapshot") continue;
    std::string rev;
    file.clear();
    for (const auto& kv : status.values) {
      if (kv.key == "file") file = kv.value;
      if (kv.key == "revision") rev = kv.value;
    }
    char* end = nullptr;
    revision = std::strtoull(rev.c_str(), &end, 10);
    if (file.empty() || rev.empty() || *end != '\0') {
      error = "the 'c3to field snapshot' status needs the values 'file' and 'revision' (a whole number)";
      return false;
    }
    return true;
  }
  error = "no status named 'c3to field snapshot'";
  return false;
}

std_msgs::UInt8MultiArray make_field_changes(FieldChanges&& changes, const ros::Time& stamp) {
  std_msgs::UInt8MultiArray msg;
  auto dim = [&](const char* label, std::uint64_t size, std::uint32_t stride) {
    std_msgs::MultiArrayDimension d;
    d.label = label;
    d.size = static_cast<std::uint32_t>(size);
    d.stride = stride;
    msg.layout.dim.push_back(d);
  };
  const auto bytes = static_cast<std::uint32_t>(changes.bytes.size());
  dim("field_changes", bytes, bytes);
  dim("stamp_sec", stamp.sec, 0);
  dim("stamp_nsec", stamp.nsec, 0);
  dim("base_revision", changes.base, 0);
  dim("revision", changes.revision, 0);
  msg.data = std::move(changes.bytes);
  return msg;
}

bool read_field_changes(const std_msgs::UInt8MultiArray& msg, ChangeHeader& header, ros::Time& stamp,
                        std::string& error) {
  const auto& d = msg.layout.dim;
  const char* labels[] = {"field_changes", "stamp_sec", "stamp_nsec", "base_revision", "revision"};
  bool layout = d.size() == 5;
  for (std::size_t i = 0; layout && i < d.size(); ++i) layout = d[i].label == labels[i];
  if (!layout) {
    error = "the layout must have the dimensions field_changes, stamp_sec, stamp_nsec, base_revision and revision";
    return false;
  }
  if (d[0].size != msg.data.size() || msg.layout.data_offset != 0) {
    error = "the layout announces " + std::to_string(d[0].size) + " bytes at offset " +
            std::to_string(msg.layout.data_offset) + ", the message holds " + std::to_string(msg.data.size());
    return false;
  }
  if (d[2].size >= 1000000000u) {
    error = "stamp_nsec is " + std::to_string(d[2].size) + ", not below 1e9";
    return false;
  }
  if (msg.data.empty()) {
    if (d[3].size != d[4].size) {
      error = "no bytes, but revision " + std::to_string(d[4].size) + " differs from the base revision " +
              std::to_string(d[3].size);
      return false;
    }
    header = ChangeHeader{};
    header.base = header.revision = d[4].size;
  } else {
    try {
      header = read_change_header(msg.data.data(), msg.data.size());
    } catch (const std::exception& e) {
      error = e.what();
      return false;
    }
    if (header.base != d[3].size || header.revision != d[4].size) {
      error = "the bytes bring revision " + std::to_string(header.base) + " to " + std::to_string(header.revision) +
              ", the layout says " + std::to_string(d[3].size) + " to " + std::to_string(d[4].size);
      return false;
    }
  }
  stamp = ros::Time(d[1].size, d[2].size);
  return true;
}

}  // namespace c3to::ros1
