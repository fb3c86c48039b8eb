// `c3to bench` as a user runs it: every output of a tiny matrix, the OMPL log read by OMPL's own
// ompl_benchmark_statistics, shard + merge = unsharded, one row rerun alone, override paths
// validated with file:line:column, a failing configuration kept as a row, and the accuracy mode.

#include "cli_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kTiny = C3TO_SOURCE_DIR "/tests/bench/data/tiny.yaml";
const std::string kAccuracy = C3TO_SOURCE_DIR "/tests/bench/data/accuracy.yaml";

// ctest runs every test in its own process, several at once: each process gets its own folders.
fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("c3to_bench_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  return dir;
}

json read_json(const fs::path& path) {
  std::ifstream in(path);
  return json::parse(in);
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A copy of a bench file of tests/bench/data/ with `from` replaced by `to`.
std::string bench_variant(const std::string& name, const std::string& from, const std::string& to,
                          const std::string& source) {
  std::string text = read_text(source);
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  const fs::path path = fs::path(C3TO_BUILD_DIR) / "tests_bench" / "data" / (std::to_string(getpid()) + "_" + name);
  fs::create_directories(path.parent_path());
  std::string relocated = text;
  // The copy lives in the build tree: point its relative paths at the source tree.
  for (auto p = relocated.find("../../../"); p != std::string::npos; p = relocated.find("../../../", p)) {
    relocated.replace(p, 9, C3TO_SOURCE_DIR "/");
  }
  std::ofstream(path) << relocated;
  return path.string();
}

bool is_png(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  return in && std::string(magic + 1, 3) == "PNG" && fs::file_size(path) > 1000;
}

// Metrics that depend on the computation only (not on the clock).
void expect_same_deterministic(const json& a, const json& b) {
  ASSERT_EQ(a["index"], b["index"]);
  EXPECT_EQ(a["configuration"], b["configuration"]);
  EXPECT_EQ(a["scenario"], b["scenario"]);
  EXPECT_EQ(a["seed"], b["seed"]);
  EXPECT_EQ(a["status"], b["status"]);
  EXPECT_EQ(a["success"], b["success"]);
  EXPECT_EQ(a["trajectory"], b["trajectory"]);
  for (const auto& [name, value] : a["metrics"].items()) {
    if (name.size() > 3 && name.compare(name.size() - 3, 3, "_ms") == 0) continue;
    EXPECT_EQ(value, b["metrics"][name]) << "run " << a["index"] << " metric " << name;
  }
  EXPECT_EQ(a["loop_times_ms"].size(), b["loop_times_ms"].size());
}

// One `c3to bench` run (with plots) shared by the tests of a suite; `Bench` names the bench file
// and the output folder.
template <class Bench>
class SharedBenchRun : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fresh_dir(Bench::folder()));
    outcome_ = new c3to_cli::Outcome(c3to_cli::run("bench " + Bench::file() + " --out " + dir_->string()));
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete outcome_;
  }
  static fs::path* dir_;
  static c3to_cli::Outcome* outcome_;
};
template <class Bench>
fs::path* SharedBenchRun<Bench>::dir_ = nullptr;
template <class Bench>
c3to_cli::Outcome* SharedBenchRun<Bench>::outcome_ = nullptr;

struct TinyBench {
  static std::string file() { return kTiny; }
  static std::string folder() { return "full"; }
};
using BenchCli = SharedBenchRun<TinyBench>;

TEST_F(BenchCli, WritesEveryOutputOfATinyMatrix) {
  ASSERT_EQ(outcome_->exit_code, 0) << outcome_->output;
  const json results = read_json(*dir_ / "results.json");
  ASSERT_EQ(results["rows"].size(), 16u);  // 4 configurations x 2 scenarios x 2 seeds
  EXPECT_EQ(results["bench"]["run_count"], 16);
  for (const char* key : {"git_revision", "cpu_model", "cpu_isa", "build_type", "cxx_flags", "command"}) {
    EXPECT_FALSE(results["provenance"][key].get<std::string>().empty()) << key;
  }
  for (const json& c : results["bench"]["configurations"]) EXPECT_NE(c["pipeline_text"].get<std::string>().find("stages:"), std::string::npos);

  std::istringstream csv(read_text(*dir_ / "results.csv"));
  std::string line;
  int lines = 0;
  while (std::getline(csv, line)) ++lines;
  EXPECT_EQ(lines, 17);

  const std::string summary = read_text(*dir_ / "summary.md");
  for (const char* part : {"## S1", "## S2", "paper loop mean / min / max ms", "AMD Ryzen 7 7735HS", "268 / 184 / 374",
                           "git revision", "Rerun any row alone", "## Runs without success", "## Pipelines"}) {
    EXPECT_NE(summary.find(part), std::string::npos) << part;
  }
  for (const char* log : {"ompl/S1.log", "ompl/S2.log"}) EXPECT_TRUE(fs::exists(*dir_ / log)) << log;
  for (const char* png : {"loop_time.png", "clearance_vs_length.png", "success_rate.png", "topview_S1.png", "topview_S2.png"}) {
    EXPECT_TRUE(is_png(*dir_ / "plots" / png)) << png;
  }
  EXPECT_NE(outcome_->output.find("ETA"), std::string::npos) << outcome_->output;
}

