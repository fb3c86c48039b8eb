// The command line: `c3to validate` on the example pipelines, `c3to plan` with the embedded
// defaults and with files, and its outputs.

#include "cli_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

const std::string kExamples = C3TO_SOURCE_DIR "/examples/";

// The exit code; the combined output goes to `output` when given.
int run(const std::string& arguments, std::string* output = nullptr) {
  const c3to_cli::Outcome outcome = c3to_cli::run(arguments);
  if (output) *output = outcome.output;
  return outcome.exit_code;
}

nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

TEST(PlanCli, ValidateAcceptsTheCeresExamples) {
  for (const char* name : {"ceres.yaml", "ceres_dynamic.yaml"}) {
    std::string output;
    EXPECT_EQ(run("validate " + kExamples + "pipelines/" + name, &output), 0) << output;
    EXPECT_NE(output.find("valid"), std::string::npos) << output;
  }
}

TEST(PlanCli, ValidateRejectsAnUnknownTermParameter) {
  const auto path = std::filesystem::temp_directory_path() / "c3to_cli_bad_pipeline.yaml";
  std::ifstream in(kExamples + "pipelines/ceres.yaml");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  text.replace(text.find("sigma: 1.5"), 10, "sigmaa: 1.5");
  std::ofstream(path) << text;
  std::string output;
  EXPECT_EQ(run("validate " + path.string(), &output), 2) << output;
  EXPECT_NE(output.find("did you mean 'sigma'"), std::string::npos) << output;
}

TEST(PlanCli, PlanWithEmbeddedDefaultsWritesResultAndTrajectory) {
  const auto out = c3to_cli::fresh_folder("c3to_cli_plan_default");
  std::string output;
  ASSERT_EQ(run("plan --out " + out.string(), &output), 0) << output;
  EXPECT_NE(output.find("c3to plan report"), std::string::npos) << output;
  const nlohmann::json j = read_json(out / "result.json");
  EXPECT_TRUE(j["success"].get<bool>());
  EXPECT_EQ(j["status"], "ok");
  ASSERT_EQ(j["coefficients"].size(), 3u);
  for (const auto& axis : j["coefficients"]) EXPECT_EQ(axis.size(), 6u);
  EXPECT_EQ(j["samples"].size(), 101u);
  EXPECT_EQ(j["samples"][0].size(), 4u);
  EXPECT_EQ(j["local_goal"].size(), 3u);
  ASSERT_EQ(j["stages"].size(), 2u);
  for (const char* key : {"name", "solver", "iterations", "termination", "cost_initial", "cost_final", "time_ms"}) {
    EXPECT_TRUE(j["stages"][1].contains(key)) << key;
  }
  for (const char* key : {"loop_time_ms", "field_queries", "min_clearance_m", "mean_clearance_m", "path_length_m",
                          "goal_error_m", "max_velocity", "max_acceleration", "jerk_integral"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_GT(j["min_clearance_m"].get<double>(), 0.5);
  EXPECT_LT(j["goal_error_m"].get<double>(), 0.01);
  EXPECT_EQ(j["robot_radius_m"], 0.3);
  EXPECT_GE(j["validation"]["min_clearance_m"].get<double>(), 0.3);
  EXPECT_EQ(j["validation"]["unknown_share"], 0.0);
  EXPECT_EQ(j["validation"]["min_clearance_position"].size(), 3u);
  EXPECT_TRUE(j["attempted"].is_null()) << "a success flies what it planned";
  std::ifstream csv(out / "trajectory.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t,x,y,z", 0), 0u) << header;
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 101);
}

double norm(const nlohmann::json& v) {
  return std::sqrt(v[0].get<double>() * v[0].get<double>() + v[1].get<double>() * v[1].get<double>() +
                   v[2].get<double>() * v[2].get<double>());
}

