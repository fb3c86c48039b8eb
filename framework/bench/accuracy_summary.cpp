// summary.md in accuracy mode: per scenario, every configuration's field against the exact
// ground truth under the default mask, the strict one and the ray-swept one, beside what the
// field cost to build.

#include "bench/field_accuracy.hpp"
#include "bench/outputs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace c3to::bench {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// One mask of the runs of one configuration on one scenario (one run per seed): means over the
// measured runs, the largest error over all of them.
struct MaskCell {
  int measured = 0;
  double points = 0.0, mae = 0.0, rmse = 0.0, bias = 0.0, p95 = 0.0, max = kNan;

  void add(const RunRecord& row, const std::string& prefix) {
    if (!std::isfinite(metric(row, prefix + "mae_m"))) return;
    ++measured;
    points += metric(row, prefix + "points");
    mae += metric(row, prefix + "mae_m");
    rmse += metric(row, prefix + "rmse_m");
    bias += metric(row, prefix + "bias_m");
    p95 += metric(row, prefix + "p95_m");
    max = std::isfinite(max) ? std::max(max, metric(row, prefix + "max_m")) : metric(row, prefix + "max_m");
  }
  double mean(double sum) const { return measured ? sum / measured : kNan; }
  std::string columns() const {
    return " " + fmt(mean(points), "%.0f") + " | " + fmt(1e3 * mean(mae)) + " | " + fmt(1e3 * mean(rmse)) + " | " +
           fmt(1e3 * mean(bias)) + " | " + fmt(1e3 * mean(p95)) + " | " + fmt(1e3 * max) + " |";
  }
};

std::string box_text(const Aabb& box) {
  std::ostringstream text;
  text << "(" << box.min.x() << ", " << box.min.y() << ", " << box.min.z() << ") .. (" << box.max.x() << ", "
       << box.max.y() << ", " << box.max.z() << ") m";
  return text.str();
}

}  // namespace

std::string accuracy_tables(const BenchResults& r) {
  const BenchSpec& spec = r.spec;
  const std::string range = fmt(spec.accuracy_range, "%g");
  const std::string observed_mask = "observed, 0 ≤ d < " + range + " m";
  const std::string strict_mask = "strict: and estimate > 0";
  const std::string swept_mask = "swept by a mapping ray, 0 ≤ d < " + range + " m, any status";
  std::string md;
  for (const BenchScenario& scenario : spec.scenarios) {
    md += "## " + scenario.label + " (" + scenario.scenario.name + ")\n\n";
    // Results read back from results.json hold the primitives only: a mesh or OctoMap scenario
    // without a box given has no bounds to print then.
    const Aabb box = evaluation_box(spec, scenario.scenario);
    double grid_points = kNan, in_range = kNan;
    for (const RunRecord& row : r.rows) {
      if (row.scenario != scenario.label || !std::isfinite(metric(row, "accuracy_grid_points"))) continue;
      grid_points = metric(row, "accuracy_grid_points");
      in_range = metric(row, "accuracy_in_range_points");
      break;
    }
    md += "Evaluation grid: the voxel centres of " + (box.empty() ? std::string("the ground truth's bounds") : box_text(box)) +
          " at " + fmt(spec.accuracy_resolution, "%g") + " m, " + fmt(grid_points, "%.0f") + " points, " +
          fmt(in_range, "%.0f") + " of them with a true distance d in [0, " + range + ") m.\n\n";

    std::string header = "| configuration |", rule = "|---|";
    for (const std::string& axis : spec.axis_names) {
      header += " " + axis + " |";
      rule += "---|";
    }
    md += header + " mask | points | MAE mm | RMSE mm | bias mm | p95 mm | max mm | map update ms | memory MiB | statuses | field |\n" +
          rule + "---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const BenchConfiguration& config : spec.configurations) {
      MaskCell observed, strict, swept;
      int runs = 0, mapped = 0;
      double map_update = 0.0, memory = kNan;
      std::string statuses, field;
      for (const RunRecord& row : r.rows) {
        if (row.configuration != config.label || row.scenario != scenario.label) continue;
        ++runs;
        observed.add(row, "accuracy_");
        strict.add(row, "accuracy_strict_");
        swept.add(row, "accuracy_swept_");
        if (std::isfinite(metric(row, "map_update_ms"))) {
          map_update += metric(row, "map_update_ms");
          ++mapped;
        }
        const double bytes = metric(row, "field_memory_bytes");
        if (std::isfinite(bytes)) memory = std::isfinite(memory) ? std::max(memory, bytes) : bytes;
        if (statuses.find(row.status) == std::string::npos) statuses += (statuses.empty() ? "" : ", ") + row.status;
        if (field.empty()) field = row.field_description;
      }
      if (runs == 0) continue;
      std::string prefix = "| " + cell_text(config.label) + " |";
      for (const std::string& axis : spec.axis_names) {
        std::string value = "–";
        for (const auto& [name, v] : config.axes) if (name == axis) value = v;
        prefix += " " + cell_text(value) + " |";
      }
      const std::string cost = " " + fmt(mapped ? map_update / mapped : kNan, "%.0f") + " | " +
                               fmt(memory / (1024.0 * 1024.0)) + " | " + statuses + " | " + cell_text(field) + " |\n";
      md += prefix + " " + observed_mask + " |" + observed.columns() + cost;
      md += prefix + " " + strict_mask + " |" + strict.columns() + cost;
      md += prefix + " " + swept_mask + " |" + swept.columns() + cost;
    }
    md += "\nError = the field's distance − the exact distance d at each grid point. The first mask is Voxblox's "
          "simulation_eval rule: every point the field reports as observed whose d is in [0, " + range +
          ") m, whatever the sign of the estimate; the strict mask keeps of those only the points the field reads "
          "as free (estimate > 0), which leaves out the surface band a field reads as inside. The third mask is "
          "the same points for every field: those whose voxel a ray of the mapping scans passed through on its "
          "way to a hit, whatever the field reports there (a field's own \"observed\" may reach far beyond what was seen). Bias > 0: the field "
          "reads farther from obstacles than they are. p95: the 95th percentile of |error| (nearest rank). Over "
          "several seeds: means, and the largest max. Map update: integrating the scans (and training); memory: "
          "the field's map.\n\n";
  }
  return md;
}

}  // namespace c3to::bench