TEST_F(BenchCli, AFailingConfigurationIsARowWithItsStatus) {
  ASSERT_EQ(outcome_->exit_code, 0) << outcome_->output;
  const json results = read_json(*dir_ / "results.json");
  int broken = 0, ok = 0;
  for (const json& row : results["rows"]) {
    if (row["configuration"] == "broken") {
      ++broken;
      EXPECT_EQ(row["status"], "setup_failed");
      EXPECT_FALSE(row["success"].get<bool>());
      EXPECT_NE(row["message"].get<std::string>().find("/nonexistent/world.yaml"), std::string::npos) << row["message"];
    } else {
      ok += row["success"].get<bool>();
      EXPECT_GT(row["metrics"]["gt_min_clearance_m"].get<double>(), 0.0);
      EXPECT_EQ(row["loop_times_ms"].size(), 3u);
    }
  }
  EXPECT_EQ(broken, 4);
  EXPECT_EQ(ok, 12);
}

TEST_F(BenchCli, OmplBenchmarkStatisticsReadsTheLogIntoItsDatabase) {
  ASSERT_EQ(outcome_->exit_code, 0) << outcome_->output;
  const fs::path db = *dir_ / "benchmark.db";
  fs::remove(db);
  const std::string command = "/usr/bin/ompl_benchmark_statistics " + (*dir_ / "ompl/S1.log").string() + " " +
                              (*dir_ / "ompl/S2.log").string() + " -d " + db.string() + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buffer[512];
  while (std::fgets(buffer, sizeof(buffer), pipe)) output += buffer;
  ASSERT_EQ(pclose(pipe), 0) << output;
  // Count what the database holds with Python's sqlite3 (no SQLite client needed).
  const std::string query = "/usr/bin/python3 -c \"import sqlite3; c = sqlite3.connect('" + db.string() +
                            "'); print(c.execute('select count(*) from runs').fetchone()[0], "
                            "c.execute('select count(*) from experiments').fetchone()[0], "
                            "c.execute('select count(*) from plannerConfigs').fetchone()[0], "
                            "c.execute('select count(*) from runs where solved = 1 and gt_min_clearance_m > 0').fetchone()[0])\"";
  pipe = popen(query.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string counts;
  while (std::fgets(buffer, sizeof(buffer), pipe)) counts += buffer;
  ASSERT_EQ(pclose(pipe), 0) << counts;
  EXPECT_EQ(counts, "16 2 4 12\n");  // every run; one experiment per scenario; 4 planners
}

TEST_F(BenchCli, ShardsMergedEqualTheUnshardedRun) {
  ASSERT_EQ(outcome_->exit_code, 0) << outcome_->output;
  std::string dirs;
  for (int k = 1; k <= 3; ++k) {
    const fs::path dir = fresh_dir("shard" + std::to_string(k));
    const auto shard = c3to_cli::run("bench " + kTiny + " --no-plots --shard " + std::to_string(k) + "/3 --out " + dir.string());
    ASSERT_EQ(shard.exit_code, 0) << shard.output;
    const json rows = read_json(dir / "results.json")["rows"];
    for (const json& row : rows) EXPECT_EQ(row["index"].get<int>() % 3, k - 1);
    dirs += " " + dir.string();
  }
  const fs::path merged = fresh_dir("merged");
  const auto merge = c3to_cli::run("bench merge" + dirs + " --no-plots --out " + merged.string());
  ASSERT_EQ(merge.exit_code, 0) << merge.output;
  const json a = read_json(*dir_ / "results.json")["rows"];
  const json b = read_json(merged / "results.json")["rows"];
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    expect_same_deterministic(a[i], b[i]);
    if (a[i]["success"].get<bool>()) {
      EXPECT_TRUE(std::isfinite(b[i]["metrics"]["loop_median_ms"].get<double>()));
    }
  }
  for (const char* file : {"results.csv", "summary.md", "ompl/S1.log", "ompl/S2.log"}) EXPECT_TRUE(fs::exists(merged / file)) << file;

  // A slice given twice is refused.
  const auto twice = c3to_cli::run("bench merge" + dirs + dirs.substr(0, dirs.find(' ', 1)) + " --no-plots --out " +
                                   fresh_dir("twice").string());
  EXPECT_EQ(twice.exit_code, 2) << twice.output;
  EXPECT_NE(twice.output.find("is also in"), std::string::npos) << twice.output;
}