// The velocity of trajectory.csv's first sample (columns vx, vy, vz).
std::array<double, 3> first_csv_velocity(const std::filesystem::path& csv_file) {
  std::ifstream csv(csv_file);
  std::string line;
  std::getline(csv, line);
  std::getline(csv, line);
  std::array<double, 10> row{};
  std::stringstream fields(line);
  for (double& value : row) {
    std::string field;
    std::getline(fields, field, ',');
    value = std::stod(field);
  }
  return {row[4], row[5], row[6]};
}

double norm(const std::array<double, 3>& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// c3to plan starts from the scenario's start state, as a flight's first plan: at rest by default,
// the scenario's start_velocity when given; --free-start is the paper's free start, whose start
// velocity the optimiser picks (on S1 it leaves the start at about 0.9 m/s sideways).
TEST(PlanCli, PlansFromTheScenariosStartStateUnlessTheFreeStartIsAsked) {
  const auto rest = c3to_cli::fresh_folder("c3to_cli_plan_start_rest");
  std::string output;
  ASSERT_EQ(run("plan --out " + rest.string(), &output), 0) << output;
  EXPECT_LT(norm(first_csv_velocity(rest / "trajectory.csv")), 1e-6);
  nlohmann::json j = read_json(rest / "result.json");
  EXPECT_EQ(j["start_mode"], "state");
  EXPECT_LT(norm(j["start_velocity"]), 1e-6);
  EXPECT_LT(norm(j["start_acceleration"]), 1e-6);
  EXPECT_EQ(norm(j["start_state_velocity"]), 0.0);
  EXPECT_NE(output.find("Start state                 the scenario's: velocity [0.000, 0.000, 0.000] m/s"),
            std::string::npos)
      << output;

  const auto free = c3to_cli::fresh_folder("c3to_cli_plan_start_free");
  ASSERT_EQ(run("plan --free-start --out " + free.string(), &output), 0) << output;
  const std::array<double, 3> v0 = first_csv_velocity(free / "trajectory.csv");
  EXPECT_GT(norm(v0), 0.1);
  j = read_json(free / "result.json");
  EXPECT_EQ(j["start_mode"], "free");
  EXPECT_TRUE(j["start_state_velocity"].is_null());
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(j["start_velocity"][k].get<double>(), v0[k], 1e-6) << "the trajectory's own";
  EXPECT_NE(output.find("Start state                 free (--free-start)"), std::string::npos) << output;
  EXPECT_NE(output.find("Start velocity"), std::string::npos) << output;

  // A scenario's start_velocity is the trajectory's start velocity (S1 with 0.5 m/s along x).
  std::ifstream in(kExamples + "scenarios/s1_corridor_one_obstacle.yaml");
  std::stringstream text;
  text << in.rdbuf();
  const std::string moving = c3to_cli::write("c3to_cli_s1_moving.yaml", text.str() + "start_velocity: [0.5, 0, 0]\n");
  const auto out = c3to_cli::fresh_folder("c3to_cli_plan_start_moving");
  ASSERT_EQ(run("plan --scenario " + moving + " --out " + out.string(), &output), 0) << output;
  const std::array<double, 3> v = first_csv_velocity(out / "trajectory.csv");
  EXPECT_NEAR(v[0], 0.5, 1e-6);
  EXPECT_NEAR(v[1], 0.0, 1e-6);
  EXPECT_NEAR(v[2], 0.0, 1e-6);
  j = read_json(out / "result.json");
  EXPECT_NEAR(j["start_velocity"][0].get<double>(), 0.5, 1e-6);
  EXPECT_EQ(j["start_state_velocity"][0].get<double>(), 0.5);
}

// A parameterisation that cannot fix its start velocity plans only the free start: the error
// names the pipeline's trajectory entry and the option that plans it.
TEST(PlanCli, AStartStateNeedsATrajectoryThatCanFixItsStart) {
  std::ifstream in(kExamples + "pipelines/ceres.yaml");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const std::string from = "trajectory: {plugin: quintic_polynomial}";
  text.replace(text.find(from), from.size(), "trajectory: {plugin: quintic_polynomial, params: {degree: 2}}");
  const std::string pipeline = c3to_cli::write("c3to_cli_degree2.yaml", text);
  std::string output;
  EXPECT_EQ(run("plan --pipeline " + pipeline + " --out " + c3to_cli::fresh_folder("c3to_cli_degree2").string(), &output), 2)
      << output;
  EXPECT_NE(output.find(pipeline + ":"), std::string::npos) << output;
  EXPECT_NE(output.find("needs degree >= 3"), std::string::npos) << output;
  EXPECT_NE(output.find("--free-start"), std::string::npos) << output;
  const int code = run("plan --free-start --pipeline " + pipeline + " --out " +
                           c3to_cli::fresh_folder("c3to_cli_degree2_free").string(),
                       &output);
  EXPECT_TRUE(code == 0 || code == 1) << output;
  EXPECT_NE(output.find("c3to plan report"), std::string::npos) << output;
}

// The bench's plan mode keeps the paper's free start (its tables) unless `start: state`; the key
// belongs to plan mode and takes only those two values.
TEST(PlanCli, TheBenchPlanModeStartsFreeUnlessTheStartStateIsAsked) {
  const std::string head = "name: start\nrepetitions: 1\nwarmup: 0\n";
  const std::string matrix = "pipelines: [{file: " + kExamples + "pipelines/ceres.yaml}]\nscenarios: [{file: " +
                             kExamples + "scenarios/s1_corridor_one_obstacle.yaml, label: S1}]\n";
  // The first step of the trajectory (101 points in results.json): about 0.9 m/s x 0.04 s free,
  // a cubic's hundred-thousandth from rest.
  const auto first_step = [&](const std::string& start_line, const std::string& name) {
    const auto out = c3to_cli::fresh_folder(name);
    std::string output;
    EXPECT_EQ(run("bench " + c3to_cli::write(name + ".yaml", head + start_line + matrix) + " --no-plots --out " +
                      out.string(),
                  &output),
              0)
        << output;
    const nlohmann::json j = read_json(out / "results.json");
    const nlohmann::json& p = j["rows"][0]["trajectory"];
    return std::make_pair(j["bench"]["start"].get<std::string>(),
                          norm(nlohmann::json::array({p[1][0].get<double>() - p[0][0].get<double>(),
                                                      p[1][1].get<double>() - p[0][1].get<double>(),
                                                      p[1][2].get<double>() - p[0][2].get<double>()})));
  };
  const auto by_default = first_step("", "c3to_cli_bench_start_default");
  EXPECT_EQ(by_default.first, "free");
  EXPECT_GT(by_default.second, 0.01);
  const auto free = first_step("start: free\n", "c3to_cli_bench_start_free");
  EXPECT_EQ(free.first, "free");
  EXPECT_EQ(free.second, by_default.second);
  const auto state = first_step("start: state\n", "c3to_cli_bench_start_state");
  EXPECT_EQ(state.first, "state");
  EXPECT_LT(state.second, 1e-3);

  std::string output;
  const std::string bad = c3to_cli::write("c3to_cli_bench_start_bad.yaml", head + "start: rest\n" + matrix);
  EXPECT_EQ(run("bench " + bad + " --no-plots --out " + c3to_cli::fresh_folder("c3to_cli_bench_start_bad").string(),
                &output),
            2)
      << output;
  EXPECT_NE(output.find(bad + ":4:"), std::string::npos) << output;
  EXPECT_NE(output.find("start: expected free or state, got 'rest'"), std::string::npos) << output;
  const std::string fly = c3to_cli::write("c3to_cli_bench_start_fly.yaml", head + "mode: fly\nstart: free\n" + matrix);
  EXPECT_EQ(run("bench " + fly + " --no-plots --out " + c3to_cli::fresh_folder("c3to_cli_bench_start_fly").string(),
                &output),
            2)
      << output;
  EXPECT_NE(output.find("'start' configures mode: plan, and this bench's mode is 'fly'"), std::string::npos) << output;
}

TEST(PlanCli, PlanWithFiles) {
  const auto out = c3to_cli::fresh_folder("c3to_cli_plan_s2");
  std::string output;
  ASSERT_EQ(run("plan --pipeline " + kExamples + "pipelines/ceres.yaml --scenario " + kExamples +
                    "scenarios/s2_corridor_obstacles.yaml --samples 51 --out " + out.string(),
                &output),
            0)
      << output;
  const nlohmann::json j = read_json(out / "result.json");
  EXPECT_EQ(j["scenario"], "s2_corridor_obstacles");
  EXPECT_EQ(j["samples"].size(), 51u);
  EXPECT_EQ(j["ground_truth_safe"], true);
}

// A generated scenario (a forest) is planned in the world its generator makes (the analytic field
// serves the scenario's ground truth), as c3to fly flies it.
TEST(PlanCli, PlansAGeneratedScenarioInTheWorldItsGeneratorMakes) {
  const auto out = c3to_cli::fresh_folder("c3to_cli_plan_forest");
  std::string output;
  ASSERT_EQ(run("plan --scenario " + kExamples + "scenarios/forest.yaml --out " + out.string(), &output), 0) << output;
  const nlohmann::json j = read_json(out / "result.json");
  EXPECT_TRUE(j["success"].get<bool>()) << output;
  EXPECT_FALSE(std::filesystem::exists(out / "world.yaml")) << "the world reaches the field in memory";
  // The forest's poles are in the world file: the ground truth sees the trajectory's clearance.
  EXPECT_LT(j["min_clearance_m"].get<double>(), 5.0) << output;
  EXPECT_GE(j["min_clearance_m"].get<double>(), 0.3) << output;
}

// A goal-only scenario's path is planned by the pipeline's global_planner on the prior map, as
// c3to fly plans its first one; without a global_planner the error says what is missing.
TEST(PlanCli, PlansAGoalOnlyScenarioAlongItsGlobalPlannersPath) {
  const auto out = c3to_cli::fresh_folder("c3to_cli_plan_goal_only");
  std::string output;
  ASSERT_EQ(run("plan --pipeline " + kExamples + "pipelines/flight_analytic.yaml --scenario " + kExamples +
                    "scenarios/s1_goal_only.yaml --out " + out.string(),
                &output),
            0)
      << output;
  EXPECT_NE(output.find("planned by 'lazy_theta_star' on the prior map"), std::string::npos) << output;
  const nlohmann::json j = read_json(out / "result.json");
  EXPECT_TRUE(j["success"].get<bool>()) << output;
  EXPECT_GT(j["path_length_m"].get<double>(), 1.0) << output;
  // The global path it planned, from the scenario's start to its goal (s1_goal_only.yaml).
  std::ifstream csv(out / "global_path.csv");
  std::string line;
  ASSERT_TRUE(std::getline(csv, line)) << output;
  EXPECT_EQ(line, "x,y,z");
  std::vector<std::array<double, 3>> waypoints;
  for (std::array<double, 3> w{}; std::getline(csv, line);) {
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf", &w[0], &w[1], &w[2]), 3) << line;
    waypoints.push_back(w);
  }
  ASSERT_GE(waypoints.size(), 2u) << output;
  const auto distance = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
  };
  EXPECT_LT(distance(waypoints.front(), {0.0, 0.0, 1.5}), 0.3) << output;
  EXPECT_LT(distance(waypoints.back(), {10.0, 0.0, 1.5}), 0.3) << output;

  const auto no_planner = c3to_cli::fresh_folder("c3to_cli_plan_goal_only_without_planner");
  EXPECT_EQ(run("plan --scenario " + kExamples + "scenarios/s1_goal_only.yaml --out " + no_planner.string(), &output), 2)
      << output;
  EXPECT_NE(output.find("gives only a goal"), std::string::npos) << output;
  EXPECT_NE(output.find("needs a 'global_planner'"), std::string::npos) << output;
}

