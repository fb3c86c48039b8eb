// The command line: `c3to validate` on the example pipelines, `c3to plan` with the embedded
// defaults and with files, and its outputs.

#include "cli_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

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

// A generated scenario (a forest) is planned in the world its generator makes (written to
// DIR/world.yaml for the analytic field), as c3to fly flies it.
TEST(PlanCli, PlansAGeneratedScenarioInTheWorldItsGeneratorMakes) {
  const auto out = c3to_cli::fresh_folder("c3to_cli_plan_forest");
  std::string output;
  ASSERT_EQ(run("plan --scenario " + kExamples + "scenarios/forest.yaml --out " + out.string(), &output), 0) << output;
  const nlohmann::json j = read_json(out / "result.json");
  EXPECT_TRUE(j["success"].get<bool>()) << output;
  EXPECT_TRUE(std::filesystem::exists(out / "world.yaml"));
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

// A scenario whose ground truth is a mesh file (a wall across the path) and whose world holds only
// the floor: the analytic field of ceres.yaml knows the floor alone and plans straight through
// the wall; the clearance comes from the mesh, so the ground truth refutes the plan.
TEST(PlanCli, AMeshGroundTruthRefutesAPlanThroughItsWall) {
  const auto dir = c3to_cli::fresh_folder("c3to_cli_plan_mesh_truth");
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
  std::ofstream(dir / "scenario.yaml") << "name: mesh_wall\nstart: [3.5, 0, 1.5]\n"
                                          "global_path: [[3.5, 0, 1.5], [4.5, 0, 1.5], [5.5, 0, 1.5], [6.3, 0, 1.5]]\n"
                                          "ground_truth_file: wall.obj\nrobot_radius: 0.3\n"
                                          "world: [{type: plane, point: [0, 0, 0], normal: [0, 0, 1]}]\n";
  std::string output;
  ASSERT_EQ(run("plan --pipeline " + kExamples + "pipelines/ceres.yaml --scenario " + (dir / "scenario.yaml").string() +
                    " --out " + (dir / "out").string(),
                &output),
            1)
      << output;
  const nlohmann::json j = read_json(dir / "out" / "result.json");
  EXPECT_EQ(j["planner_success"], true) << output;
  EXPECT_EQ(j["success"], false);
  EXPECT_EQ(j["ground_truth_safe"], false);
  EXPECT_LT(j["min_clearance_m"].get<double>(), 0.0) << "the trajectory crosses the mesh's wall";
  EXPECT_NE(output.find("REFUTED BY THE GROUND TRUTH"), std::string::npos) << output;
}

TEST(PlanCli, AFailedPlanKeepsTheAttemptedTrajectorysFigures) {
  // The pole field with the paper's five barrier samples passes 2 cm from a pole: exit 1, the
  // fallback's ground truth at the top level, the attempt's beside it.
  const auto out = c3to_cli::fresh_folder("c3to_cli_plan_poles");
  std::string output;
  ASSERT_EQ(run("plan --pipeline " + kExamples + "pipelines/ceres.yaml --scenario " + kExamples +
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
  EXPECT_NE(output.find("attempted trajectory"), std::string::npos) << output;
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
