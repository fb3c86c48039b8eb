// Closed-loop flights on the analytic and voxel fields: success means the goal without a
// ground-truth collision; a flight that hits an obstacle is a collision, never a success; a
// lock-step flight is deterministic for a seed; plans join continuously; failed plans brake.

#include "c3to/flight.hpp"
#include "c3to/flight_replanner.hpp"
#include "planner_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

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
  const PipelineConfig config = test::pipeline("flight_analytic.yaml", test::kS1);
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
  // The flown samples keep within v_max and a_max: every plan's time scale respects them.
  EXPECT_EQ(f.dynamic_limit_violations, 0);
  EXPECT_LE(f.max_acceleration, f.a_max * (1.0 + 1e-6));
  // The flown samples end at the goal.
  EXPECT_LT((f.samples.back().state.position - scenario.path.waypoints.back()).norm(), 0.3 + 1e-9);
  // The outputs a person reads.
  const std::string dir = temp_file("s1_analytic");
  write_flight_outputs(f, scenario, dir);
  for (const char* file : {"flight.json", "flight.csv", "plans.jsonl", "world.json", "report.md"}) {
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(dir) / file)) << file;
  }
}

// S2's unmapped obstacle below the path makes the goal selector step back to a goal 0.7 m
// ahead: the vehicle must still make way (it used to hover there, every plan `ok`, each barely
// moving before a sprint at its end), within the dynamic limits.
TEST(Flight, S2OnTheAnalyticFieldMakesWayPastTheSteppedBackGoal) {
  const Scenario scenario = load_scenario(test::kS2);
  const PipelineConfig config = test::pipeline("flight_analytic.yaml", test::kS2);
  const FlightResult f = fly(config, test::registry(), scenario, quick());
  ASSERT_TRUE(f.success) << f.summary();
  EXPECT_EQ(f.collisions, 0);
  EXPECT_EQ(f.dynamic_limit_violations, 0);
  EXPECT_LE(f.max_velocity, f.v_max * (1.0 + 1e-6));
}

// A vehicle launched above v_max breaks the limit on its first flown samples: even when it
// reaches the goal, the flight is not a success and says why.
TEST(Flight, FlownSamplesAboveTheLimitsAreNoSuccess) {
  Scenario scenario = load_scenario(test::kS1);
  scenario.start_velocity = Vec3(-2.5, 0.0, 0.0);  // v_max is 2 m/s; braking backwards, away from the pole
  const PipelineConfig config = test::pipeline("flight_analytic.yaml", test::kS1);
  const FlightResult f = fly(config, test::registry(), scenario, quick());
  EXPECT_FALSE(f.success) << f.summary();
  EXPECT_GT(f.dynamic_limit_violations, 0);
  EXPECT_GT(f.max_velocity, f.v_max);
  EXPECT_EQ(f.status, FlightStatus::kDynamicLimits) << f.summary();
  EXPECT_NE(f.message.find("break the dynamic limits"), std::string::npos) << f.message;
}

