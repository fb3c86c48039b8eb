// The accuracy benchmark's protocol: run as the benchmark script does, on a tiny map, and check
// that the masks nest, that every voxel the strict masks drop is classified, and that the
// summary row is the Voxblox rule's.

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace {

struct Outcome {
  int exit_code;
  std::string output;
};

Outcome run(const std::string& arguments) {
  const std::string command = std::string(VOXEL_SIMULATION_EVAL_EXE) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return {-1, "popen failed"};
  std::string output;
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe)) output += buffer.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

/// The cells of every table row whose first cell is `label`, keyed by the second cell; a key
/// seen twice (the mask table and the summary table both have "strict (both masks)") keeps both.
std::multimap<std::string, std::vector<std::string>> rows(const std::string& output, const std::string& label) {
  std::multimap<std::string, std::vector<std::string>> out;
  std::istringstream in(output);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("| " + label + " |", 0) != 0) continue;
    std::vector<std::string> cells;
    std::istringstream cells_in(line.substr(1));
    std::string cell;
    while (std::getline(cells_in, cell, '|')) {
      const auto a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
      cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
    }
    if (cells.size() >= 3) out.emplace(cells[1], cells);
  }
  return out;
}

long count(const std::multimap<std::string, std::vector<std::string>>& r, const std::string& key,
           std::size_t columns) {
  for (auto it = r.lower_bound(key); it != r.upper_bound(key); ++it) {
    if (it->second.size() == columns) return std::stol(it->second[2]);
  }
  ADD_FAILURE() << "no row '" << key << "' with " << columns << " cells";
  return -1;
}

TEST(VoxelSimulationEval, MasksNestAndTheDroppedVoxelsAreAllClassified) {
  const Outcome o = run("--voxel 0.1 --views 3 --random-points 2000 --classify --label tiny");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const auto r = rows(o.output, "tiny");
  constexpr std::size_t kMaskCells = 10, kSummaryCells = 12;
  const long voxblox = count(r, "Voxblox rule (default)", kMaskCells);
  const long sign = count(r, "estimate > 0", kMaskCells);
  const long closest = count(r, "closest point measured as surface", kMaskCells);
  const long strict = count(r, "strict (both masks)", kMaskCells);
  EXPECT_GT(strict, 1000);
  EXPECT_GE(voxblox, sign);
  EXPECT_GE(sign, strict);
  EXPECT_GE(voxblox, closest);
  EXPECT_GE(closest, strict);
  EXPECT_GT(voxblox, strict);  // three views leave hidden surfaces: the masks drop voxels
  long classified = 0;
  for (const char* c : {"estimate <= 0, truth < 0.5 voxel", "estimate <= 0, truth 0.5-1 voxel",
                        "estimate <= 0, truth 1-2 voxels", "estimate <= 0, truth >= 2 voxels",
                        "estimate > 0, closest point only passed by rays", "estimate > 0, closest point never observed"}) {
    classified += count(r, c, kMaskCells);
  }
  EXPECT_EQ(classified, voxblox - strict);
  // The summary rows: the Voxblox rule first, with the same voxels as its mask row.
  EXPECT_EQ(count(r, "Voxblox rule", kSummaryCells), voxblox);
  EXPECT_EQ(count(r, "strict (both masks)", kSummaryCells), strict);
}

TEST(VoxelSimulationEval, AnUnknownViewpointGeneratorIsRejected) {
  const Outcome o = run("--viewpoints nowhere");
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(o.output.find("--viewpoints"), std::string::npos) << o.output;
}

}  // namespace
