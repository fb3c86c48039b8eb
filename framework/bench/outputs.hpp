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

/// summary.md's per-scenario tables of the accuracy mode (accuracy_summary.cpp).
std::string accuracy_tables(const BenchResults& results);

// The pieces of summary.md's tables.
/// `v` in printf `format`, or "–" when it is not finite.
std::string fmt(double v, const char* format = "%.2f");
/// A row's metric, NaN when absent.
double metric(const RunRecord& row, const std::string& name);
/// `text` safe in a Markdown table cell (escaped '|', no line breaks).
std::string cell_text(const std::string& text);

}  // namespace c3to::bench