TEST_F(BenchCli, OneRowRerunsAloneWithTheSameResult) {
  ASSERT_EQ(outcome_->exit_code, 0) << outcome_->output;
  const fs::path dir = fresh_dir("rerun");
  const auto rerun = c3to_cli::run("bench " + kTiny + " --no-plots --run 6 --out " + dir.string());
  ASSERT_EQ(rerun.exit_code, 0) << rerun.output;
  const json rows = read_json(dir / "results.json")["rows"];
  ASSERT_EQ(rows.size(), 1u);
  expect_same_deterministic(read_json(*dir_ / "results.json")["rows"][6], rows[0]);
}

TEST(BenchCliGrid, GridPlannersRunInTheWindowAsBaselines) {
  const fs::path dir = fresh_dir("grid");
  const auto outcome = c3to_cli::run("bench " C3TO_SOURCE_DIR "/tests/bench/data/grid_baseline.yaml --no-plots --out " + dir.string());
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  const json results = read_json(dir / "results.json");
  const json& rows = results["rows"];
  ASSERT_EQ(rows.size(), 4u);
  const json& optimiser = rows[0];
  ASSERT_EQ(optimiser["status"], "ok") << optimiser["message"];
  for (int i = 1; i < 4; ++i) {
    const json& row = rows[i];
    EXPECT_EQ(row["status"], "ok") << row["configuration"] << ": " << row["message"];
    EXPECT_TRUE(row["success"].get<bool>());
    // In the same window, the same local goal as the optimiser's (the 12 m window's is further).
    if (i != 2) {
      EXPECT_NEAR(row["trajectory"].back()[0].get<double>(), optimiser["trajectory"].back()[0].get<double>(), 0.05);
    }
    EXPECT_GT(row["metrics"]["gt_min_clearance_m"].get<double>(), 0.3);  // robot_radius
    EXPECT_GT(row["metrics"]["path_length_m"].get<double>(), 3.0);
    EXPECT_TRUE(row["metrics"]["max_velocity"].is_null());  // a polyline has no time law
    EXPECT_GT(row["metrics"]["field_points"].get<double>(), 1000.0);  // the window's grid cells
  }
  // The grid grows with the window's volume: 8 x the cells for twice the edges.
  EXPECT_NEAR(rows[2]["metrics"]["field_points"].get<double>() / rows[1]["metrics"]["field_points"].get<double>(), 8.0, 1.0);
  EXPECT_NE(fs::exists(dir / "summary.md") ? read_text(dir / "summary.md").find("loop time along each grid axis") : std::string::npos,
            std::string::npos);
}

