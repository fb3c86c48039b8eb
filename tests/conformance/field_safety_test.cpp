// Planning on every field, under every unknown_space value: a start inside an obstacle is
// start_in_collision, and a trajectory through an obstacle is never reported as a success
// (checked against the exact geometry). The fields are those of the conformance suites
// (field_conformance_test.cpp), plus maps built from a scan of the S1 scenario.

#include "plugin_fixture.hpp"
#include "temp_dir.hpp"

#include <c3to/builtin.hpp>
#include <c3to/pipeline.hpp>
#include <c3to/planner.hpp>
#include <c3to/scenario.hpp>
#include <c3to/testing/field_conformance.hpp>

#include <gtest/gtest.h>

#include <octomap/OcTree.h>

#include <cmath>
#include <cstdio>

c3to::testing::ConformanceSuite& AnalyticFieldConformance_conformance_suite();
c3to::testing::ConformanceSuite& MeshFieldConformance_conformance_suite();
c3to::testing::ConformanceSuite& VoxelEsdfFieldConformance_conformance_suite();
c3to::testing::ConformanceSuite& OctomapFieldConformance_conformance_suite();
#ifdef C3TO_HAVE_SIREN
c3to::testing::ConformanceSuite& SirenFieldConformance_conformance_suite();
#endif

