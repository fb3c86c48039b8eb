// summary.md: per scenario, a table shaped like the paper's Tables II and III (loop time,
// distance to obstacles, path length) with the published figures in labelled columns beside
// ours, then the other metrics (the accuracy mode's tables instead: accuracy_summary.cpp), the
// failed runs, the provenance and every pipeline in full.

#include "bench/outputs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace c3to::bench {

std::string fmt(double v, const char* format) {
  if (!std::isfinite(v)) return "–";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, v);
  return buffer;
}

double metric(const RunRecord& row, const std::string& name) {
  const auto it = row.metrics.find(name);
  return it == row.metrics.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
}

std::string cell_text(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : c == '\n' ? std::string(" ") : std::string(1, c);
  return out;
}

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// The rows of one configuration on one scenario (one per seed), pooled.
struct Cell {
  int runs = 0, successes = 0, measured = 0;
  std::vector<double> loops, cpu;
  double clearance_mean = 0.0, clearance_min = kNan, length = 0.0;
  double jerk = 0.0, max_v = kNan, max_a = kNan, violations = 0.0, collisions = 0.0;
  double field_error_mean = 0.0, field_error_max = kNan, map_update = 0.0, memory = kNan;  // NaN: not measured (a flight's mapping field)
  int field_measured = 0, mapped = 0;
  std::vector<std::pair<std::string, int>> statuses;  // in order of first appearance
  std::string field;

  void add(const RunRecord& row) {
    ++runs;
    successes += row.success;
    auto status = std::find_if(statuses.begin(), statuses.end(), [&](const auto& s) { return s.first == row.status; });
    if (status == statuses.end()) {
      statuses.emplace_back(row.status, 1);
    } else {
      ++status->second;
    }
    if (field.empty()) field = row.field_description;
    loops.insert(loops.end(), row.loop_times_ms.begin(), row.loop_times_ms.end());
    cpu.insert(cpu.end(), row.cpu_times_ms.begin(), row.cpu_times_ms.end());
    const double clearance = metric(row, "gt_mean_clearance_m");
    if (!std::isfinite(clearance)) return;
    ++measured;
    clearance_mean += clearance;
    clearance_min = std::isfinite(clearance_min) ? std::min(clearance_min, metric(row, "gt_min_clearance_m"))
                                                 : metric(row, "gt_min_clearance_m");
    length += metric(row, "path_length_m");
    jerk += metric(row, "jerk_integral");
    max_v = std::isfinite(max_v) ? std::max(max_v, metric(row, "max_velocity")) : metric(row, "max_velocity");
    max_a = std::isfinite(max_a) ? std::max(max_a, metric(row, "max_acceleration")) : metric(row, "max_acceleration");
    violations += metric(row, "dynamic_violations");
    collisions += metric(row, "collisions");
    if (std::isfinite(metric(row, "field_error_mean_m"))) {
      ++field_measured;
      field_error_mean += metric(row, "field_error_mean_m");
      field_error_max = std::isfinite(field_error_max) ? std::max(field_error_max, metric(row, "field_error_max_m"))
                                                       : metric(row, "field_error_max_m");
    }
    if (std::isfinite(metric(row, "map_update_ms"))) {
      map_update += metric(row, "map_update_ms");
      ++mapped;
    }
    if (std::isfinite(metric(row, "field_memory_bytes"))) memory = std::isfinite(memory) ? std::max(memory, metric(row, "field_memory_bytes")) : metric(row, "field_memory_bytes");
  }

  double loop(const char* which, bool cpu_time = false) const {
    if ((cpu_time ? cpu : loops).empty()) return kNan;
    std::vector<double> v = cpu_time ? cpu : loops;
    std::sort(v.begin(), v.end());
    const std::string w = which;
    if (w == "min") return v.front();
    if (w == "max") return v.back();
    if (w == "median") return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    if (w == "p95") return v[static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(v.size()))) - 1];
    double sum = 0.0;
    for (double x : v) sum += x;
    return sum / static_cast<double>(v.size());
  }
  double mean(double sum) const { return measured ? sum / measured : kNan; }
  /// "reached_goal 38, no_progress 2" (a count only where the cell has more than one run).
  std::string status_text() const {
    std::string text;
    for (const auto& [status, count] : statuses) {
      text += (text.empty() ? "" : ", ") + status + (runs > 1 ? " " + std::to_string(count) : "");
    }
    return text;
  }
};

