// The c3to command line: plan, fly, validate and inspect pipelines and plugins.

#include "commands.hpp"

#include "c3to/error.hpp"
#include "c3to/params.hpp"
#include "c3to/version.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace {

// The first word that is neither an option nor an option's value, when it names no subcommand:
// "unknown command 'plna'; did you mean 'plan'?". Empty when the command line names a known one.
std::string unknown_subcommand(const CLI::App& app, int argc, char** argv) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) names.push_back(sub->get_name());
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--log-level" || word == "--plugin-path") {
      ++i;  // its value
      continue;
    }
    if (word.rfind("-", 0) == 0) continue;
    if (std::find(names.begin(), names.end(), word) != names.end()) return "";
    std::string message = "unknown command '" + word + "'";
    const std::string suggestion = c3to::closest_name(word, names);
    if (!suggestion.empty()) message += "; did you mean '" + suggestion + "'?";
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
    return message + " (commands: " + known + ")";
  }
  return "";
}

// Control characters in a message (e.g. from a file's contents quoted by a plugin) are written
// as \xNN so that they cannot drive the terminal; newlines and tabs stay.
std::string printable(const std::string& text) {
  static const char* const kHex = "0123456789abcdef";
  std::string out;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if ((byte < 0x20 && c != '\n' && c != '\t') || byte == 0x7f) {
      out += "\\x";
      out += kHex[byte >> 4];
      out += kHex[byte & 0xf];
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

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
  add(add_survey_command);
  add(add_map_command);
  add(add_info_command);
  add(add_probe_command);
  add(add_scan_command);
  add(add_bench_command);
  add(add_replay_command);

  // An unknown subcommand is an error with a suggestion, also when --help follows it (CLI11
  // would otherwise print the main help and exit 0).
  if (const std::string problem = unknown_subcommand(app, argc, argv); !problem.empty()) {
    std::cerr << "error: " << problem << "\n";
    return kBadInput;
  }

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
      std::cerr << "error: " << printable(e.what()) << "\n";
      return kBadInput;
    } catch (const std::filesystem::filesystem_error& e) {
      // A file or folder that cannot be read or written (a full disk, a read-only mount, a file
      // where a folder was expected) is the input's or the machine's problem, not a bug.
      std::string paths = e.path1().string();
      if (!e.path2().empty()) paths += ", " + e.path2().string();
      std::cerr << "error: " << printable(paths) << ": " << printable(e.code().message()) << " (" << printable(e.what())
                << ")\n";
      return kBadInput;
    } catch (const std::exception& e) {
      std::cerr << "internal error: " << printable(e.what()) << "\n";
      return kInternal;
    }
  }
  return kBadInput;
}
