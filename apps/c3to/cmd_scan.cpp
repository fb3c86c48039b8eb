// `c3to scan`: a simulated LiDAR revolution or depth image of a scenario's ground truth (or of a
// world, mesh or OctoMap file), written as a point cloud, so that a user can build a voxel,
// OctoMap or SIREN map of a scenario with `c3to map` without writing code.

#include "commands.hpp"

#include "c3to/error.hpp"
#include "c3to/ground_truth.hpp"
#include "c3to/io.hpp"
#include "c3to/scenario.hpp"
#include "c3to/sensor_sim.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace c3to::app {
namespace {

struct ScanOptions {
  std::string scenario, world, sensor = "lidar", pose, output;
  double max_range = 0.0;  ///< 0: the sensor's default
  double noise = 0.0;
  std::uint64_t seed = 1;
};

/// "x,y,z[,yaw]": metres, yaw in degrees about +z (0 looks along +x).
Pose parse_pose(const std::string& text) {
  std::vector<double> values;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(v)) {
      throw Error("--pose '" + text + "': expected x,y,z[,yaw] (finite numbers: metres, yaw in degrees), got '" +
                  item + "'");
    }
    values.push_back(v);
  }
  if (values.size() != 3 && values.size() != 4) {
    throw Error("--pose '" + text + "': expected x,y,z[,yaw] (3 or 4 numbers), got " + std::to_string(values.size()));
  }
  Pose pose;
  pose.position = Vec3(values[0], values[1], values[2]);
  if (values.size() == 4) pose.orientation = Eigen::AngleAxisd(values[3] * M_PI / 180.0, Vec3::UnitZ());
  return pose;
}

std::string number_text(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", v);
  return text;
}

std::string point_text(const Vec3& v) {
  char text[96];
  std::snprintf(text, sizeof(text), "[%.3f, %.3f, %.3f]", v.x(), v.y(), v.z());
  return text;
}

/// The obstacle of an analytic world nearest to `p`, e.g. "the cylinder at [1.500, 0.150, 2.000]";
/// empty for a mesh or OctoMap, whose parts have no name.
std::string nearest_obstacle(const GroundTruth& truth, const Vec3& p) {
  const auto* analytic = dynamic_cast<const AnalyticGroundTruth*>(&truth);
  if (analytic == nullptr || analytic->world().primitives().empty()) return "";
  const Primitive* nearest = nullptr;
  for (const Primitive& q : analytic->world().primitives())
    if (nearest == nullptr || q.distance(p) < nearest->distance(p)) nearest = &q;
  return std::string("the ") + nearest->type_name() + (nearest->type == Primitive::Type::kPlane ? " through " : " at ") +
         point_text(nearest->centre);
}

/// A sensor inside a solid sees nothing useful (every LiDAR ray misses, every depth pixel lands
/// on the sensor): refused before scanning, like a flight that starts inside an obstacle.
void check_pose_free(const GroundTruth& truth, const std::string& pose_text, const Vec3& p) {
  const double clearance = truth.distance(p);
  if (clearance > 0.0) return;
  char text[64];
  std::snprintf(text, sizeof(text), "%.3f m", clearance);
  const std::string nearest = nearest_obstacle(truth, p);
  throw Error("--pose " + pose_text + ": expected a sensor position in free space, got " + point_text(p) + ", " +
              (clearance < 0.0 ? "inside" : "on the surface of") + " an obstacle (clearance " + text +
              (nearest.empty() ? "" : "; the nearest obstacle is " + nearest) + ")");
}

