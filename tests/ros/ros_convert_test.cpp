// The ROS message conversions and the checks the nodes apply to what they receive.

#include "ros_convert.hpp"

#include <gtest/gtest.h>


#include <condition_variable>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <thread>

namespace c3to::ros1 {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// A FLOAT32 cloud with an extra intensity field and padding: x, y, z are not at the start of
// each point, and point_step is larger than the three coordinates.
sensor_msgs::PointCloud2 padded_float_cloud(const std::vector<Vec3>& points) {
  sensor_msgs::PointCloud2 msg;
  msg.header.frame_id = "map";
  const char* names[] = {"intensity", "x", "y", "z"};
  for (int i = 0; i < 4; ++i) {
    sensor_msgs::PointField f;
    f.name = names[i];
    f.offset = static_cast<std::uint32_t>(4 * i);
    f.datatype = sensor_msgs::PointField::FLOAT32;
    f.count = 1;
    msg.fields.push_back(f);
  }
  msg.point_step = 20;  // 4 floats and 4 bytes of padding
  msg.width = static_cast<std::uint32_t>(points.size());
  msg.height = 1;
  msg.row_step = msg.point_step * msg.width;
  msg.data.assign(msg.row_step, 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (int axis = 0; axis < 3; ++axis) {
      const float v = static_cast<float>(points[i][axis]);
      std::memcpy(msg.data.data() + i * msg.point_step + 4 * (axis + 1), &v, 4);
    }
  }
  return msg;
}

TEST(RosConvert, ReadsFloat32CloudsWithOtherFieldsAndPadding) {
  const std::vector<Vec3> in{{1.0, 2.0, 3.0}, {-4.5, 0.25, 7.0}};
  std::vector<Vec3> out;
  std::size_t non_finite = 7;
  std::string error;
  ASSERT_TRUE(read_cloud(padded_float_cloud(in), out, non_finite, error)) << error;
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(non_finite, 0u);
  for (std::size_t i = 0; i < in.size(); ++i) EXPECT_LT((out[i] - in[i]).norm(), 1e-6);
}

TEST(RosConvert, Float64CloudsRoundTripExactly) {
  const std::vector<Vec3> in{{0.1, 0.2, 0.3}, {1.0 / 3.0, -2.0 / 7.0, 1e-9}};
  std::vector<Vec3> out;
  std::size_t non_finite = 0;
  std::string error;
  ASSERT_TRUE(read_cloud(make_cloud(in, "map", ros::Time(1.0)), out, non_finite, error)) << error;
  ASSERT_EQ(out.size(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) EXPECT_EQ(out[i], in[i]);
}

TEST(RosConvert, RejectsCloudsWithoutXyzEmptyOrShort) {
  std::vector<Vec3> out;
  std::size_t non_finite = 0;
  std::string error;
  auto no_z = make_cloud({{1, 2, 3}}, "map", ros::Time(1.0));
  no_z.fields.pop_back();
  EXPECT_FALSE(read_cloud(no_z, out, non_finite, error));
  EXPECT_NE(error.find("no 'z' field"), std::string::npos) << error;

  EXPECT_FALSE(read_cloud(make_cloud({}, "map", ros::Time(1.0)), out, non_finite, error));
  EXPECT_NE(error.find("empty"), std::string::npos) << error;

  auto truncated = make_cloud({{1, 2, 3}, {4, 5, 6}}, "map", ros::Time(1.0));
  truncated.data.resize(truncated.data.size() - 1);
  EXPECT_FALSE(read_cloud(truncated, out, non_finite, error));
  EXPECT_NE(error.find("bytes"), std::string::npos) << error;

  auto integers = make_cloud({{1, 2, 3}}, "map", ros::Time(1.0));
  integers.fields[1].datatype = sensor_msgs::PointField::INT32;
  EXPECT_FALSE(read_cloud(integers, out, non_finite, error));
  EXPECT_NE(error.find("'y'"), std::string::npos) << error;
}

TEST(RosConvert, SkipsNonFinitePointsAndRejectsAllNonFinite) {
  std::vector<Vec3> out;
  std::size_t non_finite = 0;
  std::string error;
  ASSERT_TRUE(read_cloud(make_cloud({{1, 2, 3}, {kNaN, 0, 0}, {0, 0, INFINITY}}, "map", ros::Time(1.0)), out,
                         non_finite, error));
  EXPECT_EQ(out.size(), 1u);
  EXPECT_EQ(non_finite, 2u);
  EXPECT_FALSE(read_cloud(make_cloud({{kNaN, 0, 0}}, "map", ros::Time(1.0)), out, non_finite, error));
  EXPECT_NE(error.find("NaN"), std::string::npos) << error;
}

nav_msgs::Odometry odometry(double stamp, const Vec3& position, const Eigen::Quaterniond& q, const Vec3& body_velocity) {
  VehicleState s;
  s.position = position;
  s.velocity = body_velocity;
  nav_msgs::Odometry msg = make_odometry(s, "map", "base_link", ros::Time(stamp));
  msg.pose.pose.orientation.w = q.w();
  msg.pose.pose.orientation.x = q.x();
  msg.pose.pose.orientation.y = q.y();
  msg.pose.pose.orientation.z = q.z();
  return msg;
}

TEST(RosConvert, OdometryTwistIsRotatedIntoTheWorldFrame) {
  const Eigen::Quaterniond yaw90(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()));
  Pose pose;
  Vec3 velocity;
  std::string error;
  ASSERT_TRUE(read_odometry(odometry(1.0, {1, 2, 3}, yaw90, {1, 0, 0}), "map", pose, velocity, error)) << error;
  EXPECT_LT((velocity - Vec3(0, 1, 0)).norm(), 1e-12);  // body +x is world +y
  EXPECT_LT((pose.position - Vec3(1, 2, 3)).norm(), 1e-12);

  EXPECT_FALSE(read_odometry(odometry(1.0, {0, 0, 0}, yaw90, {0, 0, 0}), "odom", pose, velocity, error));
  EXPECT_NE(error.find("expected 'odom'"), std::string::npos) << error;
  Eigen::Quaterniond scaled = yaw90;
  scaled.coeffs() *= 2.0;
  EXPECT_FALSE(read_odometry(odometry(1.0, {0, 0, 0}, scaled, {0, 0, 0}), "map", pose, velocity, error));
  EXPECT_NE(error.find("norm"), std::string::npos) << error;
  EXPECT_FALSE(read_odometry(odometry(1.0, {kNaN, 0, 0}, yaw90, {0, 0, 0}), "map", pose, velocity, error));
}

TEST(RosConvert, StateInputRejectsOdometryOutOfOrderAndPlacesBodyClouds) {
  StateInput input("map");
  std::string error;
  const Eigen::Quaterniond yaw90(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()));
  ASSERT_TRUE(input.add_odometry(odometry(10.0, {1, 0, 0}, yaw90, {0, 0, 0}), error)) << error;
  EXPECT_FALSE(input.add_odometry(odometry(9.5, {1, 0, 0}, yaw90, {0, 0, 0}), error));
  EXPECT_NE(error.find("out of order"), std::string::npos) << error;
  EXPECT_FALSE(input.add_odometry(odometry(10.0, {1, 0, 0}, yaw90, {0, 0, 0}), error));  // same stamp