namespace {

using namespace c3to;
namespace conf = c3to::testing;

const std::string kExamples = std::string(C3TO_SOURCE_DIR) + "/examples/";

struct FieldCase {
  const char* name;
  conf::ConformanceSuite& (*suite)();
  /// How deep inside the sphere's observed face the start lies: within the first voxel for the
  /// maps (deeper, the inside was never observed, which under unknown_space: free is free), and
  /// deeper than the small network's accuracy for the SIREN.
  double start_depth;
};

std::vector<FieldCase> field_cases() {
  return {{"analytic_field", AnalyticFieldConformance_conformance_suite, 0.02},
          {"mesh_field", MeshFieldConformance_conformance_suite, 0.02},
          {"voxel_esdf_field", VoxelEsdfFieldConformance_conformance_suite, 0.02},
          {"octomap_field", OctomapFieldConformance_conformance_suite, 0.02},
#ifdef C3TO_HAVE_SIREN
          {"siren_field", SirenFieldConformance_conformance_suite, 0.4},
#endif
  };
}

std::vector<std::string> policies(const conf::ConformanceSuite& suite) {
  if (suite.contract().has_unknown_space) return {"occupied", "free", "fixed"};
  return {"free"};
}

/// The Ceres example pipeline (its own field entry is not used: plan() takes the field).
const PipelineConfig& planner_config() {
  static const PipelineConfig config = [] {
    return load_pipeline(kExamples + "pipelines/ceres.yaml", default_registry());
  }();
  return config;
}

Planner& planner() {
  static Planner p(planner_config(), default_registry());
  return p;
}

/// Exact clearance of the flown trajectory, densely sampled.
double true_clearance(const PlanResult& r, const World& truth) {
  return measure(r.sample(2000), r.goal.goal, AnalyticGroundTruth(truth)).min_clearance_m;
}

// The sphere of the standard world: centre (2, 0, 1), radius 0.45; its face towards the sensors
// is at x = 1.55.
constexpr double kSphereFaceX = 1.55;

TEST(FieldSafety, AStartInsideAnObstacleIsStartInCollision) {
  GlobalPath path;
  for (double x = 0.0; x <= 3.3; x += 0.25) path.waypoints.emplace_back(x, 0.0, 1.0);
  for (const FieldCase& c : field_cases()) {
    for (const std::string& policy : policies(c.suite())) {
      conf::FieldRequest request;
      request.unknown_space = policy;
      const FieldPtr field = c.suite().field(request)->snapshot();
      const Vec3 start(kSphereFaceX + c.start_depth, 0.0, 1.0);
      const PlanResult r = planner().plan(start, path, *field);
      EXPECT_EQ(r.status, PlanStatus::kStartInCollision)
          << c.name << ", unknown_space " << policy << ": start " << start.transpose() << " (exact "
          << conf::standard_world().truth.distance(start) << " m) reads " << field->distance(start) << " m, status "
          << to_string(r.status);
      EXPECT_FALSE(r.success);
    }
  }
}

TEST(FieldSafety, ATrajectoryThroughAnObstacleIsNeverASuccess) {
  // The global path runs straight through the sphere.
  GlobalPath path;
  for (double x = 0.0; x <= 3.3; x += 0.25) path.waypoints.emplace_back(x, 0.0, 1.0);
  // A success must route around the sphere with the pipeline's robot_radius of exact clearance;
  // some fields must give one (a planner that fails every plan would pass the check vacuously).
  const Vec3 start(0.0, 0.0, 1.0);
  int successes = 0;
  for (const FieldCase& c : field_cases()) {
    for (const std::string& policy : policies(c.suite())) {
      conf::FieldRequest request;
      request.unknown_space = policy;
      const PlanResult r = planner().plan(start, path, *c.suite().field(request)->snapshot());
      if (!r.success) {
        std::printf("%s, unknown_space %s: %s\n", c.name, policy.c_str(), to_string(r.status));
        continue;
      }
      ++successes;
      const double clearance = true_clearance(r, conf::standard_world().truth);
      const double radius = planner_config().robot_radius;
      std::printf("%s, unknown_space %s: %s, exact clearance %.3f m (robot radius %.2f m)\n", c.name, policy.c_str(),
                  to_string(r.status), clearance, radius);
      EXPECT_GE(clearance, radius) << c.name << ", unknown_space " << policy
                                   << ": a successful plan comes closer to the obstacle than the robot radius";
    }
  }
  EXPECT_GE(successes, 1) << "no field gave a successful plan around the sphere: nothing was checked";
}

/// A mapping field of the S1 scenario built from one scan taken at the start: a depth camera's,
/// or a 16-channel LiDAR's (rings 2 degrees apart: most of the pole is never observed).
std::shared_ptr<FieldSource> s1_map(const std::string& plugin, const std::string& policy, const Scenario& s1,
                                    bool lidar) {
  test::ParamList params = {{"unknown_space", policy},
                            {"bounds_min", std::vector<double>{-1.0, -4.0, -0.5}},
                            {"bounds_max", std::vector<double>{9.0, 4.0, 4.0}}};
  params.push_back(plugin == "octomap_field" ? test::ParamList::value_type{"resolution", 0.1}
                                             : test::ParamList::value_type{"voxel_size", 0.1});
  auto field = test::make_field(plugin, plugin, params);
  Pose pose;
  pose.position = s1.start;
  if (lidar) {
    Lidar sensor(LidarOptions{});
    conf::integrate_scans(*field, {sensor.capture(s1.world, pose)});
  } else {
    DepthCameraOptions o;
    o.width = 160;
    o.height = 120;
    DepthCamera camera(o);
    conf::integrate_scans(*field, {camera.capture(s1.world, pose)});
  }
  return field;
}

TEST(FieldSafety, S1OnMapsOfAScanNeverSucceedsThroughThePole) {
  const Scenario s1 = load_scenario(kExamples + "scenarios/s1_corridor_one_obstacle.yaml");
  for (const bool lidar : {false, true}) {
    for (const std::string plugin : {"octomap_field", "voxel_esdf_field"}) {
      for (const std::string policy : {"occupied", "free", "fixed"}) {
        const auto field = s1_map(plugin, policy, s1, lidar);
        const PlanResult r = planner().plan(s1.start, s1.path, *field->snapshot());
        const double clearance = r.success ? true_clearance(r, s1.world) : std::nan("");
        std::printf("S1 %s scan, %s, unknown_space %s: %s, exact clearance %.3f m\n", lidar ? "LiDAR" : "camera",
                    plugin.c_str(), policy.c_str(), to_string(r.status), clearance);
        if (!r.success) continue;
        EXPECT_GE(clearance, 0.0) << "S1 " << plugin << ", unknown_space " << policy
                                  << ": a successful plan passes through the pole";
      }
    }
  }
}

/// An OctoMap of S1's pole as a mapped surface: voxels within half a voxel of the pole's surface
/// occupied, its inside never observed, the space around it observed free.
std::string write_hollow_pole_map(const test::TempDir& dir) {
  octomap::OcTree tree(0.1);
  const Vec3 axis(1.5, 0.15, 0.0);
  const double radius = 0.3;
  for (double x = -0.95; x < 4.0; x += 0.1)
    for (double y = -1.95; y < 2.0; y += 0.1)
      for (double z = 0.05; z < 3.0; z += 0.1) {
        const double r = std::hypot(x - axis.x(), y - axis.y());
        if (r < radius - 0.05) continue;  // inside the pole: never observed
        tree.updateNode(octomap::point3d(float(x), float(y), float(z)), r <= radius + 0.05);
      }
  const std::string path = dir.file("hollow_pole.bt");
  tree.writeBinary(path);
  return path;
}

TEST(FieldSafety, S1ThroughAHollowMappedPoleIsNeverASuccess) {
  const Scenario s1 = load_scenario(kExamples + "scenarios/s1_corridor_one_obstacle.yaml");
  test::TempDir dir;
  const std::string map = write_hollow_pole_map(dir);
  int plans = 0;
  for (const std::string policy : {"occupied", "free", "fixed"}) {
    const auto field = test::make_field("octomap_field", "octomap_field",
                                        {{"map_file", map}, {"unknown_space", policy}, {"max_distance", 2.0}});
    const PlanResult r = planner().plan(s1.start, s1.path, *field->snapshot());
    const double clearance = r.success ? true_clearance(r, s1.world) : std::nan("");
    std::printf("S1 hollow pole, unknown_space %s: %s, exact clearance %.3f m\n", policy.c_str(), to_string(r.status),
                clearance);
    ++plans;
    if (!r.success) continue;
    EXPECT_GE(clearance, 0.0) << "unknown_space " << policy << ": a successful plan passes through the pole";
  }
  EXPECT_EQ(plans, 3);
}

}  // namespace
