// The paper's design in a closed-loop flight: siren_field trained online from its voxel teacher
// (examples/pipelines/flight_siren_voxel.yaml), starting from the surveyed prior map of S1 and
// discovering the unmapped pole in flight. Lock-step: the flight reaches the goal past the pole
// with the ground-truth clearance above the robot radius. Real time: training runs on its own
// thread while the planner takes the newest snapshot, whose age each plan reports.

#include "c3to/builtin.hpp"
#include "c3to/flight.hpp"
#include "c3to/pipeline.hpp"
#include "c3to/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace c3to {
namespace {

const std::string kExamples = std::string(C3TO_SOURCE_DIR) + "/examples/";

Scenario s1_to_past_the_pole() {
  Scenario s = load_scenario(kExamples + "scenarios/s1_corridor_one_obstacle.yaml");
  while (s.path.waypoints.back().x() > 3.5) s.path.waypoints.pop_back();  // the pole stands at x = 1.5 m
  return s;
}

PipelineConfig siren_pipeline() { return load_pipeline(kExamples + "pipelines/flight_siren_voxel.yaml", default_registry()); }

TEST(SirenFlight, FromThePriorMapPastTheUnmappedPole) {
  const Scenario scenario = s1_to_past_the_pole();
  FlightOptions o;
  o.max_time_s = 15.0;
  o.prior_survey_spacing_m = 2.0;
  const FlightResult f = fly(siren_pipeline(), default_registry(), scenario, o);
  ASSERT_TRUE(f.success) << f.summary();
  EXPECT_EQ(f.collisions, 0);
  EXPECT_GE(f.min_clearance_m, scenario.robot_radius);
  EXPECT_EQ(f.survey_scans, 3);  // x = 0, 2 and 3.5 m
  EXPECT_LE(f.max_velocity_jump_relative, 1e-6);
  EXPECT_LE(f.max_acceleration_jump_relative, 1e-6);
  // The network was trained at every scan (the training figures are per scan).
  EXPECT_EQ(f.training_ms.count, f.scans);
  // Where the vehicle planned to go, the network is within half a metre of the truth (it
  // learns the pole in flight, so early plans see it blurred).
  for (const FlightPlan& p : f.plan_log) {
    if (p.result.success) {
      EXPECT_LT(p.field_error_max_m, 0.5) << "t = " << p.t;
    }
  }
}

TEST(SirenFlight, RealtimeTrainsWhileThePlannerFlies) {
  const Scenario scenario = s1_to_past_the_pole();
  FlightOptions o;
  o.realtime = true;
  o.max_time_s = 3.0;  // the hand-over, not the goal
  o.lidar_rate_hz = 5.0;
  const double scan_period = 1.0 / o.lidar_rate_hz;
  const FlightResult f = fly(siren_pipeline(), default_registry(), scenario, o);
  std::printf("%s\n", f.summary().c_str());
  // Three seconds take the vehicle towards the pole, not past it: the flight ends at the time
  // limit, never in a collision, with the ground-truth clearance kept and plans that succeeded.
  EXPECT_EQ(f.status, FlightStatus::kTimeLimit) << to_string(f.status);
  EXPECT_EQ(f.collisions, 0);
  EXPECT_GE(f.min_clearance_m, scenario.robot_radius);
  int successful_plans = 0;
  for (const FlightPlan& p : f.plan_log) successful_plans += p.result.success ? 1 : 0;
  EXPECT_GE(successful_plans, 1);
  EXPECT_EQ(successful_plans, f.plans - f.plans_failed);
  EXPECT_GT(f.plans, 1);
  EXPECT_GE(f.map_update_ms.count, 1);
  EXPECT_LE(f.map_update_ms.count + f.scans_dropped, f.scans);
  EXPECT_LE(f.max_velocity_jump_relative, 1e-6);
  EXPECT_LE(f.max_acceleration_jump_relative, 1e-6);
  double newest_scan = 0.0;
  std::uint64_t revision = 0;
  for (const FlightPlan& p : f.plan_log) {
    const double scan_t = p.t - p.snapshot_age_s;  // take-off waited for the first trained round
    EXPECT_GE(p.snapshot_age_s, 0.0) << "t = " << p.t;
    EXPECT_GE(scan_t, newest_scan - 1e-9) << "t = " << p.t;
    EXPECT_NEAR(scan_t / scan_period, std::round(scan_t / scan_period), 1e-6) << "t = " << p.t;
    EXPECT_GE(p.field_revision, revision) << "t = " << p.t;
    EXPECT_GE(p.field_revision, 1u) << "planned on the untrained network at t = " << p.t;
    newest_scan = scan_t;
    revision = p.field_revision;
  }
}

}  // namespace
}  // namespace c3to
