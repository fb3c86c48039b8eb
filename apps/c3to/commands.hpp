#pragma once
// Each subcommand of the `c3to` tool registers itself on the CLI11 app; its callback returns the
// process exit code through `exit_code`.

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace c3to::app {

/// Exit codes: 0 success, 1 the job ran but failed (e.g. a plan without a safe result),
/// 2 bad input (file, pipeline, parameter), 3 internal error.
enum ExitCode : int { kOk = 0, kJobFailed = 1, kBadInput = 2, kInternal = 3 };

struct GlobalOptions {
  std::vector<std::string> plugin_paths;  ///< --plugin-path, searched first
};

using Command = std::function<int()>;

Command add_plugins_command(CLI::App& app, const GlobalOptions& options);
Command add_validate_command(CLI::App& app, const GlobalOptions& options);
Command add_plan_command(CLI::App& app, const GlobalOptions& options);
Command add_map_command(CLI::App& app, const GlobalOptions& options);
Command add_info_command(CLI::App& app, const GlobalOptions& options);
Command add_bench_command(CLI::App& app, const GlobalOptions& options);
Command add_fly_command(CLI::App& app, const GlobalOptions& options);

}  // namespace c3to::app
