#pragma once
// Each subcommand of the `c3to` tool registers itself on the CLI11 app; its callback returns the
// process exit code through `exit_code`.

#include "c3to/flight.hpp"
#include "c3to/pipeline.hpp"
#include "c3to/planner.hpp"
#include "c3to/scenario.hpp"
#include "c3to/world.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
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


/// A number in at most six significant digits ("0.02", "86400", "1e+308").
inline std::string short_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

/// A CLI11 check that the value is a finite number in (low, high] ([low, high] with
/// `low_allowed`), in words and with the unit: "--max-time: expected a number of s in (0, 86400],
/// got '1e308'" (CLI::Range prints DBL_MAX with 309 digits, and the unbounded checks let 1e308
/// through to the simulation). `why`, when given, is appended: where a bound comes from.
inline CLI::Validator number_in(double low, double high, const std::string& unit, bool low_allowed = false,
                                const std::string& why = "") {
  const std::string range = (low_allowed ? "[" : "(") + short_number(low) + ", " + short_number(high) + "]";
  return CLI::Validator(
      [=](std::string& value) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(value.c_str(), &end);
        const bool above_low = low_allowed ? v >= low : v > low;
        if (end == value.c_str() || *end != '\0' || !std::isfinite(v) || !above_low || v > high) {
          return "expected a number of " + unit + " in " + range + ", got '" + value + "'" + (why.empty() ? "" : "; " + why);
        }
        return "";
      },
      unit + " in " + range);
}

/// Seeds are integers 0 to 2^63 - 1 (JSON and the bench tables hold them as int64). CLI11 reads
/// "-1" and "99999999999999999999" into a uint64 as 18446744073709551615 without a word; this
/// check refuses anything but digits in that range.
inline CLI::Validator seed_number() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        const std::string max = "9223372036854775807";
        const bool digits = !value.empty() && value.find_first_not_of("0123456789") == std::string::npos;
        const std::string trimmed = digits ? value.substr(std::min(value.find_first_not_of('0'), value.size() - 1)) : "";
        if (!digits || trimmed.size() > max.size() || (trimmed.size() == max.size() && trimmed > max)) {
          return "expected a seed, an integer from 0 to " + max + " (2^63 - 1), got '" + value + "'";
        }
        return "";
      },
      "INTEGER in [0, 2^63 - 1]");
}

/// Whether `--param KEY=...` is among the command line's assignments.
inline bool param_given(const std::vector<std::string>& assignments, const std::string& key) {
  return std::any_of(assignments.begin(), assignments.end(),
                     [&](const std::string& a) { return a.rfind(key + "=", 0) == 0; });
}

/// The output directory of one run of plan, fly or bench (`option` names it in messages, e.g.
/// "--out"), claimed before any work. Refuses the file-system root, system folders (/usr, /etc,
/// /bin, /lib, ...) and the home folder itself, a path that is a file, and a directory that cannot
/// be created or written. A folder that already holds files is refused too, so that no output of
/// an earlier run (a plot that this run does not draw) is left beside the new ones: with `force`
/// (the command's --force) a folder that an earlier c3to run claimed is emptied first; a folder
/// holding files that no c3to run wrote is refused either way. The claim is marked by a file
/// `.c3to-outputs` naming the command (e.g. "c3to fly"). If the run ends without keep() (an error), what it wrote is
/// removed again, with the folder if the claim created it, so a failed run leaves nothing behind.
/// Throws c3to::Error "--out PATH: ..." (exit 2).
class OutputDirectory {
 public:
  OutputDirectory(const std::string& option, const std::string& directory, bool force, const std::string& command);
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  /// The absolute path of the folder.
  const std::filesystem::path& path() const { return path_; }
  /// The run produced its outputs (also a failed plan or flight, whose outputs say so): keep them.
  void keep() { kept_ = true; }

 private:
  std::filesystem::path path_;
  bool created_ = false, kept_ = false;
};

/// The name of the file that marks a folder as claimed by a c3to run.
inline constexpr const char* kOutputMarker = ".c3to-outputs";

/// The same for an output file (`-o FILE`): it may not be a directory, and its folder must exist,
/// be writable and not be the root or a system folder (the home folder is fine for a named file).
void check_output_file(const std::string& option, const std::string& file);

/// The folder of the running c3to (/proc/self/exe), empty when the link cannot be read.
std::filesystem::path executable_folder();
/// A file installed with c3to for it to read at run time, e.g. "scripts/plot_flight.py":
/// <bin>/../share/c3to/RELATIVE beside the running binary (the install layout; CMake copies the
/// same files into the build tree's share/c3to, so a built c3to runs without an install too).
/// No source path is compiled in: an installed c3to does not need the checkout. Throws
/// c3to::Error naming the file and the path looked at when it is missing.
std::filesystem::path runtime_file(const std::string& relative);

/// One plan from the scenario's start state (its start_velocity, rest by default, and zero
/// acceleration): a vehicle must fly a plan from the state it is in. With `free_start`, the
/// paper's free start, whose start velocity and acceleration the optimiser picks.
PlanResult plan_from_start(Planner& planner, const Scenario& scenario, const DistanceField& field, bool free_start);
/// Refuses, before planning, a trajectory that cannot fix its start (e.g. a quintic of degree < 3),
/// naming --free-start as the way out.
void check_fixed_start(const PipelineConfig& config, const PluginRegistry& registry);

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
