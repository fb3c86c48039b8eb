// run_bench: expands the matrix, runs the chosen slice in this process, one row per run.

#include "c3to/bench.hpp"
#include "c3to/error.hpp"

#include <algorithm>
#include <chrono>
#include <limits>

namespace c3to {

BenchResults run_bench(const BenchSpec& spec, const BenchOptions& options, PluginRegistry& registry,
                       const Provenance& provenance) {
  if (options.shard_count < 1 || options.shard_index < 0 || options.shard_index >= options.shard_count) {
    throw Error("shard " + std::to_string(options.shard_index + 1) + "/" + std::to_string(options.shard_count) +
                ": expected K/N with 1 <= K <= N");
  }
  BenchResults results;
  results.spec = spec;
  results.provenance = provenance;
  results.shard = std::to_string(options.shard_index + 1) + "/" + std::to_string(options.shard_count);

  std::vector<int> slice;
  for (int i = 0; i < spec.run_count(); ++i) {
    if (i % options.shard_count != options.shard_index) continue;
    if (!options.only.empty() && std::find(options.only.begin(), options.only.end(), i) == options.only.end()) continue;
    slice.push_back(i);
  }
  for (int i : options.only) {
    if (i < 0 || i >= spec.run_count()) {
      throw Error("run " + std::to_string(i) + ": the bench has runs 0.." + std::to_string(spec.run_count() - 1));
    }
  }

  const std::unique_ptr<BenchMode> mode = bench_modes().at(spec.mode)();
  const int seeds = static_cast<int>(spec.seeds.size());
  const int scenarios = static_cast<int>(spec.scenarios.size());
  const auto begin = std::chrono::steady_clock::now();
  for (std::size_t n = 0; n < slice.size(); ++n) {
    const int index = slice[n];
    const BenchConfiguration& configuration = spec.configurations[index / (seeds * scenarios)];
    const BenchScenario& scenario = spec.scenarios[(index / seeds) % scenarios];
    RunRecord record;
    record.index = index;
    record.configuration = configuration.label;
    record.scenario = scenario.label;
    record.seed = spec.seeds[index % seeds];
    record.mode = spec.mode;
    record.axes = configuration.axes;
    for (const std::string& name : bench_metric_names()) record.metrics[name] = std::numeric_limits<double>::quiet_NaN();
    try {
      mode->run(spec, configuration, scenario, record.seed, registry, record);
    } catch (const std::exception& e) {
      record.status = "error";
      record.success = false;
      record.message = e.what();
    }
    results.rows.push_back(std::move(record));
    if (options.progress) {
      options.progress(static_cast<int>(n + 1), static_cast<int>(slice.size()), results.rows.back(),
                       std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count());
    }
    if (options.checkpoint) options.checkpoint(results);
  }
  return results;
}

}  // namespace c3to
