// `c3to plan`: plans one local trajectory on a scenario and writes DIR/result.json and
// DIR/trajectory.csv (and, for a goal-only scenario, the global path it planned first as
// DIR/global_path.csv); the report goes to stdout. Without --pipeline / --scenario it uses the
// embedded example Ceres pipeline and S1 scenario. The plan starts from the scenario's start
// state (its start_velocity, at rest by default), as a flight's first plan does; --free-start
// plans the paper's free start, whose start velocity and acceleration the optimiser picks.

#include "commands.hpp"
#include "embedded_examples.hpp"

#include "c3to/builtin.hpp"
#include "c3to/error.hpp"
#include "c3to/flight.hpp"
#include "c3to/io.hpp"
#include "c3to/plan_output.hpp"
#include "c3to/planner.hpp"
#include "c3to/scenario.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

namespace c3to::app {

namespace {

struct PlanOptions {
  std::string pipeline, scenario, out = "out/plan";
  int samples = 101;
  int repeat = 0;
  double speed = 1.0;
  bool force = false;
  bool free_start = false;
};

std::string vec3_text(const Vec3& v) {
  char text[96];
  std::snprintf(text, sizeof(text), "[%.3f, %.3f, %.3f]", v.x(), v.y(), v.z());
  return text;
}

void print_metrics(const TrajectoryMetrics& m, const TrajectorySample& start, bool with_goal) {
  std::printf("%-28s%.3f m\n%-28s%.3f m\n%-28s%.3f m\n", "Min clearance", m.min_clearance_m, "Mean clearance",
              m.mean_clearance_m, "Path length", m.path_length_m);
  if (with_goal) std::printf("%-28s%.4f m\n", "Goal error", m.goal_error_m);
  std::printf("%-28s%s m/s\n", "Start velocity", vec3_text(start.velocity).c_str());
  std::printf("%-28s%.3f m/s\n%-28s%.3f m/s^2\n%-28s%.4f m^2/s^5\n", "Max velocity", m.max_velocity,
              "Max acceleration", m.max_acceleration, "Jerk integral", m.jerk_integral);
}

double elapsed_ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

// Warm planning: the same plan `repeat` more times on the same field; median and 95th percentile
// of the loop time (nearest-rank). Up to 100000 plans take minutes with a slow pipeline, so a
// progress line goes to stderr every kProgressSeconds.
void print_warm_timings(Planner& planner, const Scenario& scenario, const DistanceField& field, bool free_start,
                        int repeat) {
  constexpr double kProgressSeconds = 2.0;
  const bool tty = isatty(STDERR_FILENO);
  const auto begin = std::chrono::steady_clock::now();
  double next_progress_ms = kProgressSeconds * 1000.0;
  bool progress_shown = false;
  std::vector<double> loop_ms;
  for (int i = 0; i < repeat; ++i) {
    loop_ms.push_back(plan_from_start(planner, scenario, field, free_start).loop_time_ms);
    if (const double wall_ms = elapsed_ms(begin); wall_ms >= next_progress_ms) {
      const double eta_s = wall_ms / (i + 1) * (repeat - i - 1) / 1000.0;
      std::fprintf(stderr, "%splan: warm plan %d / %d, %.0f s elapsed, ETA %.0f s%s", tty ? "\r\033[K" : "", i + 1, repeat,
                   wall_ms / 1000.0, eta_s, tty ? "" : "\n");
      std::fflush(stderr);
      next_progress_ms = wall_ms + kProgressSeconds * 1000.0;
      progress_shown = true;
    }
  }
  if (progress_shown && tty) std::fprintf(stderr, "\n");
  std::sort(loop_ms.begin(), loop_ms.end());
  const auto rank = [&](double q) { return loop_ms[static_cast<std::size_t>(std::ceil(q * loop_ms.size())) - 1]; };
  std::printf("\nWarm plans (%d after the first)\n%-28s%.3f ms\n%-28s%.3f ms\n%-28s%.3f ms\n", repeat, "Median loop time",
              rank(0.5), "p95 loop time", rank(0.95), "Min loop time", loop_ms.front());
}

int run_plan(const GlobalOptions& global, const PlanOptions& o) {
  OutputDirectory out_directory("--out", o.out, o.force, "c3to plan");
  const std::filesystem::path& out = out_directory.path();

  PluginRegistry registry;
  open_plugins(registry, global.plugin_paths);

  Scenario scenario = o.scenario.empty() ? parse_scenario(kEmbeddedScenario, kEmbeddedScenarioName)
                                         : load_scenario(o.scenario);
  PipelineConfig config = o.pipeline.empty() ? parse_pipeline(kEmbeddedPipeline, kEmbeddedPipelineName, registry)
                                             : load_pipeline(o.pipeline, registry);
  config = for_scenario(config, scenario);
  // A goal-only scenario's path, as c3to fly plans its first one.
  if (scenario.goal_only) {
    scenario.path = plan_on_prior_map(config, registry, scenario);
    std::fprintf(stderr, "plan: the goal-only scenario's global path: %zu waypoints planned by '%s' on the prior map\n",
                 scenario.path.waypoints.size(), config.global_planner->plugin.c_str());
  }

  const auto field_begin = std::chrono::steady_clock::now();
  const std::shared_ptr<FieldSource> source = create_field(config, registry);
  source->set_region_of_interest(Aabb::from_centre(scenario.start, config.local_window_size));
  const FieldPtr field = source->snapshot();
  const double field_build_ms = elapsed_ms(field_begin);
  if (!field) throw Error(config.field.where + ": the field '" + config.field.plugin + "' has no snapshot yet");
  PlannerOptions planner_options;
  planner_options.nominal_speed = o.speed;
  Planner planner(config, registry, planner_options);
  if (!o.free_start) check_fixed_start(config, registry);
  const PlanResult result = plan_from_start(planner, scenario, *field, o.free_start);

  const std::vector<TrajectorySample> samples = result.sample(o.samples);
  const Vec3 goal = result.goal.found ? result.goal.goal : result.start;
  // Against the scenario's whole ground truth (its primitives, mesh or OctoMap).
  const GroundTruthPtr truth = scenario.truth();
  const TrajectoryMetrics metrics = measure(samples, goal, *truth);
  std::optional<AttemptedTrajectory> attempt;
  std::vector<TrajectorySample> attempt_samples;
  if (!result.success && result.attempted_parameters.size() > 0 && result.attempted_parameters.allFinite()) {
    attempt_samples = result.sample(result.attempted_parameters, o.samples);
    attempt = AttemptedTrajectory{result.coefficients_of(result.attempted_parameters),
                                  measure(attempt_samples, goal, *truth), attempt_samples.front().velocity,
                                  attempt_samples.front().acceleration};
  }
  const PlanOutputs outputs{scenario.name, config.source, result, samples, metrics, attempt, scenario.robot_radius};
  write_plan_outputs(outputs, out.string());
  if (scenario.goal_only) io::write_path_csv((out / "global_path.csv").string(), scenario.path);
  out_directory.keep();

  std::cout << "Scenario                    " << scenario.name << " (" << scenario.source << ")\n"
            << "Pipeline                    " << config.source << "\n";
  if (o.free_start) {
    std::printf("%-28sfree (--free-start): the optimiser picks the start velocity and acceleration\n", "Start state");
  } else {
    std::printf("%-28sthe scenario's: velocity %s m/s, acceleration 0 (fixed)\n", "Start state",
                vec3_text(scenario.start_velocity).c_str());
  }
  std::cout << result.report();
  std::printf("%-28s%.3f ms (creating the field source and its first snapshot)\n", "Field build", field_build_ms);
  std::printf("\nGround truth (%d samples, %s)\n", o.samples, result.success ? "the planned trajectory" : "the fallback: hold position");
  print_metrics(metrics, samples.front(), result.goal.found);
  if (attempt) {
    std::printf("\nGround truth of the attempted trajectory (not flown)\n");
    print_metrics(attempt->metrics, attempt_samples.front(), result.goal.found);
  }
  if (outputs.refuted()) {
    std::printf("\nREFUTED BY THE GROUND TRUTH: the plan succeeded on its planning field, but the trajectory's "
                "ground-truth clearance is %.3f m, less than the scenario's robot radius %.3f m (%d of %d validation "
                "samples were unknown or outside the field)\n",
                metrics.min_clearance_m, scenario.robot_radius, result.validation.unknown_samples,
                result.validation.samples);
  }
  if (o.repeat > 0) print_warm_timings(planner, scenario, *field, o.free_start, o.repeat);
  std::printf("\nWrote %s and %s\n", (out / "result.json").c_str(), (out / "trajectory.csv").c_str());
  if (scenario.goal_only) std::printf("Wrote %s (the global path planned)\n", (out / "global_path.csv").c_str());
  return result.success && !outputs.refuted() ? kOk : kJobFailed;
}

}  // namespace

Command add_plan_command(CLI::App& app, const GlobalOptions& options) {
  auto* cmd = app.add_subcommand("plan", "Plan one local trajectory on a scenario; writes DIR/result.json and DIR/trajectory.csv");
  auto o = std::make_shared<PlanOptions>();
  cmd->add_option("--pipeline", o->pipeline, "pipeline YAML (default: the embedded examples/pipelines/ceres.yaml)");
  cmd->add_option("--scenario", o->scenario,
                  "scenario YAML (default: the embedded examples/scenarios/s1_corridor_one_obstacle.yaml)");
  cmd->add_option("--out", o->out, "output directory (new or empty)")->capture_default_str();
  cmd->add_flag("--force", o->force, "replace the outputs of an earlier run in --out");
  cmd->add_flag("--free-start", o->free_start,
                "the paper's free start: the optimiser picks the start velocity and acceleration (default: the "
                "scenario's start_velocity, at rest unless given, and zero acceleration, fixed)");
  cmd->add_option("--samples", o->samples, "trajectory samples written and measured")
      ->check(CLI::Range(2, 1000000))
      ->capture_default_str();
  cmd->add_option("--repeat", o->repeat, "plan this many more times on the same field and print warm loop times (median, p95)")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  cmd->add_option("--speed", o->speed, "nominal speed in m/s that sets the time scale t = tau * T")
      ->check(number_in(0.0, kMaxSpeed, "m/s"))
      ->capture_default_str();
  return [&options, o]() { return run_plan(options, *o); };
}

}  // namespace c3to::app