TEST(PlanCli, ASuccessTheGroundTruthRefutesIsAFailure) {
  // The voxel flight pipeline with no map yet: every point is unseen, which it reads as free, so
  // the plan straight through S1's pole succeeds on its field. The ground truth refutes it.
  const auto out = c3to_cli::fresh_folder("c3to_cli_plan_refuted");
  std::string output;
  ASSERT_EQ(run("plan --pipeline " + kExamples + "pipelines/flight_voxel.yaml --scenario " + kExamples +
                    "scenarios/s1_corridor_one_obstacle.yaml --out " + out.string(),
                &output),
            1)
      << output;
  const nlohmann::json j = read_json(out / "result.json");
  EXPECT_EQ(j["status"], "ok") << "the planning field's verdict stays as it was";
  EXPECT_EQ(j["planner_success"], true);
  EXPECT_EQ(j["success"], false) << "success claims safety, which the ground truth refutes";
  EXPECT_EQ(j["ground_truth_safe"], false);
  EXPECT_LT(j["min_clearance_m"].get<double>(), 0.3);
  EXPECT_NE(output.find("REFUTED BY THE GROUND TRUTH"), std::string::npos) << output;
}

// A scenario whose ground truth is a file (a wall across the path, as a mesh or as an OctoMap)
// beside a floor primitive; the pipeline's analytic field is given the floor alone and plans
// straight through the wall. The clearance comes from the whole ground truth, so it refutes the
// plan, whatever kind of file the wall is.
class PlanCliFileTruth : public ::testing::TestWithParam<const char*> {};