TEST(BenchCliFly, OneClosedLoopFlightPerRunOnFixedAndGeneratedScenarios) {
  const fs::path dir = fresh_dir("fly");
  const auto outcome = c3to_cli::run("bench " C3TO_SOURCE_DIR "/tests/bench/data/fly.yaml --no-plots --out " + dir.string());
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  const json results = read_json(dir / "results.json");
  const json& rows = results["rows"];
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1]["scenario"], "forest seed=1");
  EXPECT_EQ(rows[2]["scenario"], "forest seed=2");
  // Two seeds, two forests.
  EXPECT_NE(results["bench"]["scenarios"][1]["world"], results["bench"]["scenarios"][2]["world"]);
  const std::vector<std::string> statuses = {"reached_goal",      "collision",     "time_limit",
                                             "no_progress",       "oscillation",   "dynamic_limits_exceeded",
                                             "no_global_path"};
  for (const json& row : rows) {
    EXPECT_EQ(row["mode"], "fly");
    EXPECT_NE(std::find(statuses.begin(), statuses.end(), row["status"].get<std::string>()), statuses.end()) << row["status"];
    EXPECT_GT(row["metrics"]["plans"].get<double>(), 5.0);
    EXPECT_EQ(row["loop_times_ms"].size(), static_cast<std::size_t>(row["metrics"]["plans"].get<double>()));
    EXPECT_GT(row["metrics"]["flight_time_s"].get<double>(), 5.0);
    EXPECT_EQ(row["success"].get<bool>(), row["status"] == "reached_goal");
  }
  // S1 on the exact field: the flight reaches the end of the 10 m path without collision.
  const json& s1 = rows[0];
  EXPECT_EQ(s1["status"], "reached_goal") << s1["message"];
  EXPECT_EQ(s1["metrics"]["collisions"].get<double>(), 0.0);
  EXPECT_GT(s1["metrics"]["path_length_m"].get<double>(), 9.0);
  EXPECT_LT(s1["metrics"]["goal_error_m"].get<double>(), 0.3);
  EXPECT_GT(s1["metrics"]["gt_min_clearance_m"].get<double>(), 0.3);
  // The exact field plans on the truth: it never reads an obstacle farther than it is.
  EXPECT_LT(s1["metrics"]["field_overestimate_max_m"].get<double>(), 1e-6);
  // The forest's two seeds are one table, their runs pooled, their statuses counted.
  const std::string summary = read_text(dir / "summary.md");
  EXPECT_NE(summary.find("## forest ("), std::string::npos) << summary;
  EXPECT_NE(summary.find("2 generated scenarios pooled: forest seed=1 ... forest seed=2"), std::string::npos) << summary;
  EXPECT_EQ(summary.find("## forest seed=1"), std::string::npos) << summary;
  const auto forest_runs = std::count_if(rows.begin(), rows.end(), [](const json& row) {
    return row["scenario"].get<std::string>().rfind("forest", 0) == 0 && row["success"].get<bool>();
  });
  EXPECT_NE(summary.find("| " + std::to_string(forest_runs) + "/2 |"), std::string::npos) << summary;
}

// A bench killed part way (a job's time limit) keeps every run it finished: the outputs are
// written after each run, each file replaced whole. The bench is stopped as soon as its first
// summary.md (the last output a run writes) is there, with nine forests to go.
TEST(BenchCliFly, ABenchStoppedPartWayKeepsTheRunsItFinished) {
  const fs::path dir = fresh_dir("fly_stopped");
  const std::string bench = bench_variant("stopped.yaml", "seeds: [1, 2]", "seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]",
                                          C3TO_SOURCE_DIR "/tests/bench/data/fly.yaml");
  const std::string summary_file = (dir / "summary.md").string();
  const std::string script = std::string(C3TO_EXE) + " bench " + bench + " --no-plots --out " + dir.string() +
                             " > /dev/null 2>&1 & pid=$!; " +
                             "while kill -0 $pid 2> /dev/null && ! [ -s " + summary_file + " ]; do sleep 0.01; done; " +
                             "kill -9 $pid 2> /dev/null && echo stopped; wait $pid; true";
  FILE* shell = popen(("bash -c '" + script + "' 2> /dev/null").c_str(), "r");
  ASSERT_NE(shell, nullptr);
  char said[64] = {};
  const bool stopped = std::fgets(said, sizeof said, shell) != nullptr && std::string(said) == "stopped\n";
  pclose(shell);
  ASSERT_TRUE(stopped) << "the bench ended before it wrote a summary";
  const json rows = read_json(dir / "results.json")["rows"];
  ASSERT_GE(rows.size(), 1u);
  EXPECT_LT(rows.size(), 11u);
  EXPECT_EQ(rows[0]["index"], 0);
  EXPECT_EQ(rows[0]["status"], "reached_goal") << rows[0]["message"];
  // The summary is the one of the same run, or of the one before when the stop came while the
  // next run's outputs were being written.
  const std::string summary = read_text(dir / "summary.md");
  const bool same = summary.find("from " + std::to_string(rows.size()) + " of the matrix's 11 runs") != std::string::npos;
  const bool previous = summary.find("from " + std::to_string(rows.size() - 1) + " of the matrix's 11 runs") != std::string::npos;
  EXPECT_TRUE(same || previous) << summary;
}

