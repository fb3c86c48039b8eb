// Checks of output paths shared by every subcommand that writes (plan, fly, bench, map, scan,
// survey, probe): a bad output is refused with exit 2 before minutes of work, naming the option
// and the path, instead of an "internal error: filesystem error" (exit 3) at the end, or files
// written into / or /usr.

#include "commands.hpp"

#include "c3to/error.hpp"

#include <unistd.h>

#include <cstdlib>
#include <algorithm>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

namespace c3to::app {

namespace fs = std::filesystem;

namespace {

// "/usr/" and "/usr/." name the folder "/usr".
std::string folder_text(const fs::path& p) {
  std::string s = p.lexically_normal().string();
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return s;
}

// Folders outputs must not be written straight into: the root and the system's own folders, and
// for an output directory (whose files have generic names: result.json, report.md) also the home
// folder itself; their subfolders are fine. Compared both as written (made absolute and normal)
// and with symbolic links resolved (/bin -> /usr/bin on merged-/usr systems).
bool is_protected_folder(const fs::path& folder, bool home_too) {
  static const char* const kSystem[] = {"/",     "/bin",  "/boot", "/dev",     "/etc",     "/lib",      "/lib32",
                                        "/lib64", "/opt",  "/proc", "/root",    "/sbin",    "/sys",      "/usr",
                                        "/usr/bin", "/usr/lib", "/usr/local", "/usr/sbin", "/usr/share", "/var"};
  std::error_code ec;
  const fs::path absolute = fs::absolute(folder, ec);
  fs::path resolved = fs::weakly_canonical(absolute, ec);
  if (ec) resolved = absolute;
  const auto is = [&](const fs::path& p) {
    return folder_text(absolute) == folder_text(p) || folder_text(resolved) == folder_text(p);
  };
  for (const char* s : kSystem) {
    if (is(s)) return true;
  }
  const char* home = std::getenv("HOME");
  if (!home_too || home == nullptr || *home == '\0') return false;
  const fs::path home_resolved = fs::weakly_canonical(home, ec);
  return is(home) || (!ec && is(home_resolved));
}

// Creates and removes a file in `folder`: the only check that also holds for root (who passes
// every access() test) and for read-only mounts.
std::string write_problem(const fs::path& folder) {
  const fs::path probe = folder / (".c3to-write-check-" + std::to_string(::getpid()));
  {
    std::ofstream out(probe);
    if (!out) return "the folder " + folder.string() + " is not writable";
  }
  std::error_code ec;
  fs::remove(probe, ec);
  return "";
}

// The folder's entries, by name, without the claim marker.
std::vector<std::string> entries(const fs::path& folder) {
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name != kOutputMarker) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string some_of(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size() && i < 3; ++i) text += (i ? ", " : "") + names[i];
  if (names.size() > 3) text += ", ... (" + std::to_string(names.size()) + " entries)";
  return text;
}

// Removes the folder's entries; returns the first that could not be removed, with the reason.
std::string remove_entries(const fs::path& folder, bool marker_too) {
  std::vector<std::string> names = entries(folder);
  if (marker_too) names.push_back(kOutputMarker);
  for (const std::string& name : names) {
    std::error_code ec;
    fs::remove_all(folder / name, ec);
    if (ec) return (folder / name).string() + ": " + ec.message();
  }
  return "";
}

}  // namespace

OutputDirectory::OutputDirectory(const std::string& option, const std::string& directory, bool force,
                                 const std::string& command) {
  const std::string name = option + " " + directory;
  if (directory.empty()) throw Error(option + ": expected a directory, got an empty path");
  if (is_protected_folder(directory, true)) {
    throw Error(name + ": refusing to write outputs into a system folder, the file-system root or the home folder "
                       "itself; expected a directory of their own, e.g. out/run1");
  }
  std::error_code ec;
  const fs::file_status status = fs::status(directory, ec);
  if (fs::exists(status) && !fs::is_directory(status)) throw Error(name + ": exists and is not a directory");
  created_ = !fs::exists(status);
  fs::create_directories(directory, ec);
  if (ec) throw Error(name + ": cannot create the directory: " + ec.message());
  if (const std::string problem = write_problem(directory); !problem.empty()) throw Error(name + ": " + problem);
  path_ = fs::absolute(directory, ec);

  const std::vector<std::string> held = entries(path_);
  const bool claimed_before = fs::exists(path_ / kOutputMarker, ec);
  if (!held.empty() && !claimed_before) {
    throw Error(name + ": holds files that no c3to run wrote (" + some_of(held) +
                "); expected an empty or new folder, so that outputs of different runs are not mixed");
  }
  if (!held.empty() && !force) {
    throw Error(name + ": holds the outputs of an earlier run (" + some_of(held) +
                "); pass --force to replace them, or give another folder");
  }
  if (claimed_before) {
    if (const std::string problem = remove_entries(path_, true); !problem.empty()) {
      throw Error(name + ": cannot remove the earlier run's outputs: " + problem);
    }
  }
  std::ofstream marker(path_ / kOutputMarker);
  marker << "This folder holds the outputs of one run of: " << command << "\n";
  if (!marker) throw Error(name + ": cannot write " + (path_ / kOutputMarker).string());
}

OutputDirectory::~OutputDirectory() {
  if (kept_) return;
  remove_entries(path_, true);
  std::error_code ec;
  if (created_) fs::remove(path_, ec);
}

void check_output_file(const std::string& option, const std::string& file) {
  const std::string name = option + " " + file;
  if (file.empty()) throw Error(option + ": expected a file name, got an empty path");
  std::error_code ec;
  if (fs::is_directory(file, ec)) throw Error(name + ": is a directory; expected a file name");
  const fs::path folder = fs::absolute(file, ec).parent_path();
  if (is_protected_folder(folder, false)) {
    throw Error(name + ": refusing to write into " + folder.string() +
                " (a system folder or the file-system root); expected a folder of your own");
  }
  if (!fs::exists(folder, ec)) throw Error(name + ": the folder " + folder.string() + " does not exist");
  if (!fs::is_directory(folder, ec)) throw Error(name + ": " + folder.string() + " is not a directory");
  if (const std::string problem = write_problem(folder); !problem.empty()) throw Error(name + ": " + problem);
}

}  // namespace c3to::app