const PaperRow* paper_row(const BenchSpec& spec, const BenchConfiguration& config, const std::string& scenario) {
  for (const PaperRow& row : spec.paper.rows) {
    if (!row.scenario.empty() && row.scenario != scenario) continue;
    bool all = true;
    for (const auto& [key, value] : row.match) {
      if (key == "label") {
        all = all && config.label == value;
        continue;
      }
      bool found = false;
      for (const auto& [name, v] : config.axes) found = found || (name == key && v == value);
      all = all && found;
    }
    if (all) return &row;
  }
  return nullptr;
}

// For every entry whose configurations differ in one grid axis: the median loop time at each
// value and its ratio to the first value's (e.g. the window sweep's growth factors).
std::string growth_section(const BenchResults& r) {
  const BenchSpec& spec = r.spec;
  std::string md;
  for (const BenchScenario& scenario : spec.scenarios) {
    std::string table;
    std::vector<std::string> groups;
    for (const BenchConfiguration& c : spec.configurations) {
      if (c.axes.size() == 1 && std::find(groups.begin(), groups.end(), c.group) == groups.end()) groups.push_back(c.group);
    }
    for (const std::string& group : groups) {
      std::string line, axis;
      double first = kNan;
      int values = 0;
      for (const BenchConfiguration& c : spec.configurations) {
        if (c.group != group || c.axes.size() != 1) continue;
        axis = c.axes[0].first;
        Cell cell;
        for (const RunRecord& row : r.rows) {
          if (row.configuration == c.label && row.scenario == scenario.label) cell.add(row);
        }
        const double median = cell.loop("median"), cpu = cell.loop("median", true);
        if (values == 0) first = cpu;
        line += " " + cell_text(c.axes[0].second) + ": " + fmt(median, "%.3f") + " ms wall, " + fmt(cpu, "%.3f") +
                " ms CPU (x" + fmt(cpu / first, "%.2f") + ");";
        ++values;
      }
      if (values >= 2) table += "| " + cell_text(group) + " | " + cell_text(axis) + " |" + line.substr(0, line.size() - 1) + " |\n";
    }
    if (!table.empty()) {
      md += "### " + scenario.label + ": loop time along each grid axis\n\n"
            "Median per plan at each value; the factor is the CPU-time median's ratio to the first value's.\n\n"
            "| configuration | axis | values |\n|---|---|---|\n" + table + "\n";
    }
  }
  if (!md.empty()) md = "## Loop time along each grid axis\n\n" + md;
  return md;
}

std::string mode_text(const BenchSpec& spec) {
  if (spec.mode == "fly") return "one closed-loop flight per run";
  if (spec.mode == "accuracy") return "each run's field against the exact ground truth on a " + fmt(spec.accuracy_resolution, "%g") + " m grid";
  return std::to_string(spec.repetitions) + " timed warm plans per run after " + std::to_string(spec.warmup) + " untimed";
}