TEST(BenchCliFly, APriorSurveyIsScannedBeforeTakeOffAndANegativeSpacingIsAnError) {
  const fs::path dir = fresh_dir("fly_survey");
  fs::create_directories(dir);
  const fs::path file = dir / "survey.yaml";
  auto write = [&](const std::string& spacing) {
    std::ofstream(file) << "name: survey\nmode: fly\nflight: {max_time_s: 0.5, prior_survey_m: " << spacing
                        << "}\npipelines:\n  - {file: " C3TO_SOURCE_DIR "/examples/pipelines/flight_voxel.yaml}\n"
                        << "scenarios:\n  - {file: " C3TO_SOURCE_DIR "/examples/scenarios/s1_corridor_one_obstacle.yaml}\n";
  };
  write("4");
  const auto outcome = c3to_cli::run("bench " + file.string() + " --no-plots --out " + (dir / "out").string());
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  const json rows = read_json(dir / "out" / "results.json")["rows"];
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0]["metrics"]["survey_scans"].get<double>(), 4.0);  // x = 0, 4, 8 and the path's end
  write("-1");
  const auto bad = c3to_cli::run("bench " + file.string() + " --no-plots --out " + (dir / "bad").string());
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("parameter 'prior_survey_m' in 'flight' must be a finite double >= 0"), std::string::npos)
      << bad.output;
  EXPECT_NE(bad.output.find(file.string() + ":"), std::string::npos) << bad.output;
}

TEST(BenchCliPlan, ASuccessOnThePlanningFieldWithinTheScenariosRobotRadiusIsACollision) {
  // A point-robot pipeline (robot_radius 0 by override) passes S1's pole 0.12 m away: a success
  // on its field, a collision for the scenario's 0.3 m robot, as a flight would count it.
  const fs::path dir = fresh_dir("point_robot");
  const auto outcome =
      c3to_cli::run("bench " C3TO_SOURCE_DIR "/tests/bench/data/point_robot.yaml --no-plots --out " + dir.string());
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  const json results = read_json(dir / "results.json");
  const json& row = results["rows"][0];
  EXPECT_EQ(row["status"], "in_collision_ground_truth");
  EXPECT_FALSE(row["success"].get<bool>());
  EXPECT_EQ(row["metrics"]["collisions"].get<double>(), 1.0);
  EXPECT_GT(row["metrics"]["gt_min_clearance_m"].get<double>(), 0.0) << "outside the pole, within the radius";
  EXPECT_LT(row["metrics"]["gt_min_clearance_m"].get<double>(), 0.3);
  EXPECT_GE(row["metrics"]["planned_min_clearance_m"].get<double>(), 0.0) << "safe for a point on its field";
}

// An edit of a bench file that `c3to bench` must refuse, naming the edited file and a line.
struct BadEdit {
  const char* from;
  const char* to;
  const char* expect;  ///< a part of the message
};

// `line` empty: any line of the file.
void expect_refused(const BadEdit& edit, const std::string& source, const std::string& line = "") {
  const std::string file = bench_variant("bad.yaml", edit.from, edit.to, source);
  const auto outcome = c3to_cli::run("bench " + file + " --no-plots --out " + fresh_dir("bad").string());
  EXPECT_EQ(outcome.exit_code, 2) << edit.to << "\n" << outcome.output;
  EXPECT_NE(outcome.output.find(file + ":" + line), std::string::npos) << edit.to << "\n" << outcome.output;  // file:line:column
  EXPECT_NE(outcome.output.find(edit.expect), std::string::npos) << edit.to << "\n" << outcome.output;
}

TEST(BenchCliErrors, OverridePathsAreValidatedWithFileLineColumn) {
  const BadEdit cases[] = {
      {"stages[1].solver.params.max_iterations", "stages[1].solver.params.max_iteratons", "did you mean 'max_iterations'?"},
      {"stages[1].solver.params.max_iterations", "stages[2].solver.params.max_iterations", "has 2 entries"},
      {"stages[1].solver.params.max_iterations", "stage[1].solver.params.max_iterations", "did you mean 'stages'?"},
      {"stages[1].costs[1].sigma", "stages[1].costs[1].sigmaa", "did you mean 'sigma'?"},
      {"values: [30, 10]", "values: [30, -10]", "max_iterations"},
      {"field.params.world_file: /nonexistent/world.yaml", "field.plugin: analytic_feld", "did you mean 'analytic_field'?"},
      {"field.params.world_file: /nonexistent/world.yaml", "robot_radius: -0.1", "'robot_radius' must be a length >= 0 m"},
      {"field.params.world_file: /nonexistent/world.yaml", "unknown_is_free: maybe", "'unknown_is_free' must be true or false"},
  };
  for (const BadEdit& edit : cases) expect_refused(edit, kTiny);
}

// The accuracy mode on the exact field, a coarse voxel ESDF and a broken field.
struct AccuracyBench {
  static std::string file() { return kAccuracy; }
  static std::string folder() { return "accuracy"; }
};
using BenchAccuracy = SharedBenchRun<AccuracyBench>;

const json& row(const json& results, const std::string& configuration) {
  for (const json& r : results["rows"]) {
    if (r["configuration"] == configuration) return r;
  }
  ADD_FAILURE() << "no row " << configuration;
  return results["rows"][0];
}