  // A cloud in the body frame is put at the body pose; one in the world frame stays.
  PointCloud cloud;
  Pose sensor;
  std::size_t non_finite = 0;
  ASSERT_TRUE(input.cloud(make_cloud({{2, 0, 0}}, "base_link", ros::Time(10.05)), cloud, sensor, non_finite, error))
      << error;
  EXPECT_LT((cloud.points[0] - Vec3(1, 2, 0)).norm(), 1e-12);
  ASSERT_TRUE(input.cloud(make_cloud({{2, 0, 0}}, "map", ros::Time(10.05)), cloud, sensor, non_finite, error));
  EXPECT_LT((cloud.points[0] - Vec3(2, 0, 0)).norm(), 1e-12);
  EXPECT_LT((sensor.position - Vec3(1, 0, 0)).norm(), 1e-12);
  // No odometry near the cloud's stamp, or a frame nobody knows: dropped.
  EXPECT_FALSE(input.cloud(make_cloud({{2, 0, 0}}, "map", ros::Time(11.0)), cloud, sensor, non_finite, error));
  EXPECT_NE(error.find("no odometry within"), std::string::npos) << error;
  EXPECT_FALSE(input.cloud(make_cloud({{2, 0, 0}}, "lidar", ros::Time(10.0)), cloud, sensor, non_finite, error));
  EXPECT_NE(error.find("frame 'lidar'"), std::string::npos) << error;

