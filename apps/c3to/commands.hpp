#pragma once
// Each subcommand of the `c3to` tool registers itself on the CLI11 app; its callback returns the
// process exit code through `exit_code`.

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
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

/// A CLI11 check that the value is a finite number > 0, saying so in words (CLI11's own
/// PositiveNumber prints the range up to DBL_MAX as a 309-digit number).
inline CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0' || !(v > 0.0) || !std::isfinite(v)) {
          return "expected a finite number greater than 0, got '" + text + "'";
        }
        return "";
      },
      "NUMBER > 0");
}

Command add_plugins_command(CLI::App& app, const GlobalOptions& options);
Command add_validate_command(CLI::App& app, const GlobalOptions& options);
Command add_plan_command(CLI::App& app, const GlobalOptions& options);
Command add_map_command(CLI::App& app, const GlobalOptions& options);
Command add_info_command(CLI::App& app, const GlobalOptions& options);
Command add_probe_command(CLI::App& app, const GlobalOptions& options);
Command add_scan_command(CLI::App& app, const GlobalOptions& options);
Command add_bench_command(CLI::App& app, const GlobalOptions& options);
Command add_fly_command(CLI::App& app, const GlobalOptions& options);
Command add_survey_command(CLI::App& app, const GlobalOptions& options);
Command add_replay_command(CLI::App& app, const GlobalOptions& options);

}  // namespace c3to::app
