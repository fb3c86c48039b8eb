// write_bench_outputs and merge_bench_results: every output from the rows alone.

#include "bench/outputs.hpp"

#include "bench/bench_json.hpp"
#include "c3to/error.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace c3to {

namespace {

namespace fs = std::filesystem;

void write_file(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  const fs::path partial = path.string() + ".partial";
  {
    std::ofstream out(partial);
    out << text;
    if (!out) throw Error(path.string() + ": cannot write");
  }
  fs::rename(partial, path);  // a reader never sees half a file
}

}  // namespace

void write_bench_outputs(const BenchResults& results, const std::string& directory) {
  const fs::path dir = directory;
  write_file(dir / "results.json", bench::results_to_json(results).dump(1) + "\n");
  write_file(dir / "results.csv", bench::results_csv(results));
  write_file(dir / "summary.md", bench::summary_markdown(results));
  for (const auto& [name, text] : bench::ompl_logs(results)) write_file(dir / name, text);
}

BenchResults merge_bench_results(const std::vector<std::string>& directories) {
  if (directories.empty()) throw Error("bench merge: no slice directories given");
  BenchResults merged;
  std::map<int, std::string> owner;  // run index -> the slice that holds it
  std::string slices;
  for (std::size_t i = 0; i < directories.size(); ++i) {
    const std::string file = (fs::path(directories[i]) / "results.json").string();
    std::ifstream in(file);
    if (!in) throw Error(file + ": cannot open (is " + directories[i] + " a bench output directory?)");
    nlohmann::json json;
    try {
      in >> json;
    } catch (const nlohmann::json::exception& e) {
      throw Error(file + ": malformed JSON: " + e.what());
    }
    BenchResults slice = bench::results_from_json(json, file);
    if (i == 0) {
      merged.spec = slice.spec;
      merged.provenance = slice.provenance;
    } else {
      if (slice.spec.text != merged.spec.text || slice.spec.source != merged.spec.source) {
        throw Error(file + ": a slice of another bench (" + slice.spec.source + ") than " + directories[0] + " (" +
                    merged.spec.source + ")");
      }
      if (slice.provenance.git_revision != merged.provenance.git_revision) {
        throw Error(file + ": built from revision " + slice.provenance.git_revision + ", " + directories[0] + " from " +
                    merged.provenance.git_revision + ": slices of different builds are not comparable");
      }
    }
    slices += (slices.empty() ? "" : " + ") + slice.shard;
    for (RunRecord& row : slice.rows) {
      const auto [it, inserted] = owner.emplace(row.index, directories[i]);
      if (!inserted) throw Error(file + ": run " + std::to_string(row.index) + " is also in " + it->second);
      merged.rows.push_back(std::move(row));
    }
  }
  std::sort(merged.rows.begin(), merged.rows.end(), [](const RunRecord& a, const RunRecord& b) { return a.index < b.index; });
  merged.shard = "merged " + slices;
  return merged;
}

}  // namespace c3to