  // The acceleration counts only when it is recent.
  VehicleState state;
  ros::Time stamp;
  ASSERT_TRUE(input.add_acceleration(make_acceleration({0.5, 0, 0}, "map", ros::Time(9.95)), error));
  ASSERT_TRUE(input.state(state, stamp));
  EXPECT_EQ(state.acceleration, Vec3(0.5, 0, 0));
  ASSERT_TRUE(input.add_acceleration(make_acceleration({0.5, 0, 0}, "map", ros::Time(9.0)), error));
  ASSERT_TRUE(input.state(state, stamp));
  EXPECT_EQ(state.acceleration, Vec3::Zero());
  EXPECT_FALSE(input.add_acceleration(make_acceleration({0.5, 0, 0}, "odom", ros::Time(10.0)), error));
}

TEST(RosConvert, PathsMustBeInTheWorldFrameAndFinite) {
  GlobalPath path;
  std::string error;
  const std::vector<Vec3> w{{0, 0, 1}, {1, 0, 1}, {2, 0, 1}};
  ASSERT_TRUE(read_path(make_path(w, "map", ros::Time(1.0)), "map", path, error)) << error;
  EXPECT_EQ(path.waypoints, w);
  EXPECT_FALSE(read_path(make_path(w, "odom", ros::Time(1.0)), "map", path, error));
  auto mixed = make_path(w, "map", ros::Time(1.0));
  mixed.poses[1].header.frame_id = "odom";
  EXPECT_FALSE(read_path(mixed, "map", path, error));
  EXPECT_NE(error.find("pose 1"), std::string::npos) << error;
  EXPECT_FALSE(read_path(make_path({}, "map", ros::Time(1.0)), "map", path, error));
  EXPECT_FALSE(read_path(make_path({{0, kNaN, 0}}, "map", ros::Time(1.0)), "map", path, error));
  EXPECT_EQ(path.waypoints, w);  // a rejected path leaves the last good one
}

TEST(RosConvert, TrajectoriesRoundTripAndInterpolate) {
  VehicleState moving;
  moving.velocity = Vec3(1.0, 0.0, 0.0);
  const flight::BrakingMotion brake(moving, {}, 2.0);  // stops after 0.5 s, 0.25 m further
  const auto msg = make_trajectory(brake, 1.0, 0.1, "map", ros::Time(5.0));
  ASSERT_EQ(msg.points.size(), 11u);
  SampledTrajectory t;
  std::string error;
  ASSERT_TRUE(read_trajectory(msg, "map", t, error)) << error;
  for (double s : {0.0, 0.2, 0.5, 1.0}) {
    EXPECT_LT((t.at(s).position - brake.at(s).position).norm(), 1e-9) << s;
    EXPECT_LT((t.at(s).velocity - brake.at(s).velocity).norm(), 1e-9) << s;
  }
  // Between samples: linear, so within the braking curve's second-order term.
  EXPECT_LT((t.at(0.25).position - brake.at(0.25).position).norm(), 0.003);
  EXPECT_EQ(t.at(3.0).velocity, Vec3::Zero());
  EXPECT_EQ(trajectory_path(msg).poses.size(), msg.points.size());

  auto backwards = msg;
  backwards.points[3].time_from_start = ros::Duration(0.1);
  EXPECT_FALSE(read_trajectory(backwards, "map", t, error));
  EXPECT_FALSE(read_trajectory(msg, "odom", t, error));
}

TEST(RosConvert, FieldUpdatedRoundTrip) {
  std::string file, error;
  std::uint64_t revision = 0;
  ASSERT_TRUE(read_field_updated(make_field_updated("/tmp/f_42.bt", 42, "octomap_field", ros::Time(3.0)), file, revision,
                                 error))
      << error;
  EXPECT_EQ(file, "/tmp/f_42.bt");
  EXPECT_EQ(revision, 42u);
  auto bad = make_field_updated("/tmp/f.bt", 1, "octomap_field", ros::Time(3.0));
  bad.status[0].values[1].value = "12a";
  EXPECT_FALSE(read_field_updated(bad, file, revision, error));
  EXPECT_FALSE(read_field_updated(diagnostic_msgs::DiagnosticArray(), file, revision, error));
}

