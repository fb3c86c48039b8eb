// The real-data check: the Freiburg building 079 corridor that Debian's liboctomap-dev ships
// (0.08 m, about 39 x 15 x 3 m). Loads it into octomap_field, checks clearance along the
// corridor, flies the corridor end to end closed-loop (c3to::fly) with the example pipeline users
// run with `c3to plan`, integrates a scan and updates the EDT incrementally.

#include "plugin_fixture.hpp"

#include <c3to/builtin.hpp>
#include <c3to/flight.hpp>
#include <c3to/io.hpp>
#include <c3to/pipeline.hpp>
#include <c3to/planner.hpp>
#include <c3to/scenario.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

namespace c3to {
namespace {

const char* kGeb079 = "/usr/share/doc/liboctomap-dev/examples/data/geb079.bt";

const std::string kScenario = std::string(C3TO_SOURCE_DIR) + "/examples/scenarios/geb079_corridor.yaml";
const std::string kPipeline = std::string(C3TO_SOURCE_DIR) + "/examples/pipelines/octomap_geb079.yaml";
const std::string kFlightScenario = std::string(C3TO_SOURCE_DIR) + "/examples/scenarios/geb079_flight.yaml";

/// Waypoints every 0.5 m along the corridor's centre line (y = -0.1 m, 1.2 m above the floor at
/// z = -0.04), from its west end (x = -5) to its east end (x = 27): the example scenario's path.
GlobalPath geb079_corridor_path() { return load_scenario(kScenario).path; }

TEST(Geb079, LoadsAndHasClearanceAlongTheCorridor) {
  ASSERT_TRUE(std::filesystem::exists(kGeb079)) << kGeb079 << " is missing: scripts/install-deps.sh installs liboctomap-dev";
  const auto start = std::chrono::steady_clock::now();
  // The scan leaves small unobserved holes inside the corridor; as obstacles they would cut the
  // clearance in half, so this check treats unknown space as free (as DynamicEDT3D's example does).
  auto field = test::make_field("octomap_field", "octomap_field",
                                {{"map_file", std::string(kGeb079)}, {"max_distance", 2.0}, {"unknown_space", std::string("free")}});
  const double build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  const FieldPtr snap = field->snapshot();
  ASSERT_NE(snap, nullptr);
  std::printf("geb079: %s\ngeb079: load + EDT %.0f ms, memory %.1f MiB\n", snap->describe().c_str(), build_ms,
              field->memory_bytes() / 1048576.0);
  // The map's box grown by max_distance on every side.
  const Aabb b = snap->bounds();
  EXPECT_NEAR(b.size().x(), 39.0 + 4.0, 0.5);
  EXPECT_NEAR(b.size().y(), 15.0 + 4.0, 0.5);

  // On the centre line the clearance stays above a small drone's radius; across the corridor
  // the walls come within 0.3 m (the field sees them), and most of the line was observed.
  const GlobalPath path = geb079_corridor_path();
  Points line(3, static_cast<Eigen::Index>(path.waypoints.size()));
  for (std::size_t i = 0; i < path.waypoints.size(); ++i) line.col(static_cast<Eigen::Index>(i)) = path.waypoints[i];
  FieldSamples centre;
  snap->evaluate(line, centre, true);
  const double observed = std::count(centre.status.begin(), centre.status.end(), PointStatus::kObserved);
  Eigen::Index tightest = 0;
  centre.distance.minCoeff(&tightest);
  std::printf("geb079: centre-line clearance min %.2f m (at x = %.1f), mean %.2f m over %zu waypoints, %.0f%% observed\n",
              centre.distance.minCoeff(), line(0, tightest), centre.distance.mean(), path.waypoints.size(),
              100.0 * observed / line.cols());
  EXPECT_GT(centre.distance.minCoeff(), 0.3);
  EXPECT_GT(centre.distance.mean(), 0.8);
  EXPECT_GT(observed / line.cols(), 0.7);
  for (const Vec3& w : path.waypoints) {
    Points across(3, 41);
    for (int k = 0; k < 41; ++k) across.col(k) = w + Vec3(0.0, -2.0 + 0.1 * k, 0.0);
    FieldSamples s;
    snap->evaluate(across, s, false);
    EXPECT_LT(s.distance.minCoeff(), 0.3) << "no wall across the corridor at x = " << w.x();
  }
}

// The corridor end to end in the framework's closed loop (c3to::fly: plan from the vehicle's
// state, follow, replan every 0.5 s) on the loaded map: the LiDAR is slowed to one scan at
// take-off, so the planning field stays the loaded OctoMap (with its whole-map EDT), and the
// ground truth is the map's occupied leaves. The closed loop with the LiDAR's scans going into
// the map is examples/bench/real_maps.yaml (docs/flight_results.md).
TEST(Geb079, FliesTheCorridorClosedLoopOnTheLoadedMap) {
  ASSERT_TRUE(std::filesystem::exists(kGeb079)) << kGeb079 << " is missing: scripts/install-deps.sh installs liboctomap-dev";
  PluginRegistry registry;
  open_plugins(registry);
  const PipelineConfig config = load_pipeline(kPipeline, registry);
  const Scenario scenario = load_scenario(kFlightScenario);
  FlightOptions options;
  options.lidar_rate_hz = 1e-3;
  options.max_time_s = 80.0;
  const FlightResult f = fly(config, registry, scenario, options);
  std::printf("geb079 flight: %s\n", f.summary().c_str());
  RecordProperty("plans", f.plans);
  RecordProperty("loop_time_median_ms", std::to_string(f.loop_time_ms.median));
  RecordProperty("loop_time_max_ms", std::to_string(f.loop_time_ms.max));
  RecordProperty("clearance_min_m", std::to_string(f.min_clearance_m));
  RecordProperty("clearance_mean_m", std::to_string(f.mean_clearance_m));
  ASSERT_EQ(f.status, FlightStatus::kReachedGoal) << f.message;
  EXPECT_TRUE(f.success);
  EXPECT_EQ(f.collisions, 0);
  EXPECT_LE(f.scans, 1);
  // The door at x = 11.4 leaves 0.40 m on the loaded map's EDT; the ground truth (the leaves as
  // boxes) must keep the scenario's 0.25 m robot clear everywhere.
  EXPECT_GE(f.min_clearance_m, scenario.robot_radius);
  EXPECT_GT(f.mean_clearance_m, 0.8);
  EXPECT_LT(f.distance_m, 1.2 * (scenario.path.waypoints.back() - scenario.start).norm());
}

TEST(Geb079, IntegratesTheShippedScanIncrementally) {
  const std::string scan_file = "/usr/share/doc/liboctomap-dev/examples/data/scan.dat.bz2";
  ASSERT_TRUE(std::filesystem::exists(scan_file));
  const PointCloud scan = io::read_point_cloud(scan_file);
  auto field = test::make_field("octomap_field", "octomap_field",
                                {{"map_file", std::string(kGeb079)}, {"bounds_min", test::vec(-8, -7.5, -0.3)},
                                 {"bounds_max", test::vec(30.9, 7.4, 2.8)}, {"max_range", 10.0}});
  const std::uint64_t before = field->snapshot()->revision();
  // scan.dat is a scan taken in the corridor with the sensor at the origin.
  const IntegrationReport r = field->map_updater()->integrate(scan, Pose{});
  std::printf("geb079: integrated %zu points (%zu beyond range) in %.0f ms\n%s\n", r.points_used, r.points_rejected_too_far,
              r.time_ms, field->snapshot()->describe().c_str());
  EXPECT_GT(field->snapshot()->revision(), before);
  EXPECT_GT(r.points_used, 50000u);
}

}  // namespace
}  // namespace c3to