// A scenario with only a goal: the global planner plans on the prior map (no pole: a straight
// path through it), the map (here the exact field) shows the pole on the path, the path is
// replanned around it and the vehicle reaches the goal.
TEST(Flight, GoalOnlyScenarioPlansAndReplansTheGlobalPath) {
  const std::string file = test::example("scenarios/s1_goal_only.yaml");
  const Scenario scenario = load_scenario(file);
  ASSERT_TRUE(scenario.goal_only);
  EXPECT_TRUE(scenario.path.waypoints.empty());
  const PipelineConfig config = test::pipeline("flight_analytic.yaml", file);
  const FlightResult f = fly(config, test::registry(), scenario, quick());
  ASSERT_TRUE(f.success) << f.summary();
  EXPECT_EQ(f.collisions, 0);
  EXPECT_GE(f.global_plans, 2) << "the prior map's path crosses the pole: it must have been replanned";
  EXPECT_EQ(f.global_plan_failures, 0);
  ASSERT_GE(f.global_path.waypoints.size(), 2u);
  EXPECT_LT((f.global_path.waypoints.back() - scenario.goal).norm(), 1e-9);
  // The last path keeps the planner's clearance from the pole.
  for (const Vec3& w : f.global_path.waypoints) EXPECT_GE(scenario.world.distance(w), 0.3) << w.transpose();

  // Without a global_planner in the pipeline a goal-only scenario is an error naming both files.
  PipelineConfig none = config;
  none.global_planner.reset();
  try {
    fly(none, test::registry(), scenario, quick());
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("s1_goal_only.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("global_planner"), std::string::npos) << e.what();
  }
  // A goal inside an obstacle is an error naming it, before any planning.
  Scenario walled = scenario;
  Primitive ball;
  ball.type = Primitive::Type::kSphere;
  ball.centre = scenario.goal;
  ball.radius = 1.0;
  walled.world.add(ball);
  try {
    fly(config, test::registry(), walled, quick());
    ADD_FAILURE() << "a goal inside a ball was flown";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("the goal ["), std::string::npos) << e.what();
  }
}

// The planning field lacks the pole (it holds only the prior map): the vehicle flies into it, and
// the flight says collision.
TEST(Flight, HittingAnObstacleIsACollisionNeverASuccess) {
  const Scenario scenario = load_scenario(test::kS1);
  const std::string prior = temp_file("prior.yaml");
  save_world_file(scenario.world.prior_map(), prior);
  PipelineConfig config = test::pipeline("ceres.yaml");
  config.field.params.set("world_file", prior);  // instead of the scenario's ground truth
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
  config.robot_radius = 3.0;  // the 7 m corridor never offers 3 m: every plan starts in collision
  FlightOptions o = quick();
  o.stall_time_s = 3.0;
  const FlightResult f = fly(config, test::registry(), scenario, o);
  EXPECT_FALSE(f.success);
  EXPECT_EQ(f.status, FlightStatus::kNoProgress) << f.summary();
  EXPECT_EQ(f.plans_failed, f.plans);
  EXPECT_EQ(f.brakes, 1);
  EXPECT_LE(f.max_acceleration, o.braking_deceleration + 1e-9);
  EXPECT_EQ(f.samples.back().state.velocity, Vec3::Zero());
  // Braking distance from the start along +x: v^2 / (2 a) of the constant deceleration, plus
  // v a / (2 j) for the jerk-limited ramps on and off (from a level start, reaching a).
  EXPECT_NEAR(f.samples.back().state.position.x(),
              1.0 / (2.0 * o.braking_deceleration) + o.braking_deceleration / (2.0 * o.braking_jerk), 1e-9);
}

