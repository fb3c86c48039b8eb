// The `accuracy` bench mode: the run's field, built from the scenario's mapping scans as plan
// mode builds it, against the exact ground truth on the voxel centres of the evaluation box
// (bench/field_accuracy.hpp). Nothing is planned.

#include "bench/field_accuracy.hpp"
#include "bench/field_build.hpp"
#include "bench/modes.hpp"

#include <map>
#include <string>
#include <vector>

namespace c3to {

namespace {

void store_errors(const bench::ErrorStats& s, const std::string& prefix, RunRecord& record) {
  record.metrics[prefix + "points"] = static_cast<double>(s.points);
  record.metrics[prefix + "mae_m"] = s.mae;
  record.metrics[prefix + "rmse_m"] = s.rmse;
  record.metrics[prefix + "bias_m"] = s.bias;
  record.metrics[prefix + "p95_m"] = s.p95;
  record.metrics[prefix + "max_m"] = s.max;
}

class AccuracyMode final : public BenchMode {
 public:
  void run(const BenchSpec& spec, const BenchConfiguration& configuration, const BenchScenario& scenario,
           std::uint64_t seed, PluginRegistry& registry, RunRecord& record) override {
    const PipelineConfig pipeline = run_pipeline(configuration, scenario, seed);
    const GroundTruthPtr truth = scenario.scenario.truth();
    const Aabb box = bench::evaluation_box(spec, scenario.scenario);
    const bench::BuiltField* built = nullptr;
    try {
      // The region of interest is the whole box, so that a rolling EDT box serves every point.
      built = &fields_.get(pipeline, scenario, seed, box, registry);
      bench::store(*built, record);
    } catch (const std::exception& e) {
      record.status = "setup_failed";
      record.message = e.what();
      return;
    }
    const bench::EvaluationGrid grid = bench::evaluation_grid(box, spec.accuracy_resolution);
    const bench::FieldAccuracy accuracy = bench::measure_field_accuracy(
        *built->field, *truth, grid, spec.accuracy_range, swept_points(scenario, seed, grid));
    record.metrics["accuracy_grid_points"] = static_cast<double>(accuracy.grid_points);
    record.metrics["accuracy_in_range_points"] = static_cast<double>(accuracy.in_range_points);
    store_errors(accuracy.observed, "accuracy_", record);
    store_errors(accuracy.strict, "accuracy_strict_", record);
    store_errors(accuracy.swept, "accuracy_swept_", record);
    record.success = accuracy.observed.points > 0;
    record.status = record.success ? "ok" : "no_observed_points";
    if (!record.success) {
      record.message = "the field reports none of the " + std::to_string(accuracy.in_range_points) +
                       " grid points within the range of a surface as observed";
    }
  }

 private:
  // The grid points the (scenario, seed)'s mapping rays swept: the same for every configuration.
  const std::vector<bool>& swept_points(const BenchScenario& scenario, std::uint64_t seed, const bench::EvaluationGrid& grid) {
    const std::string key = scenario.label + "\n" + std::to_string(seed);
    auto found = swept_.find(key);
    if (found == swept_.end()) {
      const auto scans = bench::mapping_scans(scenario, seed);
      found = swept_.emplace(key, bench::ray_swept_points(grid, scans)).first;
    }
    return found->second;
  }

  bench::FieldCache fields_;
  std::map<std::string, std::vector<bool>> swept_;
};

}  // namespace

std::unique_ptr<BenchMode> make_accuracy_mode() { return std::make_unique<AccuracyMode>(); }

}  // namespace c3to