TEST_F(BenchAccuracy, WritesEveryOutputWithEveryMask) {
  ASSERT_EQ(outcome_->exit_code, 0) << outcome_->output;
  const json results = read_json(*dir_ / "results.json");
  ASSERT_EQ(results["rows"].size(), 3u);
  EXPECT_EQ(results["bench"]["mode"], "accuracy");
  EXPECT_EQ(results["bench"]["accuracy"]["resolution"].get<double>(), 0.2);
  std::istringstream csv(read_text(*dir_ / "results.csv"));
  std::string header;
  std::getline(csv, header);
  for (const char* column : {"accuracy_points", "accuracy_mae_m", "accuracy_rmse_m", "accuracy_bias_m", "accuracy_p95_m",
                             "accuracy_max_m", "accuracy_strict_points", "accuracy_strict_mae_m", "accuracy_swept_points",
                             "accuracy_swept_mae_m"}) {
    EXPECT_NE(header.find(std::string(",") + column + ","), std::string::npos) << column;
  }
  const std::string summary = read_text(*dir_ / "summary.md");
  const std::string voxel_points = std::to_string(row(results, "voxel")["metrics"]["accuracy_points"].get<long>());
  const std::string strict_points = std::to_string(row(results, "voxel")["metrics"]["accuracy_strict_points"].get<long>());
  const std::string swept_points = std::to_string(row(results, "voxel")["metrics"]["accuracy_swept_points"].get<long>());
  for (const std::string& part : {std::string("## sim"), std::string("| mask | points | MAE mm | RMSE mm | bias mm | p95 mm | max mm |"),
                                  std::string("| voxel | observed, 0 ≤ d < 1.8 m | ") + voxel_points + " |",
                                  std::string("| voxel | strict: and estimate > 0 | ") + strict_points + " |",
                                  std::string("| voxel | swept by a mapping ray, 0 ≤ d < 1.8 m, any status | ") + swept_points + " |",
                                  std::string("git revision"), std::string("## Runs without success"), std::string("## Pipelines")}) {
    EXPECT_NE(summary.find(part), std::string::npos) << part << "\n" << summary;
  }
  EXPECT_EQ(summary.find("loop mean ms"), std::string::npos) << "nothing is planned";
  EXPECT_TRUE(fs::exists(*dir_ / "ompl/sim.log"));
  EXPECT_TRUE(is_png(*dir_ / "plots" / "accuracy.png"));
}

TEST_F(BenchAccuracy, TheExactFieldHasNoErrorAndTheVoxelFieldSome) {
  ASSERT_EQ(outcome_->exit_code, 0) << outcome_->output;
  const json results = read_json(*dir_ / "results.json");
  const json& exact = row(results, "exact")["metrics"];
  ASSERT_EQ(row(results, "exact")["status"], "ok") << row(results, "exact")["message"];
  EXPECT_GT(exact["accuracy_points"].get<double>(), 0.0);
  // The exact field knows every point of its world's bounds (the evaluation box).
  EXPECT_EQ(exact["accuracy_points"], exact["accuracy_in_range_points"]);
  EXPECT_LT(exact["accuracy_in_range_points"].get<double>(), exact["accuracy_grid_points"].get<double>());
  for (const char* name : {"accuracy_mae_m", "accuracy_rmse_m", "accuracy_bias_m", "accuracy_p95_m", "accuracy_max_m",
                           "accuracy_strict_mae_m", "accuracy_strict_max_m"}) {
    EXPECT_LT(std::abs(exact[name].get<double>()), 1e-6) << name;
  }
  const json& voxel = row(results, "voxel")["metrics"];
  ASSERT_EQ(row(results, "voxel")["status"], "ok") << row(results, "voxel")["message"];
  EXPECT_GT(voxel["accuracy_points"].get<double>(), 0.0);
  EXPECT_LT(voxel["accuracy_points"].get<double>(), voxel["accuracy_in_range_points"].get<double>()) << "two scans see part";
  const double mae = voxel["accuracy_mae_m"].get<double>();
  EXPECT_TRUE(std::isfinite(mae) && mae > 0.0) << mae;
  EXPECT_GE(voxel["accuracy_rmse_m"].get<double>(), mae);
  EXPECT_GE(voxel["accuracy_max_m"].get<double>(), voxel["accuracy_p95_m"].get<double>());
  EXPECT_GT(voxel["map_update_ms"].get<double>(), 0.0);
  EXPECT_GT(voxel["field_memory_bytes"].get<double>(), 0.0);
  for (const json& r : results["rows"]) {
    if (!r["success"].get<bool>()) continue;
    EXPECT_LE(r["metrics"]["accuracy_strict_points"].get<double>(), r["metrics"]["accuracy_points"].get<double>())
        << r["configuration"];
  }
}

