#pragma once
// A run's field built from the scenario's mapping scans, shared by the modes that query one
// field per run (plan, accuracy), so that both measure the same field for the same settings.

#include "c3to/bench.hpp"
#include "c3to/distance_field.hpp"
#include "c3to/ground_truth.hpp"
#include "c3to/sensor_sim.hpp"

#include <chrono>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace c3to::bench {

struct BuiltField {
  std::shared_ptr<FieldSource> source;
  FieldPtr field;
  double setup_ms = 0.0, map_update_ms = std::numeric_limits<double>::quiet_NaN(), memory_bytes = 0.0;
};

/// The scenario's mapping scans (scenario.scans, identity orientation) by its LiDAR with `seed`,
/// of the scenario's whole ground truth (Scenario::truth). The scans every field of the
/// (scenario, seed) is built from.
std::vector<SensorScan> mapping_scans(const BenchScenario& scenario, std::uint64_t seed);

/// Writes a field's build figures into record.metrics (field_setup_ms, map_update_ms,
/// field_memory_bytes) and its describe() into record.field_description.
void store(const BuiltField& built, RunRecord& record);

/// One field per (field configuration with its teacher, scenario, seed): configurations that
/// differ only in their planner settings query one field, built (mapped, trained) once, and its
/// build figures are reported on every row that uses it.
class FieldCache {
 public:
  /// The field of `pipeline` (${scenario} and ${seed} already substituted) for `scenario` and `seed`:
  /// created, told that queries will fall in `region` (FieldSource::set_region_of_interest), then
  /// fed every scan of mapping_scans() in lock-step when it has a MapUpdater. The region of the
  /// first request of a key is the one the field was built for. Throws what building the field
  /// throws.
  const BuiltField& get(const PipelineConfig& pipeline, const BenchScenario& scenario, std::uint64_t seed,
                        const Aabb& region, PluginRegistry& registry);

 private:
  std::map<std::string, BuiltField> fields_;
};

}  // namespace c3to::bench
