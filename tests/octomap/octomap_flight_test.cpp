// A closed-loop flight (c3to::fly) with an OctoMap as the ground truth and as the prior map,
// octomap_field serving a rolling EDT box around the vehicle: the suite's small version of the
// geb079 flight (docs/flight.md). The map is generated here: a corridor with walls, floor and
// ceiling, and a block that narrows it.

#include "temp_dir.hpp"

#include <c3to/builtin.hpp>
#include <c3to/error.hpp>
#include <c3to/flight.hpp>
#include <c3to/pipeline.hpp>
#include <c3to/scenario.hpp>

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <string>

namespace c3to {
namespace {

/// The corridor: x in [0, 12], free for |y| < 1.5 and 0.2 < z < 2.8, solid around it, and a
/// block x in [5.5, 6.5], y in [-1.5, -0.2] from floor to ceiling.
std::string write_corridor(const test::TempDir& dir) {
  const double res = 0.1;
  octomap::OcTree tree(res);
  const Aabb block{Vec3(5.5, -1.5, 0.0), Vec3(6.5, -0.2, 3.0)};
  for (double z = 0.5 * res; z < 3.0; z += res)
    for (double y = -1.8 + 0.5 * res; y < 1.8; y += res)
      for (double x = 0.5 * res; x < 12.0; x += res) {
        const bool solid = std::abs(y) > 1.5 || z < 0.2 || z > 2.8 || block.contains(Vec3(x, y, z));
        tree.updateNode(octomap::point3d(float(x), float(y), float(z)), solid, true);
      }
  tree.updateInnerOccupancy();
  const std::string path = dir.file("corridor.bt");
  EXPECT_TRUE(tree.writeBinary(path));
  return path;
}

const char* kPipeline = R"(
field:
  plugin: octomap_field
  params: {map_file: MAP, max_distance: 1.0, unknown_space: free, rolling_margin: 0.5, max_range: 5.0}
trajectory: {plugin: quintic_polynomial}
goal_selector: {plugin: furthest_safe_waypoint, params: {min_clearance: 0.2}}
local_window: {size: [4.0, 4.0, 3.0]}
robot_radius: 0.35
unknown_is_free: true
stages:
  - name: initial
    solver: {plugin: ceres, params: {max_iterations: 50, linear_solver: dense_normal_cholesky}}
    costs:
      - {term: waypoint_fit, weight: 10}
      - {term: coefficient_smoothness, weight: 1}
  - name: main
    solver: {plugin: ceres, params: {max_iterations: 50, linear_solver: dense_normal_cholesky}}
    costs:
      - {term: path_length, weight: 1, samples: 5}
      - {term: esdf_barrier, weight: 3, alpha: 4, sigma: 1.0, spacing: 0.25}
      - {term: coefficient_smoothness, weight: 0.1}
      - {term: goal, weight: 10000}
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  return text.replace(text.find(from), from.size(), to);
}

TEST(OctomapFlight, FliesAGeneratedOctomapWithARollingEdtBox) {
  test::TempDir dir;
  const std::string map = write_corridor(dir);
  const Scenario scenario = load_scenario(dir.write("corridor.yaml", R"(
name: generated_corridor
start: [1.0, 0.5, 1.5]
global_path: [[1.0, 0.5, 1.5], [1.5, 0.5, 1.5], [2.0, 0.5, 1.5], [2.5, 0.5, 1.5], [3.0, 0.5, 1.5], [3.5, 0.5, 1.5], [4.0, 0.5, 1.5], [4.5, 0.5, 1.5], [5.0, 0.5, 1.5], [5.5, 0.5, 1.5], [6.0, 0.5, 1.5], [6.5, 0.5, 1.5], [7.0, 0.5, 1.5], [7.5, 0.5, 1.5], [8.0, 0.5, 1.5], [8.5, 0.5, 1.5], [9.0, 0.5, 1.5], [9.5, 0.5, 1.5], [10.0, 0.5, 1.5], [10.5, 0.5, 1.5], [11.0, 0.5, 1.5]]
ground_truth_file: corridor.bt
robot_radius: 0.25
world: []
)"));
  ASSERT_NE(scenario.file_truth, nullptr);
  // The global path passes the block 0.7 m away: the ground truth says so, the (empty) world
  // does not. Exact to OctoMap's float coordinates (1.2e-8 off under -O1, 0 at -O3).
  EXPECT_NEAR(scenario.file_truth->distance(Vec3(6.0, 0.5, 1.5)), 0.7, 1e-6);

  PluginRegistry registry;
  registry.load_search_path();
  register_builtin_classes(registry);
  const PipelineConfig config = parse_pipeline(replace(kPipeline, "MAP", map), "corridor pipeline", registry);
  FlightOptions options;
  options.max_time_s = 40.0;
  const FlightResult flight = fly(config, registry, scenario, options);
  std::printf("%s", flight.summary().c_str());
  EXPECT_TRUE(flight.success) << flight.message;
  EXPECT_EQ(flight.status, FlightStatus::kReachedGoal) << flight.message;
  EXPECT_EQ(flight.collisions, 0);
  // Clearance against the OctoMap's boxes: past the block with the robot radius to spare.
  EXPECT_GE(flight.min_clearance_m, scenario.robot_radius);
  EXPECT_LT(flight.min_clearance_m, 1.0) << "the flight never came near the block";
  // The box moved with the vehicle: 10 m with 0.5 m of slack moves it several times (each move
  // a rebuild, slower than the containment checks that make up the median).
  ASSERT_GT(flight.region_update_ms.count, flight.plans);
  EXPECT_GT(flight.region_update_ms.max, 10.0 * flight.region_update_ms.median);
  std::uint64_t revisions = 0, last = 0;
  for (const FlightPlan& p : flight.plan_log) {
    if (p.field_revision != last) ++revisions;
    last = p.field_revision;
  }
  EXPECT_GT(revisions, 3u);
}

/// The S1 corridor (examples/scenarios/s1_corridor_one_obstacle.yaml) moved by `offset`.
std::string shifted_s1(const Vec3& offset) {
  auto at = [&](double x, double y, double z) {
    const Vec3 p = Vec3(x, y, z) + offset;
    return "[" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " + std::to_string(p.z()) + "]";
  };
  std::string path;
  for (double x : {0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 5.0, 6.0, 8.0, 10.0}) {
    path += (path.empty() ? "" : ", ") + at(x, 0.0, 1.5);
  }
  return "name: s1_moved\nstart: " + at(0.0, 0.0, 1.5) + "\nglobal_path: [" + path + "]\nworld:\n" +
         "  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}\n" +
         "  - {type: box, centre: " + at(5.0, 3.75, 2.0) + ", size: [14.0, 0.5, 4.0]}\n" +
         "  - {type: box, centre: " + at(5.0, -3.75, 2.0) + ", size: [14.0, 0.5, 4.0]}\n" +
         "  - {type: cylinder, centre: " + at(1.5, 0.15, 2.0) + ", radius: 0.3, height: 4.0, mapped: false}\n";
}

TEST(OctomapFlight, TheShippedPipelineFliesAWorldWhereverItLies) {
  // examples/pipelines/flight_octomap.yaml holds no bounds: its EDT box follows the vehicle, so
  // the S1 corridor 60 m east and 40 m south of where it usually lies flies as S1 does (a box
  // fixed round the usual corridor read all of it `outside`, as free: the pole unseen).
  test::TempDir dir;
  const Scenario scenario = load_scenario(dir.write("s1_moved.yaml", shifted_s1(Vec3(60.0, -40.0, 0.0))));
  PluginRegistry registry;
  registry.load_search_path();
  register_builtin_classes(registry);
  const PipelineConfig config =
      load_pipeline(std::string(C3TO_SOURCE_DIR) + "/examples/pipelines/flight_octomap.yaml", registry);
  FlightOptions options;
  options.max_time_s = 40.0;
  options.lidar.range_noise_stddev = 0.03;
  const FlightResult flight = fly(config, registry, scenario, options);
  std::printf("%s", flight.summary().c_str());
  EXPECT_EQ(flight.status, FlightStatus::kReachedGoal) << flight.message;
  EXPECT_EQ(flight.collisions, 0);
  EXPECT_GE(flight.min_clearance_m, scenario.robot_radius);
  EXPECT_LT(flight.min_clearance_m, 1.5) << "the flight never came near the pole";
  // The field served the vehicle's surroundings all the way: no flown sample fell outside the box.
  int outside = 0;
  for (const FlightSample& s : flight.samples) outside += s.field_status == PointStatus::kOutside ? 1 : 0;
  EXPECT_EQ(outside, 0) << "of " << flight.samples.size() << " flown samples";
  ASSERT_GT(flight.region_update_ms.count, flight.plans);
  EXPECT_GT(flight.region_update_ms.max, 10.0 * flight.region_update_ms.median) << "the box never moved";
}

TEST(OctomapFlight, AScenarioGroundTruthFileThatCannotBeReadNamesTheFileAndKey) {
  test::TempDir dir;
  const std::string path = dir.write("bad.yaml", "name: bad\nstart: [0, 0, 0]\nglobal_path: [[1, 0, 0]]\n"
                                                 "ground_truth_file: missing.bt\nworld: []\n");
  try {
    load_scenario(path);
    ADD_FAILURE() << "a missing ground_truth_file was accepted";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path + ":4"), std::string::npos) << what;
    EXPECT_NE(what.find("ground_truth_file"), std::string::npos) << what;
    EXPECT_NE(what.find("missing.bt"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace c3to
