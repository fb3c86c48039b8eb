// OMPL benchmark logs: the text format of ompl::tools::Benchmark::saveResultsToStream, which
// OMPL's ompl_benchmark_statistics reads into its SQLite database (and Planner Arena shows).
// One log per scenario (an OMPL experiment); the configurations are its planners; each row of
// the bench is one run with every metric as a REAL property, `time` in seconds (the run's
// median loop time), `solved` and the status as an enum.

#include "bench/outputs.hpp"

#include <cmath>
#include <cstdio>

namespace c3to::bench {

namespace {

const std::vector<std::string>& statuses() {
  static const std::vector<std::string> names = {
      "ok",         "at_goal",       "invalid_start", "start_in_collision", "invalid_path",
      "no_waypoint_in_window", "no_safe_goal", "solver_failed", "in_collision", "goal_not_reached",
      "in_collision_ground_truth", "setup_failed", "no_observed_points", "error"};
  return names;
}

int status_index(const std::string& status) {
  for (std::size_t i = 0; i < statuses().size(); ++i) if (statuses()[i] == status) return static_cast<int>(i);
  return static_cast<int>(statuses().size()) - 1;
}

// One line of the log holds no line break; a property value holds no "; " (the run separator).
std::string one_line(std::string text) {
  for (char& c : text) if (c == '\n' || c == '\r') c = ' ';
  for (std::size_t at = text.find("; "); at != std::string::npos; at = text.find("; ")) text.replace(at, 2, ", ");
  return text;
}

std::string real(double v) {
  if (!std::isfinite(v)) return "nan";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.9g", v);
  return buffer;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> ompl_logs(const BenchResults& r) {
  const BenchSpec& spec = r.spec;
  std::vector<std::pair<std::string, std::string>> logs;
  for (const BenchScenario& scenario : spec.scenarios) {
    std::string log = "c3to version " + r.provenance.version + "\n";
    log += "Experiment " + file_stem(spec.name + "_" + scenario.label) + "\n";
    const std::vector<std::pair<std::string, std::string>> properties = {
        {"git_revision VARCHAR(128)", r.provenance.git_revision}, {"build_type VARCHAR(32)", r.provenance.build_type},
        {"cpu_isa VARCHAR(128)", r.provenance.cpu_isa},            {"bench_file VARCHAR(1024)", spec.source},
        {"bench_mode VARCHAR(32)", spec.mode},                     {"scenario VARCHAR(512)", scenario.label}};
    log += std::to_string(properties.size()) + " experiment properties\n";
    for (const auto& [name, value] : properties) log += name + " = " + one_line(value) + "\n";
    log += "Running on " + (r.provenance.hostname.empty() ? std::string("unknown") : r.provenance.hostname) + "\n";
    log += "Starting at " + r.provenance.date_utc + "\n";
    log += "<<<|\n" + spec.text + (spec.text.empty() || spec.text.back() == '\n' ? "" : "\n") + "|>>>\n";
    log += "<<<|\n" + r.provenance.cpu_model + " (" + r.provenance.cpu_isa + "), " + r.provenance.compiler + " " +
           r.provenance.cxx_flags + "\n|>>>\n";
    log += std::to_string(spec.seeds.front()) + " is the random seed\n";
    log += "0 seconds per run\n0 MB per run\n";
    log += std::to_string(spec.seeds.size()) + " runs per planner\n";
    double total_s = 0.0;
    for (const RunRecord& row : r.rows) {
      if (row.scenario != scenario.label) continue;
      for (double t : row.loop_times_ms) total_s += 1e-3 * t;
    }
    log += real(total_s) + " seconds spent to collect the data\n";
    log += "1 enum types\nstatus";
    for (const std::string& s : statuses()) log += "|" + s;
    log += "\n" + std::to_string(spec.configurations.size()) + " planners\n";

    for (const BenchConfiguration& config : spec.configurations) {
      log += one_line(config.label) + "\n";
      log += std::to_string(config.overrides.size() + 1) + " common properties\n";
      log += "origin VARCHAR(1024) = " + one_line(config.origin) + "\n";
      for (const auto& [path, value] : config.overrides) log += one_line(path) + " = " + one_line(value) + "\n";
      log += std::to_string(bench_metric_names().size() + 5) + " properties for each run\n";
      log += "time REAL\nsolved BOOLEAN\nstatus ENUM\nrun_index INTEGER\nseed INTEGER\n";
      for (const std::string& name : bench_metric_names()) log += name + " REAL\n";
      std::string runs;
      int count = 0;
      for (const RunRecord& row : r.rows) {
        if (row.configuration != config.label || row.scenario != scenario.label) continue;
        ++count;
        const auto median = row.metrics.find("loop_median_ms");
        runs += real(median == row.metrics.end() ? NAN : 1e-3 * median->second) + "; " + (row.success ? "1" : "0") + "; " +
                std::to_string(status_index(row.status)) + "; " + std::to_string(row.index) + "; " +
                std::to_string(row.seed) + "; ";
        for (const std::string& name : bench_metric_names()) {
          const auto it = row.metrics.find(name);
          runs += real(it == row.metrics.end() ? NAN : it->second) + "; ";
        }
        runs += "\n";
      }
      log += std::to_string(count) + " runs\n" + runs + ".\n";
    }
    logs.emplace_back("ompl/" + file_stem(scenario.label) + ".log", log);
  }
  return logs;
}

}  // namespace c3to::bench
