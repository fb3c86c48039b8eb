#include "c3to/sensor_sim.hpp"

#include "c3to/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace c3to {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

void require(bool ok, const std::string& what) {
  if (!ok) throw Error(what);
}

}  // namespace

RangeSensor::RangeSensor(std::vector<Vec3> directions, double min_range, double max_range, double noise_stddev,
                         std::uint64_t seed, double rate_hz, const Pose& mount)
    : directions_(std::move(directions)),
      min_range_(min_range),
      max_range_(max_range),
      noise_stddev_(noise_stddev),
      rng_(seed),
      period_(1.0 / rate_hz),
      mount_(mount) {}

namespace {

void require_pose(const Pose& pose, const char* what) {
  const double qn = pose.orientation.norm();
  require(std::abs(qn - 1.0) < 1e-6 && pose.position.allFinite(),
          std::string("sensor_sim: the ") + what + " must have a finite position and a unit quaternion (norm " +
              std::to_string(qn) + ")");
}

}  // namespace

Pose RangeSensor::sensor_pose(const Pose& body) const {
  require_pose(body, "body pose");
  Pose sensor;
  sensor.position = body.transform(mount_.position);
  sensor.orientation = (body.orientation * mount_.orientation).normalized();
  return sensor;
}

SensorScan RangeSensor::finish(const Eigen::VectorXd& ranges, const Points& world_directions, const Pose& sensor) {
  SensorScan scan;
  scan.sensor = sensor;
  scan.rays = directions_.size();
  scan.cloud.points.reserve(directions_.size());
  // Draws one noise sample per hit, in ray order, so a seed gives the same scans whatever the
  // ground truth's ray-casting order.
  std::normal_distribution<double> noise(0.0, noise_stddev_ > 0.0 ? noise_stddev_ : 1.0);  // unused when 0
  for (Eigen::Index i = 0; i < ranges.size(); ++i) {
    double range = ranges[i];
    if (!(range <= max_range_)) {
      // No return: nothing within max_range along this ray.
      ++scan.misses;
      scan.free_ray_ends.points.push_back(sensor.position + max_range_ * world_directions.col(i));
      continue;
    }
    if (range < min_range_) {  // a return too close to measure: no point, and no free space either
      ++scan.misses;
      continue;
    }
    if (noise_stddev_ > 0.0) range = std::max(0.0, range + noise(rng_));
    scan.cloud.points.push_back(sensor.position + range * world_directions.col(i));
  }
  return scan;
}

SensorScan RangeSensor::capture(const World& world, const Pose& sensor) {
  return capture(AnalyticGroundTruth(world), sensor);
}

SensorScan RangeSensor::capture(const GroundTruth& truth, const Pose& sensor) {
  require_pose(sensor, "sensor pose");
  const Eigen::Matrix3d rotation = sensor.orientation.toRotationMatrix();
  Points dirs(3, static_cast<Eigen::Index>(directions_.size()));
  for (Eigen::Index i = 0; i < dirs.cols(); ++i) dirs.col(i) = rotation * directions_[static_cast<std::size_t>(i)];
  Eigen::VectorXd ranges;
  truth.cast_rays(sensor.position, dirs, max_range_, ranges);
  return finish(ranges, dirs, sensor);
}

namespace {

std::vector<Vec3> camera_rays(const DepthCameraOptions& o) {
  require(o.width > 0 && o.height > 0, "sensor_sim: depth camera width and height must be > 0, got " +
                                           std::to_string(o.width) + " x " + std::to_string(o.height));
  require(o.horizontal_fov_deg > 0.0 && o.horizontal_fov_deg < 180.0,
          "sensor_sim: depth camera horizontal_fov_deg must be in (0, 180), got " + std::to_string(o.horizontal_fov_deg));
  require(o.min_range >= 0.0 && o.max_range > o.min_range,
          "sensor_sim: depth camera ranges must satisfy 0 <= min_range < max_range");
  require(o.range_noise_stddev >= 0.0, "sensor_sim: depth camera range_noise_stddev must be >= 0");
  require(o.rate_hz > 0.0, "sensor_sim: depth camera rate_hz must be > 0, got " + std::to_string(o.rate_hz));
  require_pose(o.mount, "depth camera mount");
  const double f = 0.5 * o.width / std::tan(0.5 * o.horizontal_fov_deg * kPi / 180.0);
  std::vector<Vec3> rays;
  rays.reserve(static_cast<std::size_t>(o.width) * o.height);
  for (int v = 0; v < o.height; ++v) {
    for (int u = 0; u < o.width; ++u) {
      rays.push_back(Vec3(1.0, -(u + 0.5 - 0.5 * o.width) / f, -(v + 0.5 - 0.5 * o.height) / f).normalized());
    }
  }
  return rays;
}

std::vector<Vec3> lidar_rays(const LidarOptions& o) {
  require(o.channels > 0 && o.horizontal_samples > 0, "sensor_sim: lidar channels and horizontal_samples must be > 0");
  require(o.vertical_fov_min_deg >= -90.0 && o.vertical_fov_max_deg <= 90.0 &&
              o.vertical_fov_min_deg <= o.vertical_fov_max_deg,
          "sensor_sim: lidar vertical field of view must satisfy -90 <= vertical_fov_min_deg <= vertical_fov_max_deg <= 90");
  require(o.min_range >= 0.0 && o.max_range > o.min_range,
          "sensor_sim: lidar ranges must satisfy 0 <= min_range < max_range");
  require(o.range_noise_stddev >= 0.0, "sensor_sim: lidar range_noise_stddev must be >= 0");
  require(o.rate_hz > 0.0, "sensor_sim: lidar rate_hz must be > 0, got " + std::to_string(o.rate_hz));
  require_pose(o.mount, "lidar mount");
  std::vector<Vec3> rays;
  rays.reserve(static_cast<std::size_t>(o.channels) * o.horizontal_samples);
  for (int c = 0; c < o.channels; ++c) {
    const double elevation_deg =
        o.channels == 1 ? 0.5 * (o.vertical_fov_min_deg + o.vertical_fov_max_deg)
                        : o.vertical_fov_min_deg + c * (o.vertical_fov_max_deg - o.vertical_fov_min_deg) / (o.channels - 1);
    const double el = elevation_deg * kPi / 180.0;
    for (int k = 0; k < o.horizontal_samples; ++k) {
      const double az = 2.0 * kPi * k / o.horizontal_samples;
      rays.emplace_back(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    }
  }
  return rays;
}

}  // namespace

DepthCamera::DepthCamera(const DepthCameraOptions& options)
    : RangeSensor(camera_rays(options), options.min_range, options.max_range, options.range_noise_stddev, options.seed,
                  options.rate_hz, options.mount),
      options_(options) {}

Lidar::Lidar(const LidarOptions& options)
    : RangeSensor(lidar_rays(options), options.min_range, options.max_range, options.range_noise_stddev, options.seed,
                  options.rate_hz, options.mount),
      options_(options) {}

}  // namespace c3to