// A wall of three poles across the path: no trajectory to the goal beyond it keeps the clearance
// from rest. With the paper's single plan every plan fails and the vehicle waits before the wall.
// Stuck at rest, it plans to a detour's via point beside the wall (detour_to_via_when_stuck) and
// gets past; with nearer local goals (the default) it gets past without failing a plan at all.
TEST(Flight, AVehicleStuckAtRestBeforeAWallPlansToAViaPointBesideIt) {
  Scenario scenario = load_scenario(test::kS1);
  std::vector<Primitive> world;  // S1's floor and walls, its pole replaced by the wall of poles
  for (const Primitive& p : scenario.world.primitives())
    if (p.type != Primitive::Type::kCylinder) world.push_back(p);
  for (const double y : {-0.6, 0.0, 0.6}) {
    Primitive p;
    p.type = Primitive::Type::kCylinder;
    p.centre = Vec3(1.5, y, 2.0);
    p.radius = 0.25;
    p.height = 4.0;
    world.push_back(p);
  }
  scenario.world = World(world);
  const std::string world_file = temp_file("wall.yaml");
  save_world_file(scenario.world, world_file);
  const PipelineConfig config = test::pipeline("flight_analytic.yaml", world_file);
  auto furthest_x = [](const FlightResult& f) {
    double x = -1e9;
    for (const auto& s : f.samples) x = std::max(x, s.state.position.x());
    return x;
  };
  FlightOptions o = quick();
  o.stall_time_s = 4.0;
  o.detour_to_via_when_stuck = 0;
  o.nearer_goal_attempts = 0;
  o.global_replan_when_stuck = 0;
  const FlightResult waits = fly(config, test::registry(), scenario, o);
  EXPECT_EQ(waits.status, FlightStatus::kNoProgress) << waits.summary();
  EXPECT_EQ(waits.stuck_plans, 0);
  EXPECT_LT(furthest_x(waits), 1.0);

  o.detour_to_via_when_stuck = 2;
  const FlightResult passes = fly(config, test::registry(), scenario, o);
  EXPECT_GE(passes.stuck_plans, 1) << passes.summary();
  EXPECT_GT(furthest_x(passes), 2.0) << passes.summary();
  EXPECT_EQ(passes.collisions, 0);
  EXPECT_GE(passes.min_clearance_m, scenario.robot_radius);

  const FlightResult nearer = fly(config, test::registry(), scenario, quick());
  EXPECT_TRUE(nearer.success) << nearer.summary();
  EXPECT_GE(nearer.nearer_goal_plans, 1) << nearer.summary();
  EXPECT_EQ(nearer.collisions, 0);
  EXPECT_GE(nearer.min_clearance_m, scenario.robot_radius);
}

// A U-turn round the end of a thin wall, 0.5 m from it on either side (robot radius 0.3 m), as
// in a maze: the in-window path runs on behind the wall, and the trajectory to the goal there
// cuts the wall's end. Nearer local goals along the path take the vehicle round it.
TEST(Flight, AUTurnRoundAThinWallIsFlownWithoutCuttingIt) {
  Scenario scenario = load_scenario(test::kS1);
  std::vector<Primitive> world;
  for (const Primitive& p : scenario.world.primitives())
    if (p.type == Primitive::Type::kPlane) world.push_back(p);
  Primitive wall;  // along x from x = -2 to 3, 0.1 m thick at y = 0.55
  wall.type = Primitive::Type::kBox;
  wall.centre = Vec3(0.5, 0.55, 1.5);
  wall.size = Vec3(5.0, 0.1, 3.0);
  world.push_back(wall);
  scenario.world = World(world);
  scenario.path.waypoints.clear();
  auto leg = [&](const Vec3& a, const Vec3& b) {
    const int n = static_cast<int>(std::ceil((b - a).norm() / 0.5));
    for (int i = scenario.path.waypoints.empty() ? 0 : 1; i <= n; ++i)
      scenario.path.waypoints.push_back(a + (b - a) * (static_cast<double>(i) / n));
  };
  const double z = 1.5;
  leg(Vec3(0, 0, z), Vec3(3.5, 0, z));
  leg(Vec3(3.5, 0, z), Vec3(3.5, 1.1, z));
  leg(Vec3(3.5, 1.1, z), Vec3(0.0, 1.1, z));
  scenario.start = scenario.path.waypoints.front();
  scenario.start_velocity = Vec3::Zero();
  for (const Vec3& w : scenario.path.waypoints) ASSERT_GE(scenario.world.distance(w), 0.45) << w.transpose();
  const std::string world_file = temp_file("uturn.yaml");
  save_world_file(scenario.world, world_file);
  const PipelineConfig config = test::pipeline("flight_analytic.yaml", world_file);

  const FlightResult f = fly(config, test::registry(), scenario, quick());
  ASSERT_TRUE(f.success) << f.summary();
  EXPECT_EQ(f.collisions, 0);
  EXPECT_GE(f.min_clearance_m, scenario.robot_radius);
  EXPECT_GT(f.distance_m, 7.0);
  EXPECT_GE(f.nearer_goal_plans, 1) << f.summary();
  // The paper's single plan: the trajectory to the in-window goal behind the wall cuts its end
  // at every plan, and the vehicle hovers before it.
  FlightOptions paper = quick();
  paper.nearer_goal_attempts = 0;
  const FlightResult single = fly(config, test::registry(), scenario, paper);
  EXPECT_EQ(single.status, FlightStatus::kNoProgress) << single.summary();
  EXPECT_GT(single.plans_failed, 5);
}

