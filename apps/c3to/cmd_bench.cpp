// `c3to bench BENCH.yaml --out DIR`: runs a bench matrix (or one slice of it with --shard K/N)
// and writes results.csv, results.json, summary.md, ompl/*.log and plots/*.png into DIR.
// `c3to bench merge DIR... --out DIR` combines slices into the same outputs.

#include "commands.hpp"

#include "c3to/bench.hpp"
#include "c3to/builtin.hpp"
#include "c3to/error.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>

namespace c3to::app {

extern const char* const kBenchPlotsScript;

namespace {

struct BenchCliOptions {
  std::string bench, out = "out/bench", shard = "1/1";
  std::vector<int> runs;
  std::vector<std::string> merge_dirs;
  bool no_plots = false, force = false;
};

std::string duration_text(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buffer[32];
  if (s >= 3600) {
    std::snprintf(buffer, sizeof(buffer), "%ldh%02ldm", s / 3600, (s / 60) % 60);
  } else {
    std::snprintf(buffer, sizeof(buffer), "%ldm%02lds", s / 60, s % 60);
  }
  return buffer;
}

// Writes the plotting script next to the results and runs it; a missing Python or matplotlib
// is reported, not fatal (the tables and logs are written already).
void draw_plots(const std::string& out) {
  const std::string script = (std::filesystem::path(out) / "plots.py").string();
  {
    std::ofstream f(script);
    f << kBenchPlotsScript;
    if (!f) throw Error(script + ": cannot write");
  }
  const std::string command = "/usr/bin/python3 '" + script + "' '" + out + "'";
  const int status = std::system(command.c_str());
  if (status != 0) {
    std::cerr << "warning: the plots were not drawn: '" << command << "' failed (exit status " << status
              << "; it needs /usr/bin/python3 with matplotlib: apt-get install python3-matplotlib)\n";
  } else {
    std::cerr << "plots: " << out << "/plots/\n";
  }
}

void report(const BenchResults& results, const std::string& out) {
  int ok = 0;
  for (const RunRecord& row : results.rows) ok += row.success;
  std::cout << "Bench '" << results.spec.name << "': " << results.rows.size() << " runs (slice " << results.shard
            << "), " << ok << " successful\n"
            << "Wrote " << out << "/results.csv, results.json, summary.md, ompl/*.log\n";
}

int run(const GlobalOptions& global, const BenchCliOptions& o, const std::string& command_line) {
  std::smatch m;
  const std::regex shard_pattern("([0-9]+)/([0-9]+)");
  if (!std::regex_match(o.shard, m, shard_pattern) || std::stoi(m[1]) < 1 || std::stoi(m[1]) > std::stoi(m[2])) {
    throw Error("--shard '" + o.shard + "': expected K/N with 1 <= K <= N, e.g. 2/4");
  }
  OutputDirectory out_directory("--out", o.out, o.force, "c3to bench");
  PluginRegistry registry;
  open_plugins(registry, global.plugin_paths);
  const BenchSpec spec = load_bench(o.bench, registry);

  BenchOptions options;
  options.shard_index = std::stoi(m[1]) - 1;
  options.shard_count = std::stoi(m[2]);
  options.only = o.runs;
  const bool tty = isatty(STDERR_FILENO);
  options.progress = [tty](int done, int total, const RunRecord& row, double elapsed) {
    const double eta = done ? elapsed / done * (total - done) : 0.0;
    std::fprintf(stderr, "%s[%d/%d] #%d %s | %s | seed %llu: %s | elapsed %s, ETA %s%s", tty ? "\r\033[K" : "", done,
                 total, row.index, row.configuration.c_str(), row.scenario.c_str(),
                 static_cast<unsigned long long>(row.seed), row.status.c_str(), duration_text(elapsed).c_str(),
                 duration_text(eta).c_str(), tty && done < total ? "" : "\n");
    std::fflush(stderr);
  };
  // The outputs are written after every run: a bench stopped part way (a session's or a job's
  // time limit) keeps the runs it finished, and its tables say how many of the matrix's they are.
  options.checkpoint = [&](const BenchResults& so_far) {
    write_bench_outputs(so_far, o.out);
    out_directory.keep();
  };
  const BenchResults results = run_bench(spec, options, registry, current_provenance(command_line));
  if (results.rows.empty()) write_bench_outputs(results, o.out);  // no run, so no checkpoint wrote them
  out_directory.keep();
  if (!o.no_plots) draw_plots(o.out);
  report(results, o.out);
  return kOk;
}

int merge(const BenchCliOptions& o) {
  OutputDirectory out_directory("--out", o.out, o.force, "c3to bench merge");
  const BenchResults results = merge_bench_results(o.merge_dirs);
  write_bench_outputs(results, o.out);
  out_directory.keep();
  if (!o.no_plots) draw_plots(o.out);
  if (static_cast<int>(results.rows.size()) != results.spec.run_count()) {
    std::cerr << "warning: the slices hold " << results.rows.size() << " of the matrix's " << results.spec.run_count()
              << " runs\n";
  }
  report(results, o.out);
  return kOk;
}

}  // namespace

Command add_bench_command(CLI::App& app, const GlobalOptions& options) {
  auto* cmd = app.add_subcommand("bench", "Run a benchmark matrix (pipelines x scenarios x seeds) and write tables, logs and plots");
  auto o = std::make_shared<BenchCliOptions>();
  cmd->add_option("bench", o->bench, "bench YAML (see include/c3to/bench.hpp)");
  cmd->add_option("--out", o->out, "output directory (new or empty)")->capture_default_str();
  cmd->add_flag("--force", o->force, "replace the outputs of an earlier run in --out");
  cmd->add_option("--shard", o->shard, "run slice K of N (runs whose index % N == K - 1), e.g. for a Slurm array")
      ->capture_default_str();
  cmd->add_option("--run", o->runs, "run only these matrix indices (the `index` column), e.g. to rerun one row");
  cmd->add_flag("--no-plots", o->no_plots, "skip the matplotlib plots");
  auto* merge_cmd = cmd->add_subcommand("merge", "Combine bench slices (--shard outputs) into the outputs of one run");
  merge_cmd->add_option("dirs", o->merge_dirs, "slice output directories")->required();
  merge_cmd->add_option("--out", o->out, "output directory (new or empty)")->required();
  merge_cmd->add_flag("--force", o->force, "replace the outputs of an earlier run in --out");
  merge_cmd->add_flag("--no-plots", o->no_plots, "skip the matplotlib plots");
  cmd->require_subcommand(0, 1);
  return [&options, o, cmd, merge_cmd]() {
    if (merge_cmd->parsed()) return merge(*o);
    if (o->bench.empty()) throw Error("c3to bench: give a bench file (c3to bench BENCH.yaml --out DIR) or 'merge DIR... --out DIR'");
    std::string line = "c3to bench " + o->bench + " --out " + o->out + " --shard " + o->shard;
    for (int r : o->runs) line += " --run " + std::to_string(r);
    return run(options, *o, line);
  };
}

}  // namespace c3to::app
