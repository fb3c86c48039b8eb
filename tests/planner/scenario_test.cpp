// Scenario files: the examples load; bad files fail with file, line and key.

#include "planner_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace c3to {
namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("c3to_scenario_test_" + name);
  std::ofstream(path) << text;
  return path.string();
}

std::string error_of(const std::string& text) {
  try {
    parse_scenario(text, "s.yaml", std::filesystem::temp_directory_path().string());
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, ExamplesLoad) {
  const Scenario s1 = load_scenario(test::kS1);
  EXPECT_EQ(s1.name, "s1_corridor_one_obstacle");
  EXPECT_EQ(s1.start, Vec3(0, 0, 1.5));
  EXPECT_EQ(s1.path.waypoints.size(), 13u);
  EXPECT_EQ(s1.world.primitives().size(), 4u);
  // The obstacle stands across the straight line from the start to the goal.
  EXPECT_LT(s1.world.distance(Vec3(1.5, 0, 1.5)), 0.0);
  const Scenario s2 = load_scenario(test::kS2);
  EXPECT_GT(s2.world.primitives().size(), s1.world.primitives().size());
}

TEST(Scenario, PathFromCsvRelativeToTheFile) {
  write_temp("path.csv", "x,y,z\n0,0,1\n# a comment\n1, 0, 1\n\n2\t0\t1\n");
  const std::string file = write_temp("csv.yaml", "name: t\nstart: [0, 0, 1]\nglobal_path_file: c3to_scenario_test_path.csv\n"
                                                  "world: [{type: sphere, centre: [5, 0, 1], radius: 1}]\n");
  const Scenario s = load_scenario(file);
  ASSERT_EQ(s.path.waypoints.size(), 3u);
  EXPECT_EQ(s.path.waypoints[2], Vec3(2, 0, 1));
}

TEST(Scenario, BadCsvNamesFileAndLine) {
  const std::string csv = write_temp("bad.csv", "0,0,1\n1,0\n");
  try {
    io::read_global_path(csv);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(csv + ":2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(io::read_global_path("/nonexistent/path.csv"), Error);
  // A scenario's path file is read by the same reader: a YAML path file too.
  write_temp("path.yaml", "waypoints: [[0, 0, 1], [3, 0, 1]]\n");
  const std::string file = write_temp("yaml_path.yaml", "name: t\nstart: [0, 0, 1]\nglobal_path_file: "
                                                        "c3to_scenario_test_path.yaml\nworld: []\n");
  EXPECT_EQ(load_scenario(file).path.waypoints.size(), 2u);
}

// ${NAME} in a scenario's file names is an environment variable: a data folder that differs
// between machines. An unset variable is an error that names it.
TEST(Scenario, FileNamesExpandEnvironmentVariables) {
  write_temp("env_path.csv", "0,0,1\n4,0,1\n");
  const std::string folder = std::filesystem::temp_directory_path().string();
  const std::string file = write_temp("env.yaml", "name: t\nstart: [0, 0, 1]\nglobal_path_file: "
                                                  "${C3TO_SCENARIO_TEST_DATA}/c3to_scenario_test_env_path.csv\nworld: []\n");
  ::setenv("C3TO_SCENARIO_TEST_DATA", folder.c_str(), 1);
  EXPECT_EQ(load_scenario(file).path.waypoints.size(), 2u);
  ::unsetenv("C3TO_SCENARIO_TEST_DATA");
  try {
    load_scenario(file);
    FAIL() << "an unset variable was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("${C3TO_SCENARIO_TEST_DATA}, which is not set"), std::string::npos) << e.what();
  }
}

// Only a goal: a flight plans the global path; a goal beside a global path is ambiguous.
TEST(Scenario, GoalOnlyScenarios) {
  const std::string world = "world: [{type: sphere, centre: [5, 0, 1], radius: 1}]\n";
  const Scenario s = parse_scenario("name: t\nstart: [0, 0, 1]\ngoal: [9, 0, 1]\n" + world, "goal_only.yaml");
  EXPECT_TRUE(s.goal_only);
  EXPECT_TRUE(s.path.waypoints.empty());
  EXPECT_EQ(s.goal, Vec3(9, 0, 1));
  const std::string both = error_of("name: t\nstart: [0, 0, 1]\ngoal: [9, 0, 1]\nglobal_path: [[0, 0, 1]]\n" + world);
  EXPECT_NE(both.find(":3:"), std::string::npos) << both;
  EXPECT_NE(both.find("not both"), std::string::npos) << both;
  EXPECT_NE(error_of("name: t\nstart: [0, 0, 1]\ngoal: [9, x, 1]\n" + world).find("goal"), std::string::npos);
  // A scenario with its path has its last waypoint as the goal.
  EXPECT_EQ(parse_scenario("name: t\nstart: [0, 0, 1]\nglobal_path: [[0, 0, 1], [4, 0, 1]]\n" + world, "p.yaml").goal,
            Vec3(4, 0, 1));
}

TEST(Scenario, BadFilesNameTheKey) {
  const std::string world = "world: [{type: sphere, centre: [5, 0, 1], radius: 1}]\n";
  EXPECT_NE(error_of("start: [0, 0, 1]\nglobal_path: [[0, 0, 1]]\n" + world).find("'name'"), std::string::npos);
  EXPECT_NE(error_of("name: t\nglobal_path: [[0, 0, 1]]\n" + world).find("'start'"), std::string::npos);
  EXPECT_NE(error_of("name: t\nstart: [0, 0, 1]\n" + world).find("global_path"), std::string::npos);
  EXPECT_NE(error_of("name: t\nstart: [0, 0]\nglobal_path: [[0, 0, 1]]\n" + world).find("start"), std::string::npos);
  EXPECT_NE(error_of("name: t\nstart: [0, 0, 1]\nglobal_path: [[0, 0, 1]]\nwrold: []\n").find("world"), std::string::npos);
  EXPECT_NE(error_of("name: t\nstart: [0, 0, 1]\nglobal_path: [[0, 0, 1], [1, x, 1]]\n" + world).find("global_path[1]"),
            std::string::npos);
  EXPECT_NE(error_of("name: t\nstart: [0, 0, 1]\nglobal_path: [[0, 0, 1]]\nworld: [{type: sphere, centre: [0, 0, 0]}]\n")
                .find("radius"),
            std::string::npos);
}

// The flight keys: the unmapped obstacles, a start velocity and the robot radius.
TEST(Scenario, FlightKeysAndThePriorMap) {
  const Scenario s1 = load_scenario(test::kS1);
  EXPECT_EQ(s1.robot_radius, 0.3);
  EXPECT_EQ(s1.start_velocity, Vec3::Zero());
  // The pole is in the ground truth but not in the prior map.
  EXPECT_EQ(s1.world.prior_map().primitives().size(), 3u);
  EXPECT_GT(s1.world.prior_map().distance(Vec3(1.5, 0, 1.5)), 1.0);
  const Scenario s = parse_scenario(
      "name: t\nstart: [0, 0, 1]\nstart_velocity: [0.5, 0, 0]\nrobot_radius: 0.2\nglobal_path: [[0, 0, 1], [3, 0, 1]]\n"
      "world: [{type: sphere, centre: [5, 0, 1], radius: 1, mapped: false}]\n",
      "s.yaml");
  EXPECT_EQ(s.start_velocity, Vec3(0.5, 0, 0));
  EXPECT_EQ(s.robot_radius, 0.2);
  EXPECT_TRUE(s.world.prior_map().primitives().empty());
}

// A ground_truth_file and primitives make one ground truth: a building's map with an unmapped
// obstacle placed in it. The truth holds both; the prior map the file and the mapped primitives.
TEST(Scenario, AGroundTruthFileAndPrimitivesAreOneTruth) {
  const std::string wall = write_temp("wall.yaml", "world: [{type: box, centre: [5, 0, 1.5], size: [0.2, 6, 3]}]\n");
  const Scenario s = parse_scenario(
      "name: t\nstart: [0, 0, 1.5]\nglobal_path: [[0, 0, 1.5], [3, 0, 1.5]]\nground_truth_file: " + wall +
          "\nworld:\n  - {type: sphere, centre: [2, 0, 1.5], radius: 0.5, mapped: false}\n"
          "  - {type: sphere, centre: [2, 3, 1.5], radius: 0.5}\n",
      "s.yaml");
  ASSERT_NE(s.file_truth, nullptr);
  const GroundTruthPtr truth = s.truth();
  const GroundTruthPtr prior = s.prior_map();
  EXPECT_NEAR(truth->distance(Vec3(4.0, 0, 1.5)), 0.9, 1e-9) << "the file's wall";
  EXPECT_NEAR(prior->distance(Vec3(4.0, 0, 1.5)), 0.9, 1e-9);
  EXPECT_NEAR(truth->distance(Vec3(1.0, 0, 1.5)), 0.5, 1e-9) << "the unmapped sphere";
  EXPECT_NEAR(prior->distance(Vec3(1.0, 0, 1.5)), std::sqrt(10.0) - 0.5, 1e-9) << "the prior map lacks the unmapped sphere";
  EXPECT_NEAR(prior->distance(Vec3(2.0, 2.0, 1.5)), 0.5, 1e-9) << "the mapped sphere";
  // Without a file the truth is the primitives; with a file and no primitives, the file.
  const Scenario s1 = load_scenario(test::kS1);
  EXPECT_EQ(s1.file_truth, nullptr);
  EXPECT_NEAR(s1.truth()->distance(Vec3(0, 0, 1.5)), s1.world.distance(Vec3(0, 0, 1.5)), 1e-12);
  const Scenario only_file = parse_scenario("name: f\nstart: [0, 0, 1.5]\nglobal_path: [[0, 0, 1.5], [3, 0, 1.5]]\n"
                                            "ground_truth_file: " + wall + "\nworld: []\n",
                                            "f.yaml");
  EXPECT_EQ(only_file.truth(), only_file.file_truth);
}

// A world without primitives (a scenario whose obstacles are a ground_truth_file) is written as
// the empty list, so that the file reads back; it used to read back as "not a list".
TEST(Scenario, AnEmptyWorldFileReadsBack) {
  const std::string path = (std::filesystem::temp_directory_path() / "c3to_empty_world.yaml").string();
  save_world_file(World{}, path);
  EXPECT_TRUE(load_world_file(path).primitives().empty());
  std::filesystem::remove(path);
}

// A scenario's own global path replaces the one its generator makes, inline as from a file.
TEST(Scenario, AnInlineGlobalPathReplacesTheGeneratorsPath) {
  const Scenario s = parse_scenario(
      "name: f\nstart: [0, 0, 1.5]\ngoal: [12, 0, 1.5]\nglobal_path: [[0, 0, 1.5], [4, 1, 1.5], [12, 0, 1.5]]\n"
      "generator: {type: forest, seed: 3}\n",
      "f.yaml");
  ASSERT_EQ(s.path.waypoints.size(), 3u);
  EXPECT_EQ(s.path.waypoints[1], Vec3(4, 1, 1.5));
  EXPECT_EQ(s.goal, Vec3(12, 0, 1.5));
}

// Bad flight input names the file, the line and the key.
TEST(Scenario, BadFlightKeysNameFileLineAndKey) {
  const std::string head = "name: t\nstart: [0, 0, 1]\nglobal_path: [[0, 0, 1]]\n";
  const std::string world = "world: [{type: sphere, centre: [5, 0, 1], radius: 1}]\n";
  std::string e = error_of(head + "robot_radius: -1\n" + world);
  EXPECT_NE(e.find("s.yaml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("'robot_radius'"), std::string::npos) << e;
  e = error_of(head + "start_velocity: [1, 2]\n" + world);
  EXPECT_NE(e.find("s.yaml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("start_velocity"), std::string::npos) << e;
  e = error_of(head + "world: [{type: sphere, centre: [5, 0, 1], radius: 1, mapped: maybe}]\n");
  EXPECT_NE(e.find("s.yaml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("world[0].mapped"), std::string::npos) << e;
  const std::string forest = "name: f\nstart: [0, 0, 1.5]\ngoal: [12, 0, 1.5]\n";
  e = error_of(forest + "generator: {type: forest, density: 0}\n");
  EXPECT_NE(e.find("s.yaml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("generator.density"), std::string::npos) << e;
  e = error_of(forest + "generator: {type: forest, pole_radius: 0.2}\n");
  EXPECT_NE(e.find("generator.pole_radius"), std::string::npos) << e;
  e = error_of(forest + "generator: {type: forset}\n");
  EXPECT_NE(e.find("generator.type"), std::string::npos) << e;
  e = error_of(forest + "generator: {type: forest, densty: 0.1}\n");
  EXPECT_NE(e.find("densty"), std::string::npos) << e;
  e = error_of("name: f\nstart: [0, 0, 1.5]\ngenerator: {type: forest}\n");
  EXPECT_NE(e.find("'goal'"), std::string::npos) << e;
}

// The forest generator: the same seed gives the same forest, another seed another; the density
// sets the pole count; start and goal stay clear.
TEST(Scenario, ForestIsSeededAndKeepsStartAndGoalClear) {
  ForestOptions o;
  o.seed = 7;
  const Scenario a = generate_forest(o), b = generate_forest(o);
  o.seed = 8;
  const Scenario c = generate_forest(o);
  ASSERT_EQ(a.world.primitives().size(), b.world.primitives().size());
  const std::size_t poles = a.world.primitives().size() - 1;  // the floor
  EXPECT_EQ(poles, static_cast<std::size_t>(std::lround(o.density * 10.0 * 8.0)));
  for (std::size_t i = 1; i < a.world.primitives().size(); ++i) {
    EXPECT_EQ(a.world.primitives()[i].centre, b.world.primitives()[i].centre);
    const double r = a.world.primitives()[i].radius;
    EXPECT_GE(r, o.min_radius);
    EXPECT_LE(r, o.max_radius);
    EXPECT_FALSE(a.world.primitives()[i].mapped);
  }
  EXPECT_NE(a.world.primitives()[1].centre, c.world.primitives()[1].centre);
  EXPECT_GE(a.world.distance(o.start), o.keep_clear - 1e-9);
  EXPECT_GE(a.world.distance(o.goal), o.keep_clear - 1e-9);
  EXPECT_EQ(a.path.waypoints.front(), o.start);
  EXPECT_EQ(a.path.waypoints.back(), o.goal);
  // From a file: generator + seed.
  const Scenario f = load_scenario(std::string(C3TO_SOURCE_DIR) + "/examples/scenarios/forest.yaml");
  EXPECT_EQ(f.name, "forest");
  EXPECT_GT(f.world.primitives().size(), 5u);
  o.density = 0.0;
  EXPECT_THROW(generate_forest(o), Error);
}

}  // namespace
}  // namespace c3to
