// The c3to command line: plan, fly, validate and inspect pipelines and plugins.

#include "commands.hpp"

#include "c3to/error.hpp"
#include "c3to/version.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <iostream>
#include <map>

int main(int argc, char** argv) {
  using namespace c3to::app;
  CLI::App app{"c3to: continuous 3D trajectory optimisation on distance fields"};
  app.set_version_flag("--version", std::string("c3to ") + c3to::kVersion);
  app.require_subcommand(1);

  GlobalOptions options;
  std::string log_level = "warn";
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, critical or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}))
      ->capture_default_str();
  app.add_option("--plugin-path", options.plugin_paths, "extra plugin directory, searched first (repeatable)");

  std::map<CLI::App*, Command> commands;
  auto add = [&](Command (*factory)(CLI::App&, const GlobalOptions&)) {
    const std::size_t before = app.get_subcommands({}).size();
    Command command = factory(app, options);
    commands[app.get_subcommands({})[before]] = std::move(command);
  };
  add(add_plugins_command);
  add(add_validate_command);
  add(add_plan_command);
  add(add_fly_command);
  add(add_map_command);
  add(add_info_command);
  add(add_bench_command);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kOk : kBadInput;
  }

  auto logger = spdlog::stderr_color_mt("c3to");
  spdlog::set_default_logger(logger);
  spdlog::set_level(spdlog::level::from_str(log_level));

  for (auto& [subcommand, command] : commands) {
    if (!subcommand->parsed()) continue;
    try {
      return command();
    } catch (const c3to::Error& e) {
      std::cerr << "error: " << e.what() << "\n";
      return kBadInput;
    } catch (const std::exception& e) {
      std::cerr << "internal error: " << e.what() << "\n";
      return kInternal;
    }
  }
  return kBadInput;
}
