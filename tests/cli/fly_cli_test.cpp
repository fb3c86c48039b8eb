// `c3to fly` as a user runs it: a flight's files and exit codes; bad scenario input names the
// file, line and key.

#include "cli_support.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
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
  for (const char* file : {"flight.json", "flight.csv", "plans.jsonl", "report.md", "world.json"}) {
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
  EXPECT_EQ(o.output.find("--max-time"), std::string::npos) << o.output;  // 10 m of path fit in 60 s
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

TEST(FlyCli, TheDynamicLimitsAreTheUsers) {
  // Slower than the 2 m/s and 3 m/s^2 defaults: every plan keeps within them, and the flight
  // checks its flown samples against them.
  const std::string out = c3to_cli::fresh_folder("c3to_cli_fly_limits").string();
  const c3to_cli::Outcome o =
      c3to_cli::run("fly --no-plots --max-velocity 0.8 --max-acceleration 1.2 --pipeline " + kExamples +
                    "pipelines/flight_analytic.yaml --scenario " + kExamples + "scenarios/s1_corridor_one_obstacle.yaml --out " + out);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  nlohmann::json j;
  std::ifstream(out + "/flight.json") >> j;
  EXPECT_EQ(j["status"], "reached_goal");
  EXPECT_DOUBLE_EQ(j["v_max"].get<double>(), 0.8);
  EXPECT_DOUBLE_EQ(j["a_max"].get<double>(), 1.2);
  EXPECT_LE(j["max_velocity"].get<double>(), 0.8 * (1.0 + 1e-6));
  EXPECT_LE(j["max_acceleration"].get<double>(), 1.2 * (1.0 + 1e-6));
  EXPECT_GT(j["max_velocity"].get<double>(), 0.5) << "the limit, not the nominal speed, was what held it back";
  const c3to_cli::Outcome bad = c3to_cli::run("fly --no-plots --max-acceleration 0 --out " + out + "_bad");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--max-acceleration: expected a number of m/s^2 in (0, 981], got '0'"), std::string::npos)
      << bad.output;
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

// A start 990 m from its given path is refused before anything flies, naming the start, the
// path's nearest point and the distance (the voxel pipeline used to fly for minutes).
TEST(FlyCli, AStartFarFromItsGivenPathIsRefused) {
  const std::string far = c3to_cli::write("far_start.yaml",
                                          "name: far\nstart: [1000, 0, 1.5]\n"
                                          "global_path: [[0, 0, 1.5], [5, 0, 1.5], [10, 0, 1.5]]\n"
                                          "world:\n  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}\n");
  const std::string out = c3to_cli::fresh_folder("c3to_cli_fly_far_start").string();
  const c3to_cli::Outcome o = c3to_cli::run("fly --no-plots --pipeline " + kExamples +
                                            "pipelines/flight_voxel.yaml --scenario " + far + " --out " + out);
  EXPECT_EQ(o.exit_code, 2) << o.output;
  for (const char* part : {"far_start.yaml: the start [1000.000, 0.000, 1.500] is 990.000 m from its global path",
                           "nearest point [10.000, 0.000, 1.500]", "local window"}) {
    EXPECT_NE(o.output.find(part), std::string::npos) << part << " in: " << o.output;
  }
  EXPECT_FALSE(std::filesystem::exists(out));
}

// A flight on the exact field is over in milliseconds: the report gives the wall clock to the
// millisecond, the command's and the flight's part of it (it read "wall 0.00 s"); a path longer
// than --max-time allows at the nominal speed is warned of, and flown.
TEST(FlyCli, ReportsTheWallClockAndWarnsOfAPathLongerThanTheTimeLimit) {
  const std::string out = c3to_cli::fresh_folder("c3to_cli_fly_wall").string();
  const c3to_cli::Outcome o = c3to_cli::run("fly --no-plots --max-time 3 --pipeline " + kExamples +
                                            "pipelines/flight_analytic.yaml --out " + out);
  EXPECT_EQ(o.exit_code, 1) << o.output;  // the time limit
  EXPECT_NE(o.output.find("warning: 10.00 m of path left take 10.0 s at the nominal speed of 1 m/s (--speed), "
                          "more than --max-time 3 s"), std::string::npos) << o.output;
  nlohmann::json j;
  std::ifstream(out + "/flight.json") >> j;
  EXPECT_EQ(j["status"], "time_limit");
  const double command = j["command_wall_time_s"].get<double>(), flight = j["wall_time_s"].get<double>();
  EXPECT_GT(flight, 0.0);
  EXPECT_GE(command, flight);
  std::ifstream in(out + "/report.md");
  const std::string report((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  char row[200];
  std::snprintf(row, sizeof(row), "| flight time | 3.00 s simulated; wall clock %.3f s for the command, %.3f s of it in the flight",
                command, flight);
  EXPECT_NE(report.find(row), std::string::npos) << row << " in:\n" << report;
}

}  // namespace