// The guard field vetoes a trajectory its planning field reads safe: the planning field's world
// has only the floor, the guard's a pole on the straight path. Refused, the plan is tried again
// towards nearer goals, each guarded too: the vehicle flies a short plan that keeps the robot
// radius from the pole, or none at all when the pole stands right before it.
TEST(Flight, TheGuardFieldRefusesATrajectoryThePlanningFieldReadsSafe) {
  Primitive floor;
  floor.type = Primitive::Type::kPlane;
  floor.centre = Vec3::Zero();
  floor.normal = Vec3::UnitZ();
  const std::string open_file = temp_file("guard_open.yaml");
  save_world_file(World({floor}), open_file);
  const PipelineConfig config = test::pipeline("flight_analytic.yaml", open_file);
  const FieldPtr open = create_field(config, test::registry())->snapshot();
  auto guard_with_pole_at = [&](double x) {
    Primitive pole;
    pole.type = Primitive::Type::kCylinder;
    pole.centre = Vec3(x, 0.0, 1.5);
    pole.radius = 0.3;
    pole.height = 3.0;
    const std::string file = temp_file("guard_pole.yaml");
    save_world_file(World({floor, pole}), file);
    return create_field(test::pipeline("flight_analytic.yaml", file), test::registry())->snapshot();
  };
  GlobalPath path;
  for (int i = 0; i <= 8; ++i) path.waypoints.push_back(Vec3(0.5 * i, 0.0, 1.5));
  VehicleState state;
  state.position = path.waypoints.front();

  flight::Replanner replanner(config, test::registry(), PlannerOptions{}, FlightOptions{});
  const flight::Replan unguarded = replanner.plan(state, path, *open, WarmStart{});
  ASSERT_TRUE(unguarded.result.success) << unguarded.result.report();
  EXPECT_EQ(unguarded.guard.vetoes, 0);
  EXPECT_GT(unguarded.result.goal.goal.x(), 2.5);

  const FieldPtr pole_at_2 = guard_with_pole_at(2.0);
  replanner.set_guard(pole_at_2);
  const flight::Replan guarded = replanner.plan(state, path, *open, WarmStart{});
  EXPECT_GE(guarded.guard.vetoes, 1);
  ASSERT_TRUE(guarded.result.success) << guarded.result.message;
  EXPECT_GE(guarded.nearer_goal_attempts, 1);
  EXPECT_LT(guarded.result.goal.goal.x(), 2.0 - 0.3 - config.robot_radius);
  for (const TrajectorySample& s : guarded.result.sample(101)) {
    EXPECT_GE(pole_at_2->distance(s.position), config.robot_radius) << s.position.transpose();
  }

  replanner.set_guard(guard_with_pole_at(0.9));  // 0.3 m before the first waypoint after the start
  const flight::Replan blocked = replanner.plan(state, path, *open, WarmStart{});
  EXPECT_FALSE(blocked.result.success) << blocked.result.message;
  EXPECT_EQ(blocked.result.status, PlanStatus::kInCollision);
  EXPECT_NE(blocked.result.message.find("the guard field"), std::string::npos) << blocked.result.message;
  EXPECT_GE(blocked.guard.vetoes, 1);

  replanner.set_guard(nullptr);
  EXPECT_TRUE(replanner.plan(state, path, *open, WarmStart{}).result.success);
}

