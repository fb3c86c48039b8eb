// `c3to fly`: one closed-loop flight of a scenario with a pipeline; writes DIR/flight.json,
// flight.csv, plans.jsonl, world.json, report.md and (with matplotlib) PNG plots. Without
// --pipeline / --scenario it flies the embedded S1 scenario with the paper's design: a SIREN
// trained online from a voxel-ESDF teacher, starting from the surveyed prior map, planned with
// Ceres at the paper's settings.

#include "commands.hpp"
#include "embedded_examples.hpp"

#include "c3to/bench.hpp"
#include "c3to/builtin.hpp"
#include "c3to/error.hpp"
#include "c3to/flight.hpp"
#include "c3to/version.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

namespace c3to::app {

namespace {

constexpr double kGravity = 9.81;  // m/s^2: --max-acceleration stays below 100 g

// The embedded pipeline's network starts from the prior map, as the paper's does: surveyed
// every 2 m along the global path before take-off.
constexpr double kEmbeddedSurveySpacing = 2.0;

// The command line: the flight's options are set on `flight` directly (their defaults are
// FlightOptions'), the rest is the command's own.
struct FlyOptions {
  std::string pipeline, scenario, out = "out/fly";
  bool plots = true, force = false;
  double prior_survey = -1.0;  // < 0: kEmbeddedSurveySpacing with the embedded pipeline, else none
  FlightOptions flight;
};

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) >= 0x20) out += c;
  }
  return out + "\"";
}

using Clock = std::chrono::steady_clock;

// `begin`: the command's start, whose wall clock the line shows (on an exact field the flight
// itself is over in milliseconds, after the plugins' loading).
void print_progress(const FlightProgress& p, Clock::time_point begin) {
  const double path_time = p.path_left_m / p.nominal_speed;
  if (p.plans == 1 && path_time > p.max_time_s) {
    // Not refused: a partial flight is a flight a user may want.
    std::fprintf(stderr, "warning: %.2f m of path left take %.1f s at the nominal speed of %s m/s (--speed), more "
                 "than --max-time %s s: the flight will end at the time limit\n", p.path_left_m, path_time,
                 short_number(p.nominal_speed).c_str(), short_number(p.max_time_s).c_str());
  }
  // ETA from the flight's wall time per simulated second so far, against the path left at the
  // nominal speed, and nothing beyond the time limit.
  const double rate = p.time_s > 0.0 ? p.wall_s / p.time_s : 0.0;
  const double sim_left = std::min(p.max_time_s - p.time_s, path_time);
  const double wall = std::chrono::duration<double>(Clock::now() - begin).count();
  std::fprintf(stderr, "\rfly: t %5.1f / %.0f s  %5.2f m of path left  %3d plans  wall %6.2f s  ETA %5.1f s ", p.time_s,
               p.max_time_s, p.path_left_m, p.plans, wall, std::max(0.0, sim_left * rate));
  std::fflush(stderr);
}

int run_fly(const GlobalOptions& global, const FlyOptions& o) {
  const auto begin = Clock::now();
  // Found before the flight: a c3to installed without its plot script says so at once, not
  // after minutes of flying.
  const std::filesystem::path plot_script = o.plots ? runtime_file("scripts/plot_flight.py") : std::filesystem::path();
  OutputDirectory out_directory("--out", o.out, o.force, "c3to fly");
  const std::filesystem::path& out = out_directory.path();
  PluginRegistry registry;
  open_plugins(registry, global.plugin_paths);

  const Scenario scenario = o.scenario.empty() ? parse_scenario(kEmbeddedScenario, kEmbeddedScenarioName)
                                               : load_scenario(o.scenario);
  PipelineConfig config = o.pipeline.empty()
                              ? parse_pipeline(kEmbeddedFlightPipeline, kEmbeddedFlightPipelineName, registry)
                              : load_pipeline(o.pipeline, registry);

  FlightOptions options = o.flight;
  options.prior_survey_spacing_m = o.prior_survey >= 0.0 ? o.prior_survey
                                   : o.pipeline.empty()  ? kEmbeddedSurveySpacing
                                                         : 0.0;
  options.progress = [begin](const FlightProgress& p) { print_progress(p, begin); };
  std::fprintf(stderr, "fly: %s with %s (seed %llu)\n", scenario.name.c_str(), config.source.c_str(),
               static_cast<unsigned long long>(options.seed));
  FlightResult flight = fly(config, registry, scenario, options);
  std::fprintf(stderr, "\n");
  flight.command_wall_time_s = std::chrono::duration<double>(Clock::now() - begin).count();

  const std::string extra = "{\"c3to_version\": " + json_string(kVersion) + ", \"cpu\": " + json_string(current_provenance("c3to fly").cpu_model) +
                            ", \"hardware_threads\": " + std::to_string(std::thread::hardware_concurrency()) +
                            ", \"mode\": " + json_string(options.realtime ? "realtime" : "lock-step") + "}";
  write_flight_outputs(flight, scenario, out.string(), extra);
  out_directory.keep();

  std::cout << "Flight " << scenario.name << " (" << scenario.source << ")\nPipeline " << config.source << "\n\n"
            << flight.summary();
  bool plotted = false;
  if (o.plots) {
    // Plots need matplotlib, which Debian installs for /usr/bin/python3 only; without it the
    // flight's outputs stand alone (a missing script, part of c3to, was refused above).
    if (std::filesystem::exists("/usr/bin/python3")) {
      const std::string command = "/usr/bin/python3 '" + plot_script.string() + "' '" + out.string() + "'";
      plotted = std::system(command.c_str()) == 0;
      if (!plotted) std::cerr << "warning: the plots failed (" << command << ")\n";
    } else {
      std::cerr << "warning: no plots (/usr/bin/python3 missing)\n";
    }
  }
  std::cout << "\nReport: " << (out / "report.md").string() << "\n";
  if (plotted) {
    std::string names, paths;
    for (const char* name : {"top_view.png", "side_view.png", "view_3d.png", "clearance.png", "loop_time.png"}) {
      names += std::string(names.empty() ? "" : ", ") + name;
      paths += (paths.empty() ? "" : ", ") + (out / name).string();
    }
    std::ofstream(out / "report.md", std::ios::app) << "Plots: " << names << ".\n";
    std::cout << "Plots:  " << paths << "\n";
  }
  return flight.success ? kOk : kJobFailed;
}

}  // namespace