// The ray-swept mask is a property of the scans, not of the field: every field is measured on the
// same points there, including those a field does not report as observed.
TEST_F(BenchAccuracy, TheRaySweptMaskHoldsTheSamePointsForEveryField) {
  ASSERT_EQ(outcome_->exit_code, 0) << outcome_->output;
  const json results = read_json(*dir_ / "results.json");
  const json& exact = row(results, "exact")["metrics"];
  const json& voxel = row(results, "voxel")["metrics"];
  const double swept = exact["accuracy_swept_points"].get<double>();
  EXPECT_GT(swept, 0.0);
  EXPECT_LT(swept, exact["accuracy_in_range_points"].get<double>()) << "two scans sweep part of the box";
  EXPECT_EQ(voxel["accuracy_swept_points"].get<double>(), swept);
  EXPECT_NE(voxel["accuracy_points"].get<double>(), swept) << "the voxel field's own observed set is another one";
  for (const char* name : {"accuracy_swept_mae_m", "accuracy_swept_max_m"}) {
    EXPECT_LT(std::abs(exact[name].get<double>()), 1e-6) << name;
    EXPECT_GT(voxel[name].get<double>(), 0.0) << name;
  }
}

TEST_F(BenchAccuracy, AFieldThatCannotBeBuiltIsARow) {
  ASSERT_EQ(outcome_->exit_code, 0) << outcome_->output;
  const json results = read_json(*dir_ / "results.json");
  const json& broken = row(results, "broken");
  EXPECT_EQ(broken["status"], "setup_failed");
  EXPECT_FALSE(broken["success"].get<bool>());
  EXPECT_NE(broken["message"].get<std::string>().find("/nonexistent/world.yaml"), std::string::npos) << broken["message"];
  EXPECT_TRUE(broken["metrics"]["accuracy_mae_m"].is_null());
}

TEST_F(BenchAccuracy, ShardsMergedKeepTheEvaluationGrid) {
  ASSERT_EQ(outcome_->exit_code, 0) << outcome_->output;
  std::string dirs;
  for (int k = 1; k <= 2; ++k) {
    const fs::path dir = fresh_dir("accuracy_shard" + std::to_string(k));
    const auto shard = c3to_cli::run("bench " + kAccuracy + " --no-plots --shard " + std::to_string(k) + "/2 --out " + dir.string());
    ASSERT_EQ(shard.exit_code, 0) << shard.output;
    dirs += " " + dir.string();
  }
  const fs::path merged = fresh_dir("accuracy_merged");
  const auto merge = c3to_cli::run("bench merge" + dirs + " --no-plots --out " + merged.string());
  ASSERT_EQ(merge.exit_code, 0) << merge.output;
  auto grid_line = [](const std::string& summary) {
    const auto at = summary.find("Evaluation grid:");
    return at == std::string::npos ? std::string() : summary.substr(at, summary.find('\n', at) - at);
  };
  const std::string full = grid_line(read_text(*dir_ / "summary.md"));
  EXPECT_NE(full.find("(-5, -5, -1) .. (5, 5, 6) m at 0.2 m"), std::string::npos) << full;
  EXPECT_EQ(grid_line(read_text(merged / "summary.md")), full);
  const json a = read_json(*dir_ / "results.json")["rows"];
  const json b = read_json(merged / "results.json")["rows"];
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) expect_same_deterministic(a[i], b[i]);
}

TEST(BenchAccuracyBox, AGivenBoxIsTheGrid) {
  const std::string file = bench_variant("accuracy_box.yaml", "accuracy: {resolution: 0.2, range: 1.8}",
                                         "accuracy: {resolution: 0.25, range: 1.0, box_min: [-2, -2, 0.5], box_max: [2, 2, 3.5]}",
                                         kAccuracy);
  const fs::path dir = fresh_dir("accuracy_box");
  const auto outcome = c3to_cli::run("bench " + file + " --no-plots --run 0 --out " + dir.string());
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  const json exact = read_json(dir / "results.json")["rows"][0]["metrics"];
  EXPECT_EQ(exact["accuracy_grid_points"].get<double>(), (4.0 / 0.25) * (4.0 / 0.25) * (3.0 / 0.25));
  EXPECT_GT(exact["accuracy_points"].get<double>(), 0.0);
  EXPECT_LT(exact["accuracy_max_m"].get<double>(), 1e-6);
}

