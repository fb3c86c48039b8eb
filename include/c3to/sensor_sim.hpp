#pragma once
// Simulated range sensors: a depth camera and a rotating LiDAR that cast rays into a ground truth
// (any c3to::GroundTruth: analytic world, triangle mesh, OctoMap boxes; or a c3to::World
// directly, as an AnalyticGroundTruth) and return what a real sensor driver would hand to MapUpdater::integrate: a point
// cloud in the world frame plus the sensor pose. Library: c3to::sim.
//
// Ray casting is exact on analytic worlds: each primitive (sphere, box, cylinder, plane) is
// intersected in closed form and the first entry into the union of solids is the hit (see
// cast_ray in c3to/world.hpp). Meshes and boxes are cast through Embree (single precision: hits agree with the
// exact ones to about 1e-6 of the range). Misses produce no point; they are counted in
// SensorScan::misses, and a ray with nothing within max_range (no return) adds its point at
// max_range to SensorScan::free_ray_ends: the space along it is free, with no surface at its end
// (MapUpdater::integrate_with_free_rays). A hit closer than min_range is a miss but no free ray.
//
// Frames (docs/simulation.md): sensor frame x forward, y left, z up (the ROS convention); the
// sensor pose maps sensor-frame vectors to the world frame, so an identity orientation looks
// along +x. A sensor is mounted on the vehicle body at `mount` (the sensor frame expressed in
// the body frame); capture_from_body() takes the body pose and composes body * mount.
//
// Noise: optional zero-mean Gaussian noise on the range along each ray, drawn from a
// std::mt19937_64 seeded with the options' seed at construction, so a sensor object produces
// the same sequence of scans on every run. A ray whose true range is within
// [min_range, max_range] yields a point even if the noisy range falls outside (noisy ranges are
// clamped at 0).
//
// Example:
//
//   c3to::DepthCameraOptions o;            // 320 x 240, 90 degree horizontal FOV, 10 m
//   o.range_noise_stddev = 0.01;
//   c3to::DepthCamera camera(o);
//   c3to::SensorScan scan = camera.capture(world, pose);
//   map_updater->integrate_with_free_rays(scan.cloud, scan.free_ray_ends, scan.sensor);

#include "c3to/ground_truth.hpp"
#include "c3to/types.hpp"
#include "c3to/world.hpp"

#include <cstdint>
#include <random>
#include <vector>