Command add_fly_command(CLI::App& app, const GlobalOptions& options) {
  auto* cmd = app.add_subcommand("fly",
                                 "Fly a scenario closed-loop (sense, map/train, plan, follow); writes DIR/flight.json, "
                                 "flight.csv, plans.jsonl, report.md and plots");
  auto o = std::make_shared<FlyOptions>();
  cmd->add_option("--pipeline", o->pipeline,
                  "pipeline YAML (default: the embedded examples/pipelines/flight_siren_voxel.yaml)");
  cmd->add_option("--scenario", o->scenario,
                  "scenario YAML (default: the embedded examples/scenarios/s1_corridor_one_obstacle.yaml)");
  cmd->add_option("--out", o->out, "output directory (new or empty)")->capture_default_str();
  cmd->add_flag("--force", o->force, "replace the outputs of an earlier run in --out");
  cmd->add_option("--seed", o->flight.seed, "seed of the LiDAR noise (--lidar-noise) and of the field's training")
      ->check(seed_number())
      ->capture_default_str();
  cmd->add_flag("--realtime", o->flight.realtime, "mapping and training on their own thread, paced to wall time");
  cmd->add_option("--max-time", o->flight.max_time_s, "simulated time limit in seconds")
      ->check(number_in(0.0, kMaxFlightTime, "s"))
      ->capture_default_str();
  // Plans and scans happen on whole follower steps: a period shorter than one step (a rate above
  // one per step) would silently become one step, so both are refused, naming the step.
  const double step = FlightOptions{}.step_s;
  const std::string per_step = "the simulation step is " + short_number(step) + " s";
  cmd->add_option("--replan-period", o->flight.replanning_period_s, "seconds between plans (at least one simulation step)")
      ->check(number_in(step, kMaxReplanningPeriod, "s", true, per_step + ", at most one plan per step"))
      ->capture_default_str();
  cmd->add_option("--speed", o->flight.nominal_speed, "nominal speed in m/s (the planner's time scale)")
      ->check(number_in(0.0, kMaxSpeed, "m/s"))
      ->capture_default_str();
  cmd->add_option("--max-velocity", o->flight.v_max,
                  "m/s: every plan's time scale keeps within it, and a flown sample above it fails the flight (a "
                  "pipeline's dynamic_limits term sets its own)")
      ->check(number_in(0.0, kMaxSpeed, "m/s"))
      ->capture_default_str();
  cmd->add_option("--max-acceleration", o->flight.a_max, "m/s^2: as --max-velocity, for the acceleration")
      ->check(number_in(0.0, 100.0 * kGravity, "m/s^2"))
      ->capture_default_str();
  cmd->add_option("--lidar-rate", o->flight.lidar_rate_hz, "LiDAR scans per second (each is integrated into the field)")
      ->check(number_in(0.0, 1.0 / step, "Hz", false, per_step + ", at most one scan per step"))
      ->capture_default_str();
  cmd->add_option("--lidar-noise", o->flight.lidar.range_noise_stddev,
                  "metres, the standard deviation of the LiDAR's Gaussian range noise (a VLP-16: about 0.03)")
      ->check(number_in(0.0, kMaxRangeNoise, "m", true))
      ->capture_default_str();
  cmd->add_option("--prior-survey", o->prior_survey,
                  "metres between the poses from which the prior map (the world without its unmapped obstacles) is "
                  "scanned into the field before take-off; 0: none (default: 2 with the embedded pipeline, 0 with "
                  "--pipeline)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--nearer-goals", o->flight.nearer_goal_attempts,
                  "plans towards nearer waypoints of the path, in the same step, when a plan's trajectory fails "
                  "(0: the paper's one plan per step)")
      ->check(CLI::Range(0, 8))
      ->capture_default_str();
  cmd->add_option("--global-replan-when-stuck", o->flight.global_replan_when_stuck,
                  "failed plans in a row at rest after which the pipeline's global_planner plans the path again "
                  "from the vehicle (0: never)")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  cmd->add_flag("!--no-early-replan", o->flight.replan_when_invalidated,
               "plan at the replanning period only, as the paper does, even when a scan shows the plan flown unsafe");
  cmd->add_flag("!--no-plots", o->plots, "skip the matplotlib plots");
  return [&options, o]() { return run_fly(options, *o); };
}

}  // namespace c3to::app