// Per scenario, or per generated family (its seeds pooled): the table shaped like the paper's and
// the other metrics (plan and fly modes). Families and scenarios without runs in this slice are
// left out.
std::string trajectory_tables(const BenchResults& r) {
  const BenchSpec& spec = r.spec;
  const bool paper = !spec.paper.rows.empty();
  std::string md;
  for (std::size_t first = 0; first < spec.scenarios.size();) {
    const BenchScenario& scenario = spec.scenarios[first];
    std::size_t end = first;
    while (end < spec.scenarios.size() && spec.scenarios[end].family == scenario.family) ++end;
    const std::size_t members = end - first;
    const auto in_group = [&spec, begin = first, end](const RunRecord& row) {
      for (std::size_t k = begin; k < end; ++k) {
        if (spec.scenarios[k].label == row.scenario) return true;
      }
      return false;
    };
    first = end;
    if (std::none_of(r.rows.begin(), r.rows.end(), in_group)) continue;
    if (members == 1) {
      md += "## " + scenario.label + " (" + scenario.scenario.name + ")\n\n";
    } else {
      md += "## " + scenario.family + " (" + scenario.scenario.name + ", " + std::to_string(members) +
            " generated scenarios pooled: " + spec.scenarios[end - members].label + " ... " + spec.scenarios[end - 1].label + ")\n\n";
    }
    std::string header = "| configuration |";
    std::string rule = "|---|";
    for (const std::string& axis : spec.axis_names) {
      header += " " + axis + " |";
      rule += "---|";
    }
    header += " success | loop mean ms | loop min ms | loop max ms | loop median ms | loop p95 ms | CPU median ms |";
    rule += "---|---|---|---|---|---|---|";
    if (paper) {
      header += " paper loop mean / min / max ms | paper / ours (wall mean) | paper / ours (CPU median) |";
      rule += "---|---|---|";
    }
    header += " clearance mean m | clearance min m |";
    rule += "---|---|";
    if (paper) {
      header += " paper clearance mean / min m |";
      rule += "---|";
    }
    header += " length m |";
    rule += "---|";
    if (paper) {
      header += " paper length m |";
      rule += "---|";
    }
    md += header + "\n" + rule + "\n";

    std::string details = "| configuration | statuses | jerk integral m²/s⁵ | max v m/s | max a m/s² | dynamic violations | collisions | field error mean / max m | map update ms (a flight: mapping and training, total) | field memory MiB | field |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const BenchConfiguration& config : spec.configurations) {
      Cell cell;
      for (const RunRecord& row : r.rows) {
        if (row.configuration == config.label && in_group(row)) cell.add(row);
      }
      if (cell.runs == 0) continue;
      std::string line = "| " + cell_text(config.label) + " |";
      for (const std::string& axis : spec.axis_names) {
        std::string value = "–";
        for (const auto& [name, v] : config.axes) if (name == axis) value = v;
        line += " " + cell_text(value) + " |";
      }
      line += " " + std::to_string(cell.successes) + "/" + std::to_string(cell.runs) + " |";
      for (const char* w : {"mean", "min", "max", "median", "p95"}) line += " " + fmt(cell.loop(w), "%.3f") + " |";
      line += " " + fmt(cell.loop("median", true), "%.3f") + " |";
      const PaperRow* published = paper ? paper_row(spec, config, members == 1 ? scenario.label : scenario.family) : nullptr;
      if (paper) {
        if (published) {
          line += " " + fmt(published->loop_ms[0], "%.0f") + " / " + fmt(published->loop_ms[1], "%.0f") + " / " +
                  fmt(published->loop_ms[2], "%.0f") + " | " + fmt(published->loop_ms[0] / cell.loop("mean"), "%.0fx") + " | " +
                  fmt(published->loop_ms[0] / cell.loop("median", true), "%.0fx") + " |";
        } else {
          line += " – | – | – |";
        }
      }
      line += " " + fmt(cell.mean(cell.clearance_mean)) + " | " + fmt(cell.clearance_min) + " |";
      if (paper) line += published ? " " + fmt(published->clearance_m[0]) + " / " + fmt(published->clearance_m[1]) + " |" : " – |";
      line += " " + fmt(cell.mean(cell.length)) + " |";
      if (paper) line += published ? " " + fmt(published->length_m) + " |" : " – |";
      md += line + "\n";

      details += "| " + cell_text(config.label) + " | " + cell.status_text() + " | " + fmt(cell.mean(cell.jerk), "%.3g") + " | " +
                 fmt(cell.max_v) + " | " + fmt(cell.max_a) + " | " + fmt(cell.violations, "%.0f") + " | " +
                 fmt(cell.collisions, "%.0f") + " | " +
                 fmt(cell.field_measured ? cell.field_error_mean / cell.field_measured : kNan, "%.4f") + " / " +
                 fmt(cell.field_error_max, "%.4f") + " | " + fmt(cell.mapped ? cell.map_update / cell.mapped : kNan, "%.0f") +
                 " | " + fmt(cell.memory / (1024.0 * 1024.0), "%.2f") + " | " + cell_text(cell.field) + " |\n";
    }
    md += "\nLoop time: the planner's wall clock per plan (goal selection, both stages, validation), pooled over the runs' timed plans; "
          "CPU: the planning thread's CPU time (on a shared machine the wall clock also counts waiting for a core). "
          "Clearance and length: the exact world along " + std::to_string(spec.samples) +
          " samples of the planned trajectory (a failed plan's attempted trajectory), means over runs; min over runs.\n\n";
    md += details + "\n";
  }
  return md;
}

}  // namespace