int run_scan(const ScanOptions& o) {
  if (o.scenario.empty() == o.world.empty()) throw Error("scan: give exactly one of --scenario S.yaml or --world FILE");
  const std::string ext = io::format_extension(o.output);
  if (ext != ".ply" && ext != ".pcd" && ext != ".xyz") {
    throw Error("-o " + o.output + ": expected a .ply, .pcd or .xyz file name, got '" + ext + "'");
  }
  const Pose pose = parse_pose(o.pose);
  check_output_file("-o", o.output);
  GroundTruthPtr truth;
  if (!o.scenario.empty()) {
    // The whole ground truth (its primitives, unmapped ones included, and its ground_truth_file):
    // what a sensor in that world sees, as a flight senses it.
    const Scenario scenario = load_scenario(o.scenario);
    truth = scenario.truth();
  } else {
    truth = load_ground_truth(o.world);
  }
  check_pose_free(*truth, o.pose, pose.position);
  SensorScan scan;
  double min_range = 0.0, max_range = 0.0;
  // The sensor's own check would only say "min_range < max_range", naming no option.
  const auto check_range = [&o](double min, double max) {
    if (!(max > min)) {
      throw Error("--max-range " + number_text(max) + ": expected more than the " + o.sensor + "'s minimum range " +
                  number_text(min) + " m");
    }
  };
  if (o.sensor == "lidar") {
    LidarOptions options;
    if (o.max_range > 0.0) options.max_range = o.max_range;
    options.range_noise_stddev = o.noise;
    options.seed = o.seed;
    check_range(min_range = options.min_range, max_range = options.max_range);
    scan = Lidar(options).capture(*truth, pose);
  } else {
    DepthCameraOptions options;
    if (o.max_range > 0.0) options.max_range = o.max_range;
    options.range_noise_stddev = o.noise;
    options.seed = o.seed;
    check_range(min_range = options.min_range, max_range = options.max_range);
    scan = DepthCamera(options).capture(*truth, pose);
  }
  const Vec3& s = scan.sensor.position;
  std::cout << truth->describe() << "\n"
            << o.sensor << " at [" << s.transpose() << "]: " << scan.rays << " rays, " << scan.cloud.size()
            << " points, " << scan.misses << " misses\n";
  // A cloud of no point is no input for map or info (both refuse it): the scan failed, and no
  // file is written that would say otherwise.
  if (scan.cloud.empty()) {
    std::cout << "no return: no ray hit an obstacle between " << number_text(min_range) << " and "
              << number_text(max_range) << " m (--max-range); wrote nothing to " << o.output << "\n";
    return kJobFailed;
  }
  if (ext == ".ply") {
    io::write_ply(o.output, scan.cloud, io::PlyEncoding::kBinaryLittleEndian);
  } else if (ext == ".pcd") {
    io::write_pcd(o.output, scan.cloud, io::PcdEncoding::kBinary, scan.sensor);
  } else {
    io::write_xyz(o.output, scan.cloud);
  }
  std::cout << "wrote " << o.output << "\nmap it with: c3to map " << o.output
            << " -o MAP --sensor " << s.x() << " " << s.y() << " " << s.z()
            << (ext == ".pcd" ? "  (or without --sensor: the PCD's VIEWPOINT holds the pose)" : "") << "\n";
  return kOk;
}

}  // namespace

Command add_scan_command(CLI::App& app, const GlobalOptions&) {
  auto* cmd = app.add_subcommand("scan", "Simulate a LiDAR or depth camera in a scenario's ground truth; write the cloud");
  auto o = std::make_shared<ScanOptions>();
  cmd->add_option("--scenario", o->scenario, "scenario YAML whose ground truth is scanned: its ground_truth_file, else its world (unmapped obstacles included)");
  cmd->add_option("--world", o->world, "a world YAML, mesh (.obj .stl .dae ...) or OctoMap (.bt .ot) to scan instead");
  cmd->add_option("--sensor", o->sensor, "lidar (a VLP-16: 16 rings, +-15 deg, 1800 steps) or depth (320 x 240, 90 deg)")
      ->check(CLI::IsMember({"lidar", "depth"}))
      ->capture_default_str();
  cmd->add_option("--pose", o->pose, "sensor pose x,y,z[,yaw]: metres, yaw in degrees about +z (0 looks along +x)")
      ->required();
  cmd->add_option("-o,--output", o->output, "cloud to write: .ply (binary), .pcd (binary, VIEWPOINT = the pose) or .xyz")
      ->required();
  cmd->add_option("--max-range", o->max_range, "metres (default: the sensor's, 100 m LiDAR, 10 m depth)")
      ->check(positive_number());
  cmd->add_option("--noise", o->noise, "Gaussian range noise, 1 sigma in metres")
      ->check(number_in(0.0, kMaxRangeNoise, "m", true))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the noise")->check(seed_number())->capture_default_str();
  return [o]() { return run_scan(*o); };
}

}  // namespace c3to::app