// The guard also passes what its planning field misreads: the planning field's world has a wall
// across the path (a network reading a door shut), the guard's only the floor. The trajectory
// the planning field refuses flies, judged by the guard, without it the same plan fails.
TEST(Flight, TheGuardFieldPassesATrajectoryThePlanningFieldReadsTooClose) {
  Primitive floor;
  floor.type = Primitive::Type::kPlane;
  floor.centre = Vec3::Zero();
  floor.normal = Vec3::UnitZ();
  Primitive wall;
  wall.type = Primitive::Type::kBox;
  wall.centre = Vec3(2.0, 0.0, 1.5);
  wall.size = Vec3(0.1, 40.0, 20.0);
  const std::string open_file = temp_file("guard_passes_open.yaml");
  const std::string wall_file = temp_file("guard_passes_wall.yaml");
  save_world_file(World({floor}), open_file);
  save_world_file(World({floor, wall}), wall_file);
  const PipelineConfig config = test::pipeline("flight_analytic.yaml", wall_file);
  const FieldPtr misread = create_field(config, test::registry())->snapshot();
  const FieldPtr open = create_field(test::pipeline("flight_analytic.yaml", open_file), test::registry())->snapshot();
  GlobalPath path;
  for (int i = 0; i <= 8; ++i) path.waypoints.push_back(Vec3(0.5 * i, 0.0, 1.5));
  VehicleState state;
  state.position = path.waypoints.front();
  FlightOptions options;
  options.nearer_goal_attempts = 0;

  flight::Replanner replanner(config, test::registry(), PlannerOptions{}, options);
  const flight::Replan alone = replanner.plan(state, path, *misread, WarmStart{});
  EXPECT_FALSE(alone.result.success) << alone.result.report();

  replanner.set_guard(open);
  const flight::Replan judged = replanner.plan(state, path, *misread, WarmStart{});
  ASSERT_TRUE(judged.result.success) << judged.result.report();
  EXPECT_EQ(judged.guard.passes, 1);
  EXPECT_EQ(judged.guard.vetoes, 0);
  EXPECT_FALSE(judged.result.validation.planning_field_clearance_met);
  EXPECT_EQ(judged.result.validation.judged_samples, judged.result.validation.samples);
  EXPECT_GT(judged.result.goal.goal.x(), 2.5);
}

// A given path straight through a wall across the corridor, whose only opening is beside the far
// wall: the local planner stops before the wall (its goals step back along the path) and no
// detour reaches 2 m across. Stuck, the vehicle has the pipeline's global planner plan a new path
// from where it is, through the opening; without that rule the flight stalls.
TEST(Flight, AVehicleStuckBeforeAWallAcrossItsPathGetsANewGlobalPath) {
  Scenario scenario = load_scenario(test::kS1);
  std::vector<Primitive> world;
  for (const Primitive& p : scenario.world.primitives())
    if (p.type != Primitive::Type::kCylinder) world.push_back(p);  // floor and corridor walls
  Primitive wall;  // across the corridor at x = 4, open from y = 2 to the left wall's face (3.5)
  wall.type = Primitive::Type::kBox;
  wall.centre = Vec3(4.0, -0.75, 2.0);
  wall.size = Vec3(0.2, 5.5, 4.0);
  world.push_back(wall);
  scenario.world = World(world);
  const std::string world_file = temp_file("wall_across.yaml");
  save_world_file(scenario.world, world_file);
  const PipelineConfig config = test::pipeline("flight_analytic.yaml", world_file);
  ASSERT_TRUE(config.global_planner);

  FlightOptions stays = quick();
  stays.global_replan_when_stuck = 0;
  const FlightResult stalled = fly(config, test::registry(), scenario, stays);
  EXPECT_FALSE(stalled.success) << stalled.summary();
  EXPECT_EQ(stalled.stuck_global_replans, 0);

  const FlightResult f = fly(config, test::registry(), scenario, quick());
  ASSERT_TRUE(f.success) << f.summary();
  EXPECT_GE(f.stuck_global_replans, 1);
  EXPECT_EQ(f.collisions, 0);
  EXPECT_GE(f.min_clearance_m, scenario.robot_radius);
  // It went through the opening.
  double widest_y = -1e9;
  for (const FlightSample& sample : f.samples) widest_y = std::max(widest_y, sample.state.position.y());
  EXPECT_GT(widest_y, 2.0);
}

