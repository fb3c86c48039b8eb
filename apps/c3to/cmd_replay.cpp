// `c3to replay BAG --pipeline P [--scenario S]`: runs c3to_replay, the program beside this one
// that reads rosbags (built with C3TO_WITH_ROS), so that the c3to tool itself links no ROS
// library. Every argument after `replay` goes to it unchanged.

#include "commands.hpp"

#include "c3to/error.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <filesystem>
#include <vector>

namespace c3to::app {

Command add_replay_command(CLI::App& app, const GlobalOptions& options) {
  auto* cmd = app.add_subcommand("replay",
                                 "Replay a rosbag (PointCloud2, Odometry, Path) through a pipeline in lock-step; writes "
                                 "the outputs of fly (runs c3to_replay; `c3to replay --help` lists its options)");
  cmd->prefix_command();  // everything after `replay` is c3to_replay's
  cmd->set_help_flag();   // --help goes to c3to_replay too
  return [cmd]() -> int {
    const std::filesystem::path folder = executable_folder();
    const std::filesystem::path program = folder / "c3to_replay";
    if (folder.empty() || !std::filesystem::exists(program)) {
      throw Error("c3to replay needs " + program.string() +
                  ", which is built only with ROS 1 (cmake -DC3TO_WITH_ROS=ON; scripts/install-deps.sh installs ROS)");
    }
    std::vector<std::string> arguments{program.string()};
    for (const std::string& a : cmd->remaining()) arguments.push_back(a);
    std::vector<char*> argv;
    for (std::string& a : arguments) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(program.c_str(), argv.data());
    throw Error("cannot run " + program.string() + ": " + std::strerror(errno));
  };
}

}  // namespace c3to::app
