// Scenario files: the examples load; bad files fail with file, line and key.

#include "planner_support.hpp"

#include <gtest/gtest.h>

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
  write_temp("path.csv", "x,y,z\n0,0,1\n# a comment\n1, 0, 1\n\n2;0;1\n");
  const std::string file = write_temp("csv.yaml", "name: t\nstart: [0, 0, 1]\nglobal_path_file: c3to_scenario_test_path.csv\n"
                                                  "world: [{type: sphere, centre: [5, 0, 1], radius: 1}]\n");
  const Scenario s = load_scenario(file);
  ASSERT_EQ(s.path.waypoints.size(), 3u);
  EXPECT_EQ(s.path.waypoints[2], Vec3(2, 0, 1));
}

TEST(Scenario, BadCsvNamesFileAndLine) {
  const std::string csv = write_temp("bad.csv", "0,0,1\n1,0\n");
  try {
    load_path_csv(csv);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(csv + ":2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_path_csv("/nonexistent/path.csv"), Error);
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

}  // namespace
}  // namespace c3to