std::string summary_markdown(const BenchResults& r) {
  const BenchSpec& spec = r.spec;
  const Provenance& p = r.provenance;
  std::string md = "# Bench `" + spec.name + "`\n\n";
  if (!spec.description.empty()) md += spec.description + "\n\n";
  md += "Generated by `c3to bench` from " + std::to_string(r.rows.size()) + " of the matrix's " +
        std::to_string(spec.run_count()) + " runs (" + std::to_string(spec.configurations.size()) + " configurations x " +
        std::to_string(spec.scenarios.size()) + " scenarios x " + std::to_string(spec.seeds.size()) +
        " seeds; slice " + r.shard + "), mode `" + spec.mode + "`, " + mode_text(spec) + ".\n\n";

  md += "| provenance | |\n|---|---|\n";
  md += "| git revision | `" + p.git_revision + "` (c3to " + p.version + ") |\n";
  md += "| CPU | " + p.cpu_model + " (ISA: " + p.cpu_isa + "; host " + p.hostname + ") |\n";
  md += "| build | " + p.build_type + ", " + p.compiler + ", flags `" + p.cxx_flags + "` |\n";
  md += "| date | " + p.date_utc + " |\n";
  md += "| command | `" + cell_text(p.command) + "` |\n";
  std::string seeds;
  for (std::uint64_t s : spec.seeds) seeds += (seeds.empty() ? "" : ", ") + std::to_string(s);
  md += "| bench file | `" + spec.source + "` (its full text and every pipeline: results.json) |\n";
  md += "| seeds | " + seeds + " |\n\n";
  md += "Rerun any row alone: `c3to bench " + spec.source + " --out DIR --run INDEX` (INDEX: the row's `index` in results.csv).\n\n";

  const bool paper = !spec.paper.rows.empty();
  if (paper) {
    md += "Published figures (\"paper\" columns): " + spec.paper.source + ", measured on " + spec.paper.hardware +
          " (mean, min and max over the paper's loops). Ours: " + p.cpu_model + ", this run.\n\n";
  }

  md += spec.mode == "accuracy" ? accuracy_tables(r) : trajectory_tables(r) + growth_section(r);

  std::string failed;
  for (const RunRecord& row : r.rows) {
    if (row.success) continue;
    failed += "| " + std::to_string(row.index) + " | " + cell_text(row.configuration) + " | " + cell_text(row.scenario) + " | " +
              std::to_string(row.seed) + " | " + row.status + " | " + cell_text(row.message) + " |\n";
  }
  if (!failed.empty()) {
    md += "## Runs without success\n\n| index | configuration | scenario | seed | status | message |\n|---|---|---|---|---|---|\n" +
          failed + "\n";
  }

  md += "## Pipelines\n\n";
  for (const BenchConfiguration& config : spec.configurations) {
    md += "<details><summary>" + config.label + " — " + config.origin + "</summary>\n\n```yaml\n" + config.pipeline_text +
          (config.pipeline_text.empty() || config.pipeline_text.back() == '\n' ? "" : "\n") + "```\n</details>\n\n";
  }
  return md;
}

}  // namespace c3to::bench