// A window is a box of its size centred on each scenario's start (the sim world's: -3, -1.5, 1.5).
TEST(BenchAccuracyBox, AWindowIsCentredOnTheStart) {
  const std::string file = bench_variant("accuracy_window.yaml", "accuracy: {resolution: 0.2, range: 1.8}",
                                         "accuracy: {resolution: 0.25, range: 1.8, window: [2, 2, 3]}", kAccuracy);
  const fs::path dir = fresh_dir("accuracy_window");
  const auto outcome = c3to_cli::run("bench " + file + " --no-plots --run 0 --out " + dir.string());
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  const json exact = read_json(dir / "results.json")["rows"][0]["metrics"];
  EXPECT_EQ(exact["accuracy_grid_points"].get<double>(), (2.0 / 0.25) * (2.0 / 0.25) * (3.0 / 0.25));
  EXPECT_GT(exact["accuracy_points"].get<double>(), 0.0);
  EXPECT_LT(exact["accuracy_max_m"].get<double>(), 1e-6);
  EXPECT_NE(read_text(dir / "summary.md").find("(-4, -2.5, 0) .. (-2, -0.5, 3) m"), std::string::npos) << "the window";
}

// Scans along the global path: its waypoints within path_length of path, one every path_spacing
// (the sim world's path: 3.35 m to its second waypoint, 5.9 m to its third).
TEST(BenchAccuracyBox, ScansAlongThePathTakeItsWaypointsEverySpacingUpToTheLength) {
  const std::string file = bench_variant("accuracy_path_scans.yaml", "scans: [[-3.0, -1.5, 1.5], [2.5, -2.5, 1.0]]",
                                         "scans: {path_spacing: 2.0, path_length: 4.0}", kAccuracy);
  const fs::path dir = fresh_dir("accuracy_path_scans");
  const auto outcome = c3to_cli::run("bench " + file + " --no-plots --run 0 --out " + dir.string());
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  const json scans = read_json(dir / "results.json")["bench"]["scenarios"][0]["scans"];
  EXPECT_EQ(scans, json::parse("[[-3.0, -1.5, 1.5], [0.0, -3.0, 1.5]]")) << scans;
}

TEST(BenchAccuracyErrors, BadAccuracyKeysAndValuesNameFileLineAndKey) {
  const std::string block = "accuracy: {resolution: 0.2, range: 1.8}";
  const BadEdit cases[] = {
      {"resolution: 0.2", "resolutoin: 0.2", "did you mean 'resolution'?"},
      {"resolution: 0.2", "resolution: -0.2", "'accuracy.resolution' must be > 0"},
      {"range: 1.8", "range: far", "'accuracy.range' must be a finite number"},
      {"range: 1.8", "range: 1.8, box_min: [0, 0, 0]", "needs both 'box_min' and 'box_max'"},
      {"range: 1.8", "range: 1.8, box_min: [0, 0, 0], box_max: [1, 1, 0]", "'accuracy.box_max' must exceed"},
      {"resolution: 0.2", "resolution: 0.001", "give 'accuracy.box_min' and 'accuracy.box_max' or a coarser"},
      {"mode: accuracy", "mode: plan", "'accuracy' configures mode: accuracy"},
      {"range: 1.8", "range: 1.8, window: [2, 2, 2], box_min: [0, 0, 0], box_max: [1, 1, 1]", "a 'window' round the start or a box"},
      {"range: 1.8", "range: 1.8, window: [2, 0, 2]", "'accuracy.window' must be positive on every axis"},
  };
  // Every error is reported in the accuracy block (in a plan bench, at the block it should not have).
  const std::string text = read_text(kAccuracy);
  const std::string line = std::to_string(std::count(text.begin(), text.begin() + text.find(block), '\n') + 1);
  for (const BadEdit& edit : cases) expect_refused(edit, kAccuracy, line + ":");
  const char* const scans = "scans: [[-3.0, -1.5, 1.5], [2.5, -2.5, 1.0]]";
  const BadEdit scan_cases[] = {
      {scans, "scans: {path_spacing: 0, path_length: 4}", "'scenarios[0].scans.path_spacing' must be > 0"},
      {scans, "scans: {path_spacing: 1}", "path_length"},
      {scans, "scans: {path_spacing: 1, path_length: 4, every: 2}", "every"},
  };
  for (const BadEdit& edit : scan_cases) expect_refused(edit, kAccuracy);
}

}  // namespace