// A mission that loops out and back to near its start: the straight-line distance to the goal
// grows for longer than the stall time on the way out, which the old rule called oscillation.
// Progress along the path counts the whole loop as progress.
TEST(Flight, ALoopMissionIsProgressAllTheWay) {
  Scenario scenario = load_scenario(test::kS1);
  std::vector<Primitive> world;
  for (const Primitive& p : scenario.world.primitives())
    if (p.type == Primitive::Type::kPlane) world.push_back(p);
  scenario.world = World(world);
  scenario.path.waypoints.clear();
  const double z = 1.5;
  const std::vector<Vec3> corners{Vec3(0, 0, z), Vec3(12, 0, z), Vec3(12, 3, z), Vec3(1, 3, z)};
  for (std::size_t c = 0; c + 1 < corners.size(); ++c) {
    const int n = static_cast<int>(std::ceil((corners[c + 1] - corners[c]).norm() / 0.5));
    for (int i = c == 0 ? 0 : 1; i <= n; ++i)
      scenario.path.waypoints.push_back(corners[c] + (corners[c + 1] - corners[c]) * (static_cast<double>(i) / n));
  }
  scenario.start = corners.front();
  scenario.start_velocity = Vec3::Zero();
  const std::string world_file = temp_file("loop.yaml");
  save_world_file(scenario.world, world_file);
  const PipelineConfig config = test::pipeline("flight_analytic.yaml", world_file);
  FlightOptions o = quick();
  o.max_time_s = 60.0;
  const FlightResult f = fly(config, test::registry(), scenario, o);
  ASSERT_TRUE(f.success) << f.summary();
  EXPECT_GT(f.distance_m, 22.0);
  EXPECT_GT(f.time_s, o.stall_time_s + 4.0) << "the outbound leg alone must outlast the stall time";
}

// The voxel ESDF built from the LiDAR in flight discovers the unmapped pole; two flights with the
// same seed (noisy LiDAR) are identical, another seed differs. The flight ends past the pole
// (x = 3.5 m) and scans at 5 Hz, to keep the test to seconds.
TEST(Flight, VoxelFlightDiscoversThePoleAndIsDeterministic) {
  Scenario scenario = load_scenario(test::kS1);
  while (scenario.path.waypoints.back().x() > 3.5) scenario.path.waypoints.pop_back();
  const PipelineConfig config = test::pipeline("flight_voxel.yaml");
  FlightOptions o = quick();
  o.lidar.range_noise_stddev = 0.01;
  o.lidar_rate_hz = 5.0;
  o.max_time_s = 20.0;  // the time scale keeps a_max: the detour round the pole takes ~15 s
  const FlightResult a = fly(config, test::registry(), scenario, o);
  ASSERT_TRUE(a.success) << a.summary();
  EXPECT_EQ(a.collisions, 0);
  EXPECT_GE(a.min_clearance_m, scenario.robot_radius);
  EXPECT_GT(a.scans, 10);
  EXPECT_LE(a.max_velocity_jump_relative, 1e-6);
  EXPECT_GT(a.field_memory_bytes, 1e5) << "the voxel map built in flight reports its memory";
  const FlightResult b = fly(config, test::registry(), scenario, o);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    ASSERT_EQ(a.samples[i].state.position, b.samples[i].state.position) << "step " << i;
  }
  o.seed = 2;
  o.max_time_s = 2.0;  // a different noise draw shows in the first plans already
  const FlightResult c = fly(config, test::registry(), scenario, o);
  bool differs = false;
  for (std::size_t i = 0; !differs && i < c.samples.size(); ++i) differs = a.samples[i].state.position != c.samples[i].state.position;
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

