// `c3to survey`: the prior survey of `c3to fly` on its own. Scans of what a scenario's prior map
// knows, taken along its global path, go to the pipeline's field (a SIREN trains on them through
// its teacher), and the field is saved in its own format, with its teacher's map beside it, so
// that a field can start from the prior map where no flight surveys it first: a ROS mapping
// node, `c3to replay` (docs/ros.md).

#include "commands.hpp"

#include "c3to/builtin.hpp"
#include "c3to/error.hpp"
#include "c3to/flight.hpp"
#include "c3to/plugin_registry.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace c3to::app {
namespace {

struct SurveyOptions {
  std::string pipeline, scenario, output, teacher_output;
  double spacing = 2.0;
};

int run_survey(const GlobalOptions& global, const SurveyOptions& o) {
  check_output_file("-o", o.output);
  if (!o.teacher_output.empty()) check_output_file("--teacher-output", o.teacher_output);
  PluginRegistry registry;
  open_plugins(registry, global.plugin_paths);
  const Scenario scenario = load_scenario(o.scenario);
  PipelineConfig config = load_pipeline(o.pipeline, registry);
  config = for_scenario(config, scenario);  // as `c3to plan` does
  if (!o.teacher_output.empty() && !config.field_teacher) {
    throw Error("--teacher-output " + o.teacher_output + ": " + config.source + " gives its field no teacher");
  }
  const FieldAndTeacher built = create_field_and_teacher(config, registry);
  MapUpdater* updater = built.field->map_updater();
  if (!updater) throw Error(config.source + ": field '" + config.field.plugin + "' takes no sensor data (a static field)");
  const auto begin = std::chrono::steady_clock::now();
  const FlightOptions flight;  // the survey sensor and its mount, as `c3to fly --prior-survey`
  const int scans = survey_prior_map(*updater, scenario, scenario.path.waypoints, o.spacing, flight.prior_survey_lidar,
                                     flight.lidar_mount);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  built.field->save(o.output);
  char took[32];
  std::snprintf(took, sizeof took, "%.1f", seconds);
  std::cout << "surveyed " << scenario.name << ": " << scans << " scans every " << o.spacing << " m of the global path in "
            << took << " s\n"
            << built.field->snapshot()->describe() << "\nsaved " << o.output << "\n";
  if (!o.teacher_output.empty()) {
    built.teacher->save(o.teacher_output);
    std::cout << "saved " << o.teacher_output << " (the teacher, " << config.field_teacher->plugin << ")\n";
  }
  return kOk;
}

}  // namespace

Command add_survey_command(CLI::App& app, const GlobalOptions& options) {
  auto* cmd = app.add_subcommand(
      "survey", "Survey a scenario's prior map along its global path into the pipeline's field and save it (and its teacher)");
  auto o = std::make_shared<SurveyOptions>();
  cmd->add_option("--pipeline", o->pipeline, "pipeline YAML whose field (with its teacher) maps the survey")->required();
  cmd->add_option("--scenario", o->scenario, "scenario YAML: its prior map and global path")->required();
  cmd->add_option("-o,--output", o->output,
                  "file to save the field to, in its format (siren_field: TorchScript .pt; octomap_field: .bt)")
      ->required();
  cmd->add_option("--teacher-output", o->teacher_output, "file to save the field's teacher to (its format)");
  cmd->add_option("--spacing", o->spacing, "metres of global path between survey scans")
      ->check(positive_number())
      ->capture_default_str();
  return [o, &options]() { return run_survey(options, *o); };
}

}  // namespace c3to::app
