#pragma once
// The text outputs of a bench, each written from the rows alone (so that a merged set of
// slices gives the same files as one unsharded run).

#include "c3to/bench.hpp"

#include <string>

namespace c3to::bench {

std::string results_csv(const BenchResults& results);
std::string summary_markdown(const BenchResults& results);
/// One OMPL benchmark log per scenario (an "experiment"; the configurations are its planners,
/// each row one run), in the format ompl_benchmark_statistics reads: file name -> text.
std::vector<std::pair<std::string, std::string>> ompl_logs(const BenchResults& results);

/// A file-system-safe form of a label ("S1 corridor" -> "S1_corridor").
std::string file_stem(const std::string& label);

}  // namespace c3to::bench
