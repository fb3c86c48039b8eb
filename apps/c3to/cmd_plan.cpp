// `c3to plan`: plans one local trajectory on a scenario and writes DIR/result.json and
// DIR/trajectory.csv; the report goes to stdout. Without --pipeline / --scenario it uses the
// embedded example Ceres pipeline and S1 scenario.

#include "commands.hpp"
#include "embedded_examples.hpp"

#include "c3to/builtin.hpp"
#include "c3to/error.hpp"
#include "c3to/planner.hpp"
#include "c3to/scenario.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

namespace c3to::app {

namespace {

struct PlanOptions {
  std::string pipeline, scenario, out = "out/plan";
  int samples = 101;
  int repeat = 0;
  double speed = 1.0;
};

double elapsed_ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

// Warm planning: the same plan `repeat` more times on the same field; median and 95th percentile
// of the loop time (nearest-rank).
void print_warm_timings(Planner& planner, const Scenario& scenario, const DistanceField& field, int repeat) {
  std::vector<double> loop_ms;
  for (int i = 0; i < repeat; ++i) loop_ms.push_back(planner.plan(scenario.start, scenario.path, field).loop_time_ms);
  std::sort(loop_ms.begin(), loop_ms.end());
  const auto rank = [&](double q) { return loop_ms[static_cast<std::size_t>(std::ceil(q * loop_ms.size())) - 1]; };
  std::printf("\nWarm plans (%d after the first)\n%-28s%.3f ms\n%-28s%.3f ms\n%-28s%.3f ms\n", repeat, "Median loop time",
              rank(0.5), "p95 loop time", rank(0.95), "Min loop time", loop_ms.front());
}

nlohmann::json vec_json(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw Error(path.string() + ": cannot write");
}

/// A number, or null when it is not finite (JSON has no NaN).
nlohmann::json number(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr); }

nlohmann::json metrics_json(const TrajectoryMetrics& m, bool with_goal) {
  return {{"min_clearance_m", m.min_clearance_m},
          {"mean_clearance_m", m.mean_clearance_m},
          {"path_length_m", m.path_length_m},
          {"goal_error_m", with_goal ? nlohmann::json(m.goal_error_m) : nlohmann::json(nullptr)}};
}

nlohmann::json validation_json(const PlanResult& r) {
  const Validation& v = r.validation;
  if (v.samples == 0) return nullptr;
  return {{"samples", v.samples},
          {"spacing_m", v.spacing_m},
          {"min_clearance_m", number(v.min_clearance)},
          {"min_clearance_tau", v.min_clearance_tau},
          {"min_clearance_position", vec_json(v.min_clearance_position)},
          {"min_clearance_status", to_string(v.min_clearance_status)},
          {"unknown_samples", v.unknown_samples},
          {"unknown_share", number(v.unknown_share)}};
}

/// The trajectory the last stage produced, when the plan failed and flies the fallback instead:
/// its planning-field validation is in "validation", its ground truth here.
struct Attempt {
  std::vector<std::vector<double>> coefficients;
  TrajectoryMetrics metrics;
};

nlohmann::json result_json(const Scenario& scenario, const PipelineConfig& config, const PlanResult& r,
                           const std::vector<TrajectorySample>& samples, const TrajectoryMetrics& m,
                           const std::optional<Attempt>& attempt) {
  nlohmann::json j;
  j["success"] = r.success;
  j["status"] = to_string(r.status);
  j["message"] = r.message;
  j["scenario"] = scenario.name;
  j["pipeline"] = config.source;
  j["start"] = vec_json(r.start);
  j["coefficients"] = r.coefficients;  // per axis x, y, z: highest order first, constant last
  j["duration_s"] = r.duration_s;
  nlohmann::json points = nlohmann::json::array();
  for (const TrajectorySample& s : samples) points.push_back({s.t, s.position.x(), s.position.y(), s.position.z()});
  j["samples"] = points;
  j["local_goal"] = r.goal.found ? vec_json(r.goal.goal) : nlohmann::json(nullptr);
  j["goal_status"] = to_string(r.goal.status);
  j["robot_radius_m"] = r.robot_radius;
  j["start_clearance_m"] = number(r.start_clearance);
  j["validation"] = validation_json(r);
  nlohmann::json stages = nlohmann::json::array();
  for (const StageResult& s : r.stages) {
    stages.push_back({{"name", s.name},
                      {"solver", s.summary.solver},
                      {"iterations", s.summary.iterations},
                      {"evaluations", s.summary.evaluations},
                      {"termination", s.summary.termination},
                      {"cost_initial", number(s.summary.cost_initial)},
                      {"cost_final", number(s.summary.cost_final)},
                      {"constraint_violation", s.summary.constraint_violation},
                      {"time_ms", s.summary.time_ms},
                      {"field_queries", s.field.calls},
                      {"non_finite", s.non_finite.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.non_finite)}});
  }
  j["stages"] = stages;
  j["loop_time_ms"] = r.loop_time_ms;
  j["field_queries"] = r.field.calls;
  j["field_points"] = r.field.points;
  j["field_time_ms"] = r.field.time_ms;
  j["min_clearance_m"] = m.min_clearance_m;
  j["mean_clearance_m"] = m.mean_clearance_m;
  j["path_length_m"] = m.path_length_m;
  j["goal_error_m"] = r.goal.found ? nlohmann::json(m.goal_error_m) : nlohmann::json(nullptr);
  j["max_velocity"] = m.max_velocity;
  j["max_acceleration"] = m.max_acceleration;
  j["jerk_integral"] = m.jerk_integral;
  if (attempt) {
    nlohmann::json a = metrics_json(attempt->metrics, r.goal.found);
    a["coefficients"] = attempt->coefficients;
    j["attempted"] = a;
  } else {
    j["attempted"] = nullptr;
  }
  return j;
}

