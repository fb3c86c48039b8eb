// Closed-loop flights on the analytic and voxel fields: success means the goal without a
// ground-truth collision; a flight that hits an obstacle is a collision, never a success; a
// lock-step flight is deterministic for a seed; plans join continuously; failed plans brake.

#include "c3to/flight.hpp"
#include "planner_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace c3to {
namespace {

std::string temp_file(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("c3to_flight_test_" + name)).string();
}

FlightOptions quick() {
  FlightOptions o;
  o.max_time_s = 30.0;
  o.lidar.horizontal_samples = 360;  // a sparser LiDAR keeps the voxel flights to seconds
  return o;
}

TEST(Flight, S1OnTheAnalyticFieldReachesTheGoalContinuously) {
  const Scenario scenario = load_scenario(test::kS1);
  const PipelineConfig config = test::pipeline("ceres.yaml", test::kS1);
  const FlightResult f = fly(config, test::registry(), scenario, quick());
  ASSERT_TRUE(f.success) << f.summary();
  EXPECT_EQ(f.status, FlightStatus::kReachedGoal);
  EXPECT_EQ(f.collisions, 0);
  EXPECT_GE(f.min_clearance_m, scenario.robot_radius);
  EXPECT_GT(f.plans, 5);
  EXPECT_EQ(f.plans_failed, 0);
  EXPECT_LE(f.max_velocity_jump_relative, 1e-6);
  EXPECT_LE(f.max_acceleration_jump_relative, 1e-6);
  EXPECT_GT(f.distance_m, 9.0);
  // The flown samples are within the time limits and end at the goal.
  EXPECT_LT((f.samples.back().state.position - scenario.path.waypoints.back()).norm(), 0.3 + 1e-9);
  // The outputs a person reads.
  const std::string dir = temp_file("s1_analytic");
  write_flight_outputs(f, scenario, dir);
  for (const char* file : {"flight.json", "flight.csv", "plans.jsonl", "world.json", "report.md"}) {
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(dir) / file)) << file;
  }
}

// The planning field lacks the pole (it holds only the prior map): the vehicle flies into it, and
// the flight says collision.
TEST(Flight, HittingAnObstacleIsACollisionNeverASuccess) {
  const Scenario scenario = load_scenario(test::kS1);
  const std::string prior = temp_file("prior.yaml");
  save_world_file(scenario.world.prior_map(), prior);
  const PipelineConfig config = test::pipeline("ceres.yaml", prior);
  const FlightResult f = fly(config, test::registry(), scenario, quick());
  EXPECT_FALSE(f.success);
  EXPECT_EQ(f.status, FlightStatus::kCollision) << f.summary();
  EXPECT_GE(f.collisions, 1);
  EXPECT_LT(f.min_clearance_m, scenario.robot_radius);
}

// Every plan fails (no goal is safe enough): the vehicle brakes from its start velocity within
// the deceleration, stops, and the flight ends as no progress, counted.
TEST(Flight, FailedPlansBrake) {
  Scenario scenario = load_scenario(test::kS1);
  scenario.start_velocity = Vec3(1.0, 0.0, 0.0);
  PipelineConfig config = test::pipeline("ceres.yaml", test::kS1);
  config.goal_selector.params.set("min_clearance", 3.0);  // the corridor never offers 3 m
  FlightOptions o = quick();
  o.stall_time_s = 3.0;
  const FlightResult f = fly(config, test::registry(), scenario, o);
  EXPECT_FALSE(f.success);
  EXPECT_EQ(f.status, FlightStatus::kNoProgress) << f.summary();
  EXPECT_EQ(f.plans_failed, f.plans);
  EXPECT_EQ(f.brakes, 1);
  EXPECT_LE(f.max_acceleration, o.braking_deceleration + 1e-9);
  EXPECT_EQ(f.samples.back().state.velocity, Vec3::Zero());
  // Braking distance v^2 / (2 a) from the start along +x.
  EXPECT_NEAR(f.samples.back().state.position.x(), 1.0 / (2.0 * o.braking_deceleration), 1e-9);
}

// The voxel ESDF built from the LiDAR in flight discovers the unmapped pole; two flights with the
// same seed (noisy LiDAR) are identical, another seed differs.
TEST(Flight, VoxelFlightDiscoversThePoleAndIsDeterministic) {
  const Scenario scenario = load_scenario(test::kS1);
  const PipelineConfig config = test::pipeline("flight_voxel.yaml", test::kS1);
  FlightOptions o = quick();
  o.lidar.range_noise_stddev = 0.01;
  o.max_time_s = 15.0;
  const FlightResult a = fly(config, test::registry(), scenario, o);
  ASSERT_TRUE(a.success) << a.summary();
  EXPECT_EQ(a.collisions, 0);
  EXPECT_GT(a.scans, 10);
  EXPECT_LE(a.max_velocity_jump_relative, 1e-6);
  const FlightResult b = fly(config, test::registry(), scenario, o);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    ASSERT_EQ(a.samples[i].state.position, b.samples[i].state.position) << "step " << i;
  }
  o.seed = 2;
  const FlightResult c = fly(config, test::registry(), scenario, o);
  bool differs = c.samples.size() != a.samples.size();
  for (std::size_t i = 0; !differs && i < a.samples.size(); ++i) differs = a.samples[i].state.position != c.samples[i].state.position;
  EXPECT_TRUE(differs);
}

TEST(Flight, BadOptionsAreErrors) {
  const Scenario scenario = load_scenario(test::kS1);
  const PipelineConfig config = test::pipeline("ceres.yaml", test::kS1);
  FlightOptions o;
  o.step_s = 0.0;
  EXPECT_THROW(fly(config, test::registry(), scenario, o), Error);
  Scenario empty = scenario;
  empty.path.waypoints.clear();
  EXPECT_THROW(fly(config, test::registry(), empty, FlightOptions{}), Error);
}

}  // namespace
}  // namespace c3to