// A start or goal inside an obstacle (or closer to one than the robot radius) is an error that
// names it and its clearance, before anything flies (it used to end as oscillation).
TEST(Flight, AStartOrGoalTheRobotCannotOccupyIsAnError) {
  const Scenario s1 = load_scenario(test::kS1);
  const PipelineConfig config = test::pipeline("ceres.yaml", test::kS1);
  const Vec3 pole = s1.world.primitives().back().centre;  // S1's obstacle
  ASSERT_LT(s1.world.distance(pole), 0.0);
  for (const bool at_goal : {false, true}) {
    Scenario bad = s1;
    if (at_goal) {
      bad.path.waypoints.back() = pole;
    } else {
      bad.start = pole;
    }
    try {
      fly(config, test::registry(), bad, FlightOptions{});
      ADD_FAILURE() << "a " << (at_goal ? "goal" : "start") << " inside the obstacle was flown";
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(at_goal ? "the goal [" : "the start ["), std::string::npos) << what;
      EXPECT_NE(what.find("inside an obstacle"), std::string::npos) << what;
      EXPECT_NE(what.find(s1.source), std::string::npos) << what;
    }
  }
}

// A start whose given path lies outside its local window (the window the vehicle joins its
// path in) is an error naming the start, the path's nearest point and the distance, before the
// field is built (it used to fly towards the path's end, "0.00 m of path left", and plan a
// 987 m global path when the stall rule called it stuck).
TEST(Flight, AGivenPathOutsideTheStartsLocalWindowIsAnError) {
  Scenario far = load_scenario(test::kS1);
  const PipelineConfig config = test::pipeline("flight_analytic.yaml", test::kS1);
  far.start = Vec3(1000.0, 0.0, 1.5);
  try {
    fly(config, test::registry(), far, quick());
    ADD_FAILURE() << "a start 990 m from its path was flown";
  } catch (const Error& e) {
    const std::string what = e.what();
    for (const char* part : {"the start [1000.000, 0.000, 1.500] is 990.000 m from its global path",
                             "nearest point [10.000, 0.000, 1.500]", "local window", "6.0 x 6.0 x 3.2 m"}) {
      EXPECT_NE(what.find(part), std::string::npos) << part << " in: " << what;
    }
    EXPECT_NE(what.find(far.source), std::string::npos) << what;
  }
  // Inside the window the start is a flight: 2.9 m beside the path, 1.05 m under it.
  FlightOptions brief = quick();
  brief.max_time_s = 0.1;
  for (const Vec3& start : {Vec3(4.0, 2.9, 1.5), Vec3(4.0, 0.0, 0.45)}) {
    Scenario near = far;
    near.start = start;
    EXPECT_NO_THROW(fly(config, test::registry(), near, brief)) << start.transpose();
  }
}

// The progress line's path left counts the way from the vehicle to its projection on the path:
// from 2 m beyond the path's end the projection is the end itself (it used to read 0.00 m).
TEST(Flight, ThePathLeftCountsTheWayToThePath) {
  Scenario beyond = load_scenario(test::kS1);
  const PipelineConfig config = test::pipeline("flight_analytic.yaml", test::kS1);
  beyond.start = beyond.path.waypoints.back() + Vec3(2.0, 0.0, 0.0);
  FlightOptions o = quick();
  o.max_time_s = 0.1;
  std::vector<double> left;
  o.progress = [&left](const FlightProgress& p) { left.push_back(p.path_left_m); };
  fly(config, test::registry(), beyond, o);
  ASSERT_FALSE(left.empty());
  EXPECT_NEAR(left.front(), 2.0, 1e-9);
}

