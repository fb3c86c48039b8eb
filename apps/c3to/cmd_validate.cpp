// `c3to validate PIPELINE.yaml`: checks a pipeline against the loaded plugins' schemas.

#include "commands.hpp"

#include "c3to/pipeline.hpp"

#include <iostream>

namespace c3to::app {

Command add_validate_command(CLI::App& app, const GlobalOptions& options) {
  auto* cmd = app.add_subcommand("validate", "Check a pipeline file; exit 0 when valid, 2 with the first error");
  auto path = std::make_shared<std::string>();
  cmd->add_option("pipeline", *path, "pipeline YAML file")->required();
  return [&options, path]() {
    PluginRegistry registry;
    registry.index_search_path(options.plugin_paths);
    const PipelineConfig config = load_pipeline(*path, registry);
    std::cout << *path << ": valid (field " << config.field.plugin << ", trajectory " << config.trajectory.plugin
              << ", goal selector " << config.goal_selector.plugin << ", " << config.stages.size() << " stages)\n";
    return kOk;
  };
}

}  // namespace c3to::app
