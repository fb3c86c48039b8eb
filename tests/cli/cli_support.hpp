#pragma once
// Runs the c3to tool as a user would and captures its exit code and output.

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

namespace c3to_cli {

struct Outcome {
  int exit_code;
  std::string output;  // stdout and stderr
};

inline Outcome run(const std::string& arguments) {
  const std::string command = std::string(C3TO_EXE) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return {-1, "popen failed"};
  std::string output;
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe)) output += buffer.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

/// Writes `text` to a file in the test's temporary directory and returns its path.
inline std::string write(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

/// A new folder name for one test's outputs under the system's temporary directory, removed
/// first: c3to refuses an --out folder that holds an earlier run's outputs (without --force).
inline std::filesystem::path fresh_folder(const std::string& name) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(path);
  return path;
}

}  // namespace c3to_cli