// A goal-only scenario whose ground truth is a mesh has no primitive prior map: the mesh is its
// own prior map, so the first global path already leads through the room's door and never needs
// replanning.
TEST(Flight, GoalOnlyOnAMeshGroundTruthPlansTheGlobalPathOnTheMesh) {
  Scenario scenario = load_scenario(test::example("scenarios/building_corridor.yaml"));
  scenario.goal_only = true;
  scenario.goal = Vec3(4.0, 3.5, 1.2);  // in the first north room: the straight line meets its wall
  scenario.path.waypoints.clear();
  std::ifstream in(test::example("pipelines/flight_analytic.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string field = "field: {plugin: analytic_field}";
  ASSERT_NE(text.find(field), std::string::npos);
  text.replace(text.find(field), field.size(),
               "field:\n  plugin: mesh_field\n  params: {mesh_file: \"" + test::example("worlds/building.obj") + "\"}");
  // The room's door is 1.1 m wide: a finer grid than the pipeline's.
  const std::string grid = "params: {resolution: 0.2, clearance: 0.0}";
  ASSERT_NE(text.find(grid), std::string::npos);
  text.replace(text.find(grid), grid.size(), "params: {resolution: 0.1, clearance: 0.0}");
  const PipelineConfig config = parse_pipeline(text, "flight_analytic.yaml with mesh_field", test::registry());
  FlightOptions o = quick();
  o.max_time_s = 20.0;
  const FlightResult f = fly(config, test::registry(), scenario, o);
  EXPECT_EQ(f.global_plans, 1) << f.summary();
  EXPECT_EQ(f.global_plan_failures, 0) << f.message;
  ASSERT_GE(f.global_path.waypoints.size(), 2u);
  for (const Vec3& w : f.global_path.waypoints) EXPECT_GE(scenario.file_truth->distance(w), 0.3) << w.transpose();
  EXPECT_EQ(f.collisions, 0) << f.summary();
  EXPECT_TRUE(f.success) << f.summary();
}

// A mesh ground truth has no primitives to draw: world.json carries its signed distance on a
// level grid at the flight's height, which the top view draws (walls solid, doors open).
TEST(Flight, TheOutputsHoldASliceOfAMeshGroundTruthForTheTopView) {
  Scenario scenario = load_scenario(test::example("scenarios/building_corridor.yaml"));
  ASSERT_TRUE(scenario.file_truth);
  FlightResult f;
  for (int i = 0; i <= 10; ++i) {
    FlightSample s;
    s.t = 0.1 * i;
    s.state.position = Vec3(1.0 + 0.5 * i, 0.0, 1.2);
    f.samples.push_back(s);
  }
  const std::string dir = temp_file("building_slice");
  write_flight_outputs(f, scenario, dir);
  nlohmann::json world;
  std::ifstream(std::filesystem::path(dir) / "world.json") >> world;
  const nlohmann::json& cut = world["ground_truth_slice"];
  ASSERT_TRUE(cut.is_object()) << world.dump().substr(0, 200);
  EXPECT_NEAR(cut["height"].get<double>(), 1.2, 1e-9);
  const int nx = cut["nx"], ny = cut["ny"];
  const double step = cut["step"];
  const Vec3 lo(cut["min"][0].get<double>(), cut["min"][1].get<double>(), 1.2);
  ASSERT_EQ(cut["distance"].size(), static_cast<std::size_t>(nx) * ny);
  // The grid covers the path with the top view's margin, and holds the truth's distances.
  EXPECT_LE(lo.x(), 1.0 - 4.5 + 1e-9);
  EXPECT_GE(lo.x() + (nx - 1) * step, 6.0 + 4.5 - 1e-9);
  int solid = 0, open = 0;
  for (int j = 0; j < ny; j += 7) {
    for (int i = 0; i < nx; i += 7) {
      const double d = cut["distance"][static_cast<std::size_t>(j) * nx + i];
      EXPECT_NEAR(d, scenario.file_truth->distance(lo + Vec3(i * step, j * step, 0.0)), 1e-3) << i << ", " << j;
      (d < 0.0 ? solid : open) += 1;
    }
  }
  EXPECT_GT(solid, 0);
  EXPECT_GT(open, 0);
  // A primitive world has nothing to slice: its primitives are drawn.
  const std::string primitives = temp_file("s1_no_slice");
  write_flight_outputs(f, load_scenario(test::kS1), primitives);
  std::ifstream(std::filesystem::path(primitives) / "world.json") >> world;
  EXPECT_TRUE(world["ground_truth_slice"].is_null());
}

}  // namespace
}  // namespace c3to
