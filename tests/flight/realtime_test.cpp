// A real-time flight: the voxel ESDF maps on its own thread while the vehicle flies, paced to
// wall time, taking off once the map holds the first scan. It reaches the goal past the pole
// without a collision; every plan takes the newest snapshot and says how old the scan behind it
// is; plans still join continuously; the mapping thread's figures add up.

#include "c3to/flight.hpp"
#include "planner_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace c3to {
namespace {

TEST(RealtimeFlight, PlansOnTheNewestSnapshotWithItsAge) {
  Scenario scenario = load_scenario(test::kS1);
  while (scenario.path.waypoints.back().x() > 3.5) scenario.path.waypoints.pop_back();  // past the pole
  const PipelineConfig config = test::pipeline("flight_voxel.yaml");
  FlightOptions o;
  o.realtime = true;
  o.max_time_s = 12.0;
  o.lidar_rate_hz = 5.0;
  const double scan_period = 1.0 / o.lidar_rate_hz;
  const FlightResult f = fly(config, test::registry(), scenario, o);

  // The flight reaches the goal past the pole without a collision: max_time_s leaves room for a
  // mapping thread that lags behind wall time on a loaded machine. A success is a ground-truth
  // success: every flown sample keeps the robot radius of exact clearance.
  std::printf("%s\n", f.summary().c_str());
  EXPECT_EQ(f.status, FlightStatus::kReachedGoal) << to_string(f.status);
  EXPECT_TRUE(f.success);
  EXPECT_EQ(f.collisions, 0);
  EXPECT_GE(f.min_clearance_m, scenario.robot_radius);
  EXPECT_GT(f.plans, 3);
  EXPECT_LE(f.max_velocity_jump_relative, 1e-6);
  EXPECT_LE(f.max_acceleration_jump_relative, 1e-6);

  // Every scan was integrated or dropped (the last one may still have been queued at the end).
  EXPECT_GT(f.scans, 3);
  EXPECT_GE(f.map_update_ms.count, 1);
  EXPECT_LE(f.map_update_ms.count + f.scans_dropped, f.scans);
  EXPECT_GE(f.map_update_ms.count + f.scans_dropped, f.scans - 1);
  EXPECT_EQ(f.training_ms.count, f.map_update_ms.count);

  // The age of each plan's snapshot: the time since a scan no later than the plan, on the scan
  // grid (take-off waits for the first scan, so every plan reflects one); the snapshots only
  // get newer.
  ASSERT_EQ(static_cast<int>(f.plan_log.size()), f.plans);
  ASSERT_EQ(f.snapshot_age_s.count, f.plans);
  double newest_scan = 0.0;
  std::uint64_t revision = 0;
  for (const FlightPlan& p : f.plan_log) {
    EXPECT_GE(p.snapshot_age_s, 0.0) << "t = " << p.t;
    const double scan_t = p.t - p.snapshot_age_s;
    EXPECT_GE(scan_t, newest_scan - 1e-9) << "an older scan than the previous plan's at t = " << p.t;
    EXPECT_NEAR(scan_t / scan_period, std::round(scan_t / scan_period), 1e-6) << "t = " << p.t;
    newest_scan = scan_t;
    EXPECT_GE(p.field_revision, revision) << "t = " << p.t;
    revision = p.field_revision;
  }
  EXPECT_GT(revision, f.plan_log.front().field_revision);  // the map grew while the vehicle flew
  EXPECT_GE(f.snapshot_age_s.max, f.snapshot_age_s.median);
}

}  // namespace
}  // namespace c3to
