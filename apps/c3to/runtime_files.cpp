// Runtime files of the c3to tool (plot scripts), found relative to the running binary: the build
// tree mirrors the install tree (bin/ beside share/c3to/), so one rule finds them in both.

#include "commands.hpp"

#include "c3to/error.hpp"

#include <system_error>

namespace c3to::app {

std::filesystem::path executable_folder() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::path() : self.parent_path();
}

std::filesystem::path runtime_file(const std::string& relative) {
  const std::filesystem::path folder = executable_folder();
  if (folder.empty()) throw Error(relative + ": cannot find c3to's runtime files (/proc/self/exe is unreadable)");
  // C3TO_DATA_DIR_FROM_BIN: the data folder relative to the binary's, "../share/c3to" by default
  // (CMAKE_INSTALL_DATADIR; apps/c3to/CMakeLists.txt).
  const std::filesystem::path file = (folder / C3TO_DATA_DIR_FROM_BIN / relative).lexically_normal();
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    throw Error(relative + ": c3to's runtime file is missing: looked for " + file.string() + ", relative to " +
                folder.string() + " where c3to runs from (cmake --install installs it; a build tree gets it at configure time)");
  }
  return file;
}

}  // namespace c3to::app
