// `c3to fly` as a user runs it: a flight's files and exit codes; bad scenario input names the
// file, line and key.

#include "cli_support.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace {

const std::string kExamples = std::string(C3TO_SOURCE_DIR) + "/examples/";

TEST(FlyCli, AnalyticFlightWritesItsFilesAndSucceeds) {
  const std::string out = c3to_cli::fresh_folder("c3to_cli_fly_s1").string();
  const c3to_cli::Outcome o = c3to_cli::run("fly --no-plots --pipeline " + kExamples + "pipelines/flight_analytic.yaml --scenario " +
                                            kExamples + "scenarios/s1_corridor_one_obstacle.yaml --out " + out);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  for (const char* file : {"flight.json", "flight.csv", "plans.jsonl", "report.md", "world.json", "world.yaml"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/" + file)) << file;
  }
  nlohmann::json j;
  std::ifstream(out + "/flight.json") >> j;
  EXPECT_TRUE(j["success"].get<bool>());
  EXPECT_EQ(j["status"], "reached_goal");
  EXPECT_EQ(j["collisions"], 0);
  EXPECT_GE(j["min_clearance_m"].get<double>(), 0.3);
  EXPECT_LE(j["max_velocity_jump_relative"].get<double>(), 1e-6);
  EXPECT_NE(o.output.find("Report: "), std::string::npos) << o.output;
  // One JSON line per plan.
  std::ifstream plans(out + "/plans.jsonl");
  int lines = 0;
  for (std::string line; std::getline(plans, line); ++lines) {
    // Each line carries what `c3to plan` writes of a plan, under the same names.
    const nlohmann::json plan = nlohmann::json::parse(line);
    for (const char* key : {"status", "message", "coefficients", "duration_s", "samples", "local_goal", "goal_status",
                            "robot_radius_m", "validation", "stages", "loop_time_ms", "planning_field_min_clearance_m",
                            "ground_truth_min_clearance_m"}) {
      EXPECT_TRUE(plan.contains(key)) << key;
    }
  }
  EXPECT_EQ(lines, j["plans"].get<int>());
}

TEST(FlyCli, BadScenarioNamesFileLineAndKey) {
  const std::string bad = c3to_cli::write("bad_flight.yaml",
                                          "name: t\nstart: [0, 0, 1.5]\nstart_velocity: [1, x, 0]\n"
                                          "global_path: [[0, 0, 1.5], [5, 0, 1.5]]\nworld: []\n");
  const c3to_cli::Outcome o = c3to_cli::run("fly --no-plots --pipeline " + kExamples + "pipelines/ceres.yaml --scenario " +
                                            bad + " --out " + c3to_cli::fresh_folder("c3to_cli_fly_bad").string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("bad_flight.yaml:3:"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("start_velocity"), std::string::npos) << o.output;
}

TEST(FlyCli, LidarNoiseIsDrawnFromTheSeed) {
  const auto flight_csv = [](const std::string& args, const std::string& name) {
    const std::string out = c3to_cli::fresh_folder("c3to_cli_fly_noise_" + name).string();
    const c3to_cli::Outcome o = c3to_cli::run("fly --no-plots --max-time 1.5 --pipeline " + kExamples +
                                              "pipelines/flight_voxel.yaml --scenario " + kExamples +
                                              "scenarios/s1_corridor_one_obstacle.yaml " + args + " --out " + out);
    EXPECT_NE(o.exit_code, 2) << o.output;  // a time limit, not bad input
    std::ifstream in(out + "/flight.csv");
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  const std::string a = flight_csv("--lidar-noise 0.03 --seed 1", "a");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(flight_csv("--lidar-noise 0.03 --seed 1", "b"), a);
  EXPECT_NE(flight_csv("--lidar-noise 0.03 --seed 2", "c"), a);
  EXPECT_NE(flight_csv("--seed 1", "d"), a);
  const c3to_cli::Outcome bad = c3to_cli::run("fly --lidar-noise -1 --out " + c3to_cli::fresh_folder("c3to_cli_fly_noise_bad").string());
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--lidar-noise"), std::string::npos) << bad.output;
}

}  // namespace