std::string trajectory_csv(const std::vector<TrajectorySample>& samples) {
  std::string text = "t,x,y,z,vx,vy,vz,ax,ay,az\n";
  char line[512];
  for (const TrajectorySample& s : samples) {
    std::snprintf(line, sizeof(line), "%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", s.t, s.position.x(),
                  s.position.y(), s.position.z(), s.velocity.x(), s.velocity.y(), s.velocity.z(), s.acceleration.x(),
                  s.acceleration.y(), s.acceleration.z());
    text += line;
  }
  return text;
}

int run_plan(const GlobalOptions& global, const PlanOptions& o) {
  const std::filesystem::path out = o.out;
  std::error_code ec;
  if (std::filesystem::exists(out, ec) && !std::filesystem::is_directory(out, ec)) {
    throw Error("--out " + o.out + ": exists and is not a directory");
  }
  std::filesystem::create_directories(out, ec);
  if (ec) throw Error("--out " + o.out + ": cannot create the directory: " + ec.message());

  PluginRegistry registry;
  registry.index_search_path(global.plugin_paths);
  register_builtin_classes(registry);

  Scenario scenario;
  std::string scenario_file;
  if (o.scenario.empty()) {
    // The analytic field reads its world from a file: give it the embedded scenario's copy.
    scenario_file = std::filesystem::absolute(out / "scenario.yaml").string();
    write_file(scenario_file, kEmbeddedScenario);
    scenario = parse_scenario(kEmbeddedScenario, kEmbeddedScenarioName);
  } else {
    scenario_file = std::filesystem::absolute(o.scenario).string();
    scenario = load_scenario(o.scenario);
  }
  PipelineConfig config = o.pipeline.empty() ? parse_pipeline(kEmbeddedPipeline, kEmbeddedPipelineName, registry)
                                             : load_pipeline(o.pipeline, registry);
  substitute(config, "scenario", scenario_file);

  const auto field_begin = std::chrono::steady_clock::now();
  const std::shared_ptr<FieldSource> source = create_field(config, registry);
  source->set_region_of_interest(Aabb::from_centre(scenario.start, config.local_window_size));
  const FieldPtr field = source->snapshot();
  const double field_build_ms = elapsed_ms(field_begin);
  if (!field) throw Error(config.field.where + ": the field '" + config.field.plugin + "' has no snapshot yet");
  PlannerOptions planner_options;
  planner_options.nominal_speed = o.speed;
  Planner planner(config, registry, planner_options);
  const PlanResult result = planner.plan(scenario.start, scenario.path, *field);

  const std::vector<TrajectorySample> samples = planner.sample(result, o.samples);
  const Vec3 goal = result.goal.found ? result.goal.goal : result.start;
  const TrajectoryMetrics metrics = measure(samples, goal, scenario.world);
  std::optional<Attempt> attempt;
  if (!result.success && result.attempted_parameters.size() > 0 && result.attempted_parameters.allFinite()) {
    attempt = Attempt{planner.trajectory().coefficients(result.attempted_parameters),
                      measure(planner.sample(result, result.attempted_parameters, o.samples), goal, scenario.world)};
  }
  write_file(out / "result.json", result_json(scenario, config, result, samples, metrics, attempt).dump(2) + "\n");
  write_file(out / "trajectory.csv", trajectory_csv(samples));

  std::cout << "Scenario                    " << scenario.name << " (" << scenario.source << ")\n"
            << "Pipeline                    " << config.source << "\n"
            << result.report();
  std::printf("%-28s%.3f ms (creating the field source and its first snapshot)\n", "Field build", field_build_ms);
  std::printf("\nGround truth (%d samples, %s)\n", o.samples, result.success ? "the planned trajectory" : "the fallback: hold position");
  std::printf("%-28s%.3f m\n%-28s%.3f m\n%-28s%.3f m\n", "Min clearance", metrics.min_clearance_m, "Mean clearance",
              metrics.mean_clearance_m, "Path length", metrics.path_length_m);
  if (result.goal.found) std::printf("%-28s%.4f m\n", "Goal error", metrics.goal_error_m);
  if (attempt) {
    std::printf("\nGround truth of the attempted trajectory (not flown)\n");
    std::printf("%-28s%.3f m\n%-28s%.3f m\n%-28s%.3f m\n", "Min clearance", attempt->metrics.min_clearance_m,
                "Mean clearance", attempt->metrics.mean_clearance_m, "Path length", attempt->metrics.path_length_m);
  }
  std::printf("%-28s%.3f m/s\n%-28s%.3f m/s^2\n%-28s%.4f m^2/s^5\n", "Max velocity", metrics.max_velocity,
              "Max acceleration", metrics.max_acceleration, "Jerk integral", metrics.jerk_integral);
  if (o.repeat > 0) print_warm_timings(planner, scenario, *field, o.repeat);
  std::printf("\nWrote %s and %s\n", (out / "result.json").c_str(), (out / "trajectory.csv").c_str());
  return result.success ? kOk : kJobFailed;
}

}  // namespace

Command add_plan_command(CLI::App& app, const GlobalOptions& options) {
  auto* cmd = app.add_subcommand("plan", "Plan one local trajectory on a scenario; writes DIR/result.json and DIR/trajectory.csv");
  auto o = std::make_shared<PlanOptions>();
  cmd->add_option("--pipeline", o->pipeline, "pipeline YAML (default: the embedded examples/pipelines/ceres.yaml)");
  cmd->add_option("--scenario", o->scenario,
                  "scenario YAML (default: the embedded examples/scenarios/s1_corridor_one_obstacle.yaml)");
  cmd->add_option("--out", o->out, "output directory")->capture_default_str();
  cmd->add_option("--samples", o->samples, "trajectory samples written and measured")
      ->check(CLI::Range(2, 1000000))
      ->capture_default_str();
  cmd->add_option("--repeat", o->repeat, "plan this many more times on the same field and print warm loop times (median, p95)")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  cmd->add_option("--speed", o->speed, "nominal speed in m/s that sets the time scale t = tau * T")
      ->check(positive_number())
      ->capture_default_str();
  return [&options, o]() { return run_plan(options, *o); };
}

}  // namespace c3to::app