namespace c3to {

/// One simulated measurement.
struct SensorScan {
  PointCloud cloud;        ///< hit points in the world frame (noisy when noise is on)
  Pose sensor;             ///< the pose the scan was taken from (pass it to integrate())
  std::size_t rays = 0;    ///< rays cast
  std::size_t misses = 0;  ///< rays with no hit in [min_range, max_range]
  /// For every ray with no hit within max_range (no return; a subset of the misses), the point
  /// at max_range along it, in the world frame: free space from the sensor to there, no surface.
  PointCloud free_ray_ends;
};

/// A pinhole depth camera. Pixel (u, v), u = 0 at the image's left and v = 0 at its top, looks
/// along the sensor-frame ray (1, -(u + 0.5 - width/2) / f, -(v + 0.5 - height/2) / f) with
/// f = (width / 2) / tan(horizontal_fov / 2) (square pixels; the vertical field of view follows
/// from the aspect ratio). Ranges are measured along the ray (not as z-depth).
struct DepthCameraOptions {
  int width = 320;                    ///< pixels, > 0
  int height = 240;                   ///< pixels, > 0
  double horizontal_fov_deg = 90.0;   ///< degrees, in (0, 180)
  double min_range = 0.0;             ///< metres, >= 0; closer hits are dropped
  double max_range = 10.0;            ///< metres, > min_range; farther hits are misses
  double range_noise_stddev = 0.0;    ///< metres, >= 0; Gaussian noise on the range
  std::uint64_t seed = 1;             ///< seed of the noise generator
  double rate_hz = 30.0;              ///< frames per second, > 0 (the simulation's sensor period)
  Pose mount;                         ///< sensor frame in the body frame; identity by default
};

/// A rotating multi-channel LiDAR. Channel c (0 .. channels-1) has elevation
/// vertical_fov_min_deg + c * (max - min) / (channels - 1) (a single channel uses the mean);
/// azimuths are k * 360 / horizontal_samples degrees, k = 0 .. horizontal_samples-1, measured
/// counter-clockwise from +x about +z. One capture() is one full revolution taken at one pose
/// (no motion distortion).
///
/// The defaults are a Velodyne VLP-16 (Puck): 16 rings over +-15 degrees, 0.2 degree azimuth
/// steps at 10 Hz (1800 per revolution), 0.2 - 100 m, about 3 cm range noise (1 sigma; the
/// default here is 0, noise-free, so tests are exact unless they ask for noise). Other sensors
/// are other values, e.g. an OS1-64: channels 64, +-22.5 degrees, 1024 samples, 120 m.
/// The paper mounts its LiDAR upside down: mount.orientation = AngleAxis(pi, UnitX).
struct LidarOptions {
  int channels = 16;                  ///< rings, > 0
  int horizontal_samples = 1800;      ///< rays per ring per revolution, > 0
  double vertical_fov_min_deg = -15;  ///< lowest ring elevation, degrees, >= -90
  double vertical_fov_max_deg = 15;   ///< highest ring elevation, degrees, <= 90, >= min
  double min_range = 0.2;             ///< metres, >= 0; closer hits are dropped
  double max_range = 100.0;           ///< metres, > min_range; farther hits are misses
  double range_noise_stddev = 0.0;    ///< metres, >= 0; Gaussian noise on the range
  std::uint64_t seed = 1;             ///< seed of the noise generator
  double rate_hz = 10.0;              ///< revolutions per second, > 0 (the simulation's scan period)
  Pose mount;                         ///< sensor frame in the body frame; identity by default
};

/// Shared ray-casting machinery of the two sensors: a fixed set of unit ray directions in the
/// sensor frame.
class RangeSensor {
 public:
  /// Casts every ray from `sensor` (a unit quaternion, else c3to::Error) into `world`.
  SensorScan capture(const World& world, const Pose& sensor);
  /// The same into any ground truth (one batched cast_rays call).
  SensorScan capture(const GroundTruth& truth, const Pose& sensor);
  /// Captures from the vehicle's body pose: the sensor pose is sensor_pose(body).
  SensorScan capture_from_body(const GroundTruth& truth, const Pose& body) { return capture(truth, sensor_pose(body)); }
  /// body * mount: the sensor pose in the world frame for a body pose.
  Pose sensor_pose(const Pose& body) const;
  /// The unit ray directions in the sensor frame, in capture order.
  const std::vector<Vec3>& ray_directions() const { return directions_; }
  /// Seconds between two captures (1 / rate_hz).
  double period() const { return period_; }

 protected:
  RangeSensor(std::vector<Vec3> directions, double min_range, double max_range, double noise_stddev,
              std::uint64_t seed, double rate_hz, const Pose& mount);

 private:
  /// Turns the ranges of the rays (+infinity for a miss) into a scan: range limits, noise.
  SensorScan finish(const Eigen::VectorXd& ranges, const Points& world_directions, const Pose& sensor);

  std::vector<Vec3> directions_;
  double min_range_;
  double max_range_;
  double noise_stddev_;
  std::mt19937_64 rng_;
  double period_;
  Pose mount_;
};

class DepthCamera : public RangeSensor {
 public:
  /// Throws c3to::Error naming the option for any value outside its documented range.
  explicit DepthCamera(const DepthCameraOptions& options);
  const DepthCameraOptions& options() const { return options_; }

 private:
  DepthCameraOptions options_;
};

class Lidar : public RangeSensor {
 public:
  /// Throws c3to::Error naming the option for any value outside its documented range.
  explicit Lidar(const LidarOptions& options);
  const LidarOptions& options() const { return options_; }

 private:
  LidarOptions options_;
};

}  // namespace c3to