TEST(RosConvert, FieldChangesRoundTripWithTheirStamp) {
  FieldChanges changes;
  changes.base = 4;
  changes.revision = 7;
  changes.bytes = wrap_changes(ChangeHeader{"octomap_field", 1, 4, 7}, std::vector<std::uint8_t>{1, 2, 3});
  const std::size_t size = changes.bytes.size();
  const std_msgs::UInt8MultiArray msg = make_field_changes(std::move(changes), ros::Time(12, 345));
  EXPECT_EQ(msg.data.size(), size);
  ChangeHeader header;
  ros::Time stamp;
  std::string error;
  ASSERT_TRUE(read_field_changes(msg, header, stamp, error)) << error;
  EXPECT_EQ(header.field_class, "octomap_field");
  EXPECT_EQ(header.base, 4u);
  EXPECT_EQ(header.revision, 7u);
  EXPECT_EQ(stamp, ros::Time(12, 345));
  // Another layout, a byte count that does not match it, bytes that are no changes.
  auto bad = msg;
  bad.layout.dim.pop_back();
  EXPECT_FALSE(read_field_changes(bad, header, stamp, error));
  bad = msg;
  bad.data.pop_back();
  EXPECT_FALSE(read_field_changes(bad, header, stamp, error));
  EXPECT_NE(error.find("the layout announces"), std::string::npos) << error;
  bad = msg;
  bad.data[0] = 'X';
  EXPECT_FALSE(read_field_changes(bad, header, stamp, error));
  EXPECT_NE(error.find("not c3to field changes"), std::string::npos) << error;
  EXPECT_FALSE(read_field_changes(std_msgs::UInt8MultiArray(), header, stamp, error));
  bad = msg;
  bad.layout.dim[4].size = 8;
  EXPECT_FALSE(read_field_changes(bad, header, stamp, error));
  EXPECT_NE(error.find("the layout says 4 to 8"), std::string::npos) << error;
  // Unchanged at revision 7: no bytes, the newer stamp.
  FieldChanges unchanged;
  unchanged.base = unchanged.revision = 7;
  ASSERT_TRUE(read_field_changes(make_field_changes(std::move(unchanged), ros::Time(13, 0)), header, stamp, error)) << error;
  EXPECT_EQ(header.base, 7u);
  EXPECT_EQ(header.revision, 7u);
  EXPECT_EQ(stamp, ros::Time(13, 0));
}

// The nodes' mapping thread (start_node_mapping): ROS stamps are never negative, so the
// periodic snapshot hook and reflected_stamp() say 0 before the first cloud; the newest two
// clouds wait. The thread itself is tested in tests/flight/mapping_thread_test.cpp.
class GatedUpdater final : public MapUpdater {
 public:
  IntegrationReport integrate(const PointCloud& cloud, const Pose&) override {
    std::unique_lock<std::mutex> lock(mutex_);
    sizes_.push_back(cloud.size());
    changed_.notify_all();
    changed_.wait(lock, [&] { return open_; });
    return {};
  }
  void wait_started() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return !sizes_.empty(); });
  }
  void open() {
    std::lock_guard<std::mutex> lock(mutex_);
    open_ = true;
    changed_.notify_all();
  }
  std::vector<std::size_t> sizes() {
    std::lock_guard<std::mutex> lock(mutex_);
    return sizes_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::size_t> sizes_;
  bool open_ = false;
};

TEST(RosConvert, NodeMappingKeepsTwoCloudsAndStampsFromZero) {
  GatedUpdater updater;
  std::mutex mutex;
  std::condition_variable called;
  std::vector<double> stamps;  // newest_stamp_s per periodic call
  const auto mapping = start_node_mapping(updater, 0.001, [&](long, double newest_stamp_s) {
    std::lock_guard<std::mutex> lock(mutex);
    stamps.push_back(newest_stamp_s);
    called.notify_all();
  });
  {
    std::unique_lock<std::mutex> lock(mutex);
    called.wait(lock, [&] { return !stamps.empty(); });
  }
  EXPECT_EQ(reflected_stamp(*mapping), 0.0);
  SensorScan scan;
  for (std::size_t n = 1; n <= 4; ++n) {
    scan.cloud.points.assign(n, Vec3::Zero());
    mapping->submit(scan, 10.0 + static_cast<double>(n));
    if (n == 1) updater.wait_started();  // the others wait: 2 is pushed out by 4
  }
  updater.open();
  mapping->wait_until_completed(14.0);
  EXPECT_EQ(reflected_stamp(*mapping), 14.0);
  mapping->stop();
  EXPECT_EQ(updater.sizes(), (std::vector<std::size_t>{1, 3, 4}));
  EXPECT_EQ(mapping->dropped(), 1);
  EXPECT_TRUE(mapping->integrate_ms().empty()) << "a node keeps no per-cloud times";
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_EQ(stamps.front(), 0.0);
}

}  // namespace
}  // namespace c3to::ros1