TEST_P(PlanCliFileTruth, RefutesAPlanThroughItsWall) {
  const std::string kind = GetParam();
  const auto dir = c3to_cli::fresh_folder("c3to_cli_plan_" + kind + "_truth");
  std::filesystem::create_directories(dir);
  {
    std::ofstream obj(dir / "wall.obj");  // a box x 4.9..5.1, y -3..3, z 0..3
    for (double x : {4.9, 5.1})
      for (double y : {-3.0, 3.0})
        for (double z : {0.0, 3.0}) obj << "v " << x << " " << y << " " << z << "\n";
    // Vertices 1..8: index = 1 + 4 * (x > 5) + 2 * (y > 0) + (z > 0).
    for (const char* f : {"1 2 4", "1 4 3", "5 7 8", "5 8 6", "1 5 6", "1 6 2", "3 4 8", "3 8 7", "1 3 7", "1 7 5",
                          "2 6 8", "2 8 4"})
      obj << "f " << f << "\n";
  }
  std::string output;
  std::string truth_file = "wall.obj";
  if (kind == "octomap") {
    truth_file = "wall.bt";
    ASSERT_EQ(run("map " + (dir / "wall.obj").string() + " --param resolution=0.1 -o " + (dir / truth_file).string(), &output), 0)
        << output;
  }
  std::ofstream(dir / "scenario.yaml") << "name: file_wall\nstart: [3.5, 0, 1.5]\n"
                                          "global_path: [[3.5, 0, 1.5], [4.5, 0, 1.5], [5.5, 0, 1.5], [6.3, 0, 1.5]]\n"
                                          "ground_truth_file: " << truth_file << "\nrobot_radius: 0.3\n"
                                          "world: [{type: plane, point: [0, 0, 0], normal: [0, 0, 1]}]\n";
  std::ifstream in(kExamples + "pipelines/ceres.yaml");
  std::string pipeline((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string field = "field: {plugin: analytic_field}";
  ASSERT_NE(pipeline.find(field), std::string::npos);
  pipeline.replace(pipeline.find(field), field.size(),
                   "field: {plugin: analytic_field, params: {world: \"world: [{type: plane, point: [0, 0, 0], normal: [0, 0, 1]}]\"}}");
  std::ofstream(dir / "floor_only.yaml") << pipeline;
  ASSERT_EQ(run("plan --pipeline " + (dir / "floor_only.yaml").string() + " --scenario " + (dir / "scenario.yaml").string() +
                    " --out " + (dir / "out").string(),
                &output),
            1)
      << output;
  const nlohmann::json j = read_json(dir / "out" / "result.json");
  EXPECT_EQ(j["planner_success"], true) << output;
  EXPECT_EQ(j["success"], false);
  EXPECT_EQ(j["ground_truth_safe"], false);
  // Inside the wall's voxels the OctoMap truth reads 0 up to float rounding (7e-10 under ASan's -O1).
  EXPECT_LE(j["min_clearance_m"].get<double>(), 1e-6) << "the trajectory crosses the wall";
  EXPECT_NE(output.find("REFUTED BY THE GROUND TRUTH"), std::string::npos) << output;

  // The default analytic field serves the same whole ground truth: it sees the wall and no plan
  // crosses it.
  ASSERT_NE(run("plan --pipeline " + kExamples + "pipelines/ceres.yaml --scenario " + (dir / "scenario.yaml").string() +
                    " --out " + (dir / "oracle").string(),
                &output),
            2)
      << output;
  const nlohmann::json oracle = read_json(dir / "oracle" / "result.json");
  EXPECT_EQ(oracle["ground_truth_safe"], true) << output;
}

INSTANTIATE_TEST_SUITE_P(Kinds, PlanCliFileTruth, ::testing::Values("mesh", "octomap"));

TEST(PlanCli, AFailedPlanKeepsTheAttemptedTrajectorysFigures) {
  // The pole field with the paper's five barrier samples and its free start passes 2 cm from a
  // pole: exit 1, the fallback's ground truth at the top level, the attempt's beside it.
  const auto out = c3to_cli::fresh_folder("c3to_cli_plan_poles");
  std::string output;
  ASSERT_EQ(run("plan --free-start --pipeline " + kExamples + "pipelines/ceres.yaml --scenario " + kExamples +
                    "scenarios/pole_field.yaml --out " + out.string(),
                &output),
            1)
      << output;
  const nlohmann::json j = read_json(out / "result.json");
  EXPECT_EQ(j["status"], "in_collision");
  EXPECT_LT(j["validation"]["min_clearance_m"].get<double>(), 0.1);
  ASSERT_TRUE(j["attempted"].is_object()) << j.dump(2);
  EXPECT_LT(j["attempted"]["min_clearance_m"].get<double>(), 0.1);
  EXPECT_GT(j["attempted"]["path_length_m"].get<double>(), 3.0);
  EXPECT_EQ(j["path_length_m"].get<double>(), 0.0) << "the fallback holds position";
  EXPECT_EQ(j["max_velocity"].get<double>(), 0.0) << "the fallback holds position";
  EXPECT_GT(j["attempted"]["max_velocity"].get<double>(), 0.5);
  EXPECT_GT(norm(j["attempted"]["start_velocity"]), 0.1) << "the attempt's free start";
  // The report's attempt section prints the attempt's own speed, not the fallback's.
  const std::size_t section = output.find("Ground truth of the attempted trajectory (not flown)");
  ASSERT_NE(section, std::string::npos) << output;
  char line[64];
  std::snprintf(line, sizeof(line), "Max velocity                %.3f m/s", j["attempted"]["max_velocity"].get<double>());
  EXPECT_NE(output.find(line, section), std::string::npos) << line << "\n" << output;
  EXPECT_NE(output.find("Max velocity                0.000 m/s"), std::string::npos) << "the fallback's, above";
  EXPECT_LT(output.find("Max velocity                0.000 m/s"), section) << output;
}

TEST(PlanCli, ANonFiniteCostEndsWithOneClearLine) {
  const auto path = std::filesystem::temp_directory_path() / "c3to_cli_alpha.yaml";
  std::ifstream in(kExamples + "pipelines/ceres.yaml");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  text.replace(text.find("alpha: 4"), 8, "alpha: 10000");
  std::ofstream(path) << text;
  const auto out = c3to_cli::fresh_folder("c3to_cli_plan_alpha");
  std::string output;
  EXPECT_EQ(run("plan --pipeline " + path.string() + " --out " + out.string(), &output), 1) << output;
  EXPECT_EQ(output.find("ResidualBlock"), std::string::npos) << output;
  EXPECT_EQ(output.find("Terminating"), std::string::npos) << output;
  EXPECT_EQ(output.find("-2.0"), std::string::npos) << output;
  EXPECT_NE(output.find("non_finite (FAILED)"), std::string::npos) << output;
  EXPECT_NE(output.find("term 'esdf_barrier': non-finite residual"), std::string::npos) << output;
  const nlohmann::json j = read_json(out / "result.json");
  EXPECT_EQ(j["status"], "non_finite");
  EXPECT_TRUE(j["stages"][1]["cost_final"].is_null());
}

TEST(PlanCli, PlanFailureAndBadInputExitCodes) {
  // A start inside the pole: the plan runs and fails (exit 1) with the status in result.json.
  const auto dir = std::filesystem::temp_directory_path();
  const auto scenario = dir / "c3to_cli_start_in_pole.yaml";
  std::ofstream(scenario) << "name: start_in_pole\nstart: [1.5, 0.15, 1.5]\n"
                             "global_path: [[1.5, 0.15, 1.5], [3, 0, 1.5]]\n"
                             "world: [{type: cylinder, centre: [1.5, 0.15, 2.0], radius: 0.3, height: 4.0}]\n";
  std::string output;
  const auto out = c3to_cli::fresh_folder("c3to_cli_fail");
  EXPECT_EQ(run("plan --scenario " + scenario.string() + " --out " + out.string(), &output), 1) << output;
  const nlohmann::json j = read_json(out / "result.json");
  EXPECT_FALSE(j["success"].get<bool>());
  EXPECT_EQ(j["status"], "start_in_collision");
  EXPECT_EQ(run("plan --scenario /nonexistent.yaml --out " + (dir / "c3to_cli_bad").string(), &output), 2) << output;
  EXPECT_NE(output.find("/nonexistent.yaml"), std::string::npos) << output;
}

// An --out folder holds one run's outputs: an earlier run's are replaced only with --force (so no
// stale plot or table stays beside new ones), a folder with files no run wrote is never touched,
// and a run that fails on its input leaves nothing behind.
TEST(PlanCli, AnOutputFolderHoldsTheOutputsOfOneRunOnly) {
  const auto out = c3to_cli::fresh_folder("c3to_cli_outputs_of_one_run");
  std::string output;
  ASSERT_EQ(run("plan --out " + out.string(), &output), 0) << output;
  EXPECT_EQ(run("plan --out " + out.string(), &output), 2) << output;
  EXPECT_NE(output.find("holds the outputs of an earlier run (result.json"), std::string::npos) << output;
  EXPECT_NE(output.find("--force"), std::string::npos) << output;

  ASSERT_EQ(run("fly --no-plots --force --max-time 2 --pipeline " + kExamples + "pipelines/flight_analytic.yaml --out " +
                    out.string(),
                &output),
            1)
      << output;
  EXPECT_TRUE(std::filesystem::exists(out / "flight.json")) << output;
  EXPECT_FALSE(std::filesystem::exists(out / "result.json")) << "the plan's outputs were replaced";
  EXPECT_FALSE(std::filesystem::exists(out / "trajectory.csv"));

  const auto own = c3to_cli::fresh_folder("c3to_cli_outputs_own_files");
  std::filesystem::create_directories(own);
  std::ofstream(own / "notes.txt") << "mine\n";
  EXPECT_EQ(run("plan --force --out " + own.string(), &output), 2) << output;
  EXPECT_NE(output.find("holds files that no c3to run wrote (notes.txt)"), std::string::npos) << output;
  EXPECT_TRUE(std::filesystem::exists(own / "notes.txt"));
  EXPECT_FALSE(std::filesystem::exists(own / "result.json"));

  const auto failed = c3to_cli::fresh_folder("c3to_cli_outputs_failed_run");
  EXPECT_EQ(run("plan --scenario /nonexistent.yaml --out " + failed.string(), &output), 2) << output;
  EXPECT_FALSE(std::filesystem::exists(failed)) << "a failed run removes the folder it created";
  std::filesystem::create_directories(failed);
  EXPECT_EQ(run("fly --scenario /nonexistent.yaml --out " + failed.string(), &output), 2) << output;
  EXPECT_TRUE(std::filesystem::is_empty(failed)) << "a folder that was there stays, empty";
}

}  // namespace
