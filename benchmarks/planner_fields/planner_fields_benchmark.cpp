// The whole planning loop (Planner::plan: goal selection, both stages, validation) of the example
// Ceres pipeline on the S1 scenario, over several fields in one run:
//   analytic       the exact field (reference);
//   voxel_esdf     voxel_esdf_field (10 cm) built from 5 simulated LiDAR scans;
//   siren_fused    a 4 x 256 SIREN trained online on the same scans (analytic teacher), queried
//                  by the fused float32 forward + backward pass (the widest SIMD kernels the CPU
//                  runs: AVX-512 here); siren_fused_avx2 the same with the AVX2 kernels;
//                  siren_fused_bf16 with the AVX512_BF16 products (bfloat16 factors, float sums);
//   siren_autograd the same network, one batched libtorch forward + autograd per query;
//   siren_pointwise the same network, libtorch one point at a time (the paper authors' way);
//   siren_voxel_taught a 4 x 256 SIREN trained on the same scans with a 10 cm voxel_esdf_field
//                  as the teacher (the paper's design), fused path.
// Settings: the paper's 50/50/5 (max iterations of stage 1 / stage 2, n_ESDF), 30/30/5, 50/50/15.
// Everything runs on one thread (libtorch intra-op threads = 1).
//
//   build/bin/planner_fields_benchmark        # first run trains the SIREN (minutes), then cached
//
// Counters per benchmark: loop_median_ms (median of the planner's per-plan loop time, wall clock),
// cpu_median_ms (median per-plan CPU time of the planning thread), success
// (fraction of plans), gt_min_clearance_m / gt_mean_clearance_m (ground truth, 401 samples of the
// plan), planned_min_m (the field's own minimum at validation), field_share, field_points and
// main_iterations per plan; for the other evaluations of siren_fused's network (AVX2, bf16,
// autograd, pointwise) also how far their plan lies from siren_fused's: deviation_from_fp32_m at
// the same fractions of the two durations (401 samples each), path_distance_from_fp32_m as the
// Hausdorff distance between the two sampled paths (each sample to the other's polyline). A
// summary with the speed-ups of the fused path follows the table.

#include "s1_maps.hpp"

#include <c3to/planner.hpp>

#include <benchmark/benchmark.h>

#include <time.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <map>
#include <random>

namespace {

using namespace c3to;
using c3to::bench::s1_maps;

struct Setting {
  const char* name;
  std::int64_t iterations;  // of both stages
  std::int64_t esdf_samples;
};
const Setting kSettings[] = {{"50_50_5", 50, 5}, {"30_30_5", 30, 5}, {"50_50_15", 50, 15}};
// siren_fused first of the SIRENs: the other evaluations' plans are compared with its own.
const char* const kFields[] = {"analytic",         "voxel_esdf",     "siren_fused",     "siren_fused_avx2",
                               "siren_fused_bf16", "siren_autograd", "siren_pointwise", "siren_voxel_taught"};

PipelineConfig with_setting(PipelineConfig config, const Setting& s) {
  for (StageConfig& stage : config.stages) {
    stage.solver.params.set("max_iterations", s.iterations);
    for (CostConfig& cost : stage.costs) {
      if (cost.term == "esdf_barrier") cost.params.set("samples", s.esdf_samples);
    }
  }
  return config;
}

std::shared_ptr<FieldSource> make_source(const std::string& name) {
  const auto& m = s1_maps();
  if (name == "analytic") return create_field(m.pipeline, bench::registry());
  if (name == "voxel_esdf") return bench::voxel_map(0.1);
  const bool pointwise = name == "siren_pointwise";
  const std::string evaluator = name == "siren_autograd" ? "autograd" : pointwise ? "autograd_pointwise" : "fused";
  const std::string kernel = name == "siren_fused_avx2" ? "avx2" : name == "siren_fused_bf16" ? "avx512_bf16" : "auto";
  const std::string model = bench::trained_siren_file(name == "siren_voxel_taught" ? bench::Teacher::kVoxel
                                                                                   : bench::Teacher::kAnalytic);
  return create_field(bench::with_field(m.pipeline, bench::component("siren_field", {{"model", model},
                                                                                   {"evaluator", evaluator},
                                                                                   {"fused_kernel", kernel}})),
                      bench::registry());
}

std::map<std::string, std::shared_ptr<FieldSource>> g_sources;  // created on first use

FieldPtr field_named(const std::string& name) {
  auto& source = g_sources[name];
  if (!source) source = make_source(name);
  return source->snapshot();
}

// Error against the ground truth at random points of the planning window (the local window
// around the start) within 2 m of a surface, over those the field reports observed: the mean
// absolute error, the mean signed error (> 0: the field reads farther from obstacles than they
// are) and the MAE per band of true distance.
struct WindowError {
  double mae = 0.0, bias = 0.0, observed_share = 0.0;
  double band_mae[4] = {};  // true distance [0, 0.25), [0.25, 0.5), [0.5, 1), [1, 2) m
};

WindowError window_error(const DistanceField& field, const DistanceField* also_observed_by = nullptr) {
  const auto& m = s1_maps();
  const Aabb window = Aabb::from_centre(m.scenario.start, m.pipeline.local_window_size);
  std::mt19937_64 rng(3);
  Points p(3, 4000);
  for (int i = 0; i < p.cols();) {
    Vec3 q;
    for (int a = 0; a < 3; ++a) q[a] = std::uniform_real_distribution<double>(window.min[a], window.max[a])(rng);
    const double d = m.scenario.world.distance(q);
    if (d > 0.0 && d < 2.0) p.col(i++) = q;
  }
  FieldSamples s, other;
  field.evaluate(p, s, false);
  if (also_observed_by) also_observed_by->evaluate(p, other, false);
  WindowError e;
  int n = 0, band_n[4] = {};
  for (int i = 0; i < p.cols(); ++i) {
    if (s.status[i] != PointStatus::kObserved) continue;
    if (also_observed_by && other.status[i] != PointStatus::kObserved) continue;
    const double truth = m.scenario.world.distance(p.col(i)), error = s.distance[i] - truth;
    const int band = truth < 0.25 ? 0 : truth < 0.5 ? 1 : truth < 1.0 ? 2 : 3;
    e.mae += std::abs(error);
    e.bias += error;
    e.band_mae[band] += std::abs(error);
    ++band_n[band];
    ++n;
  }
  if (n == 0) return e;
  e.mae /= n;
  e.bias /= n;
  e.observed_share = static_cast<double>(n) / static_cast<double>(p.cols());
  for (int b = 0; b < 4; ++b) e.band_mae[b] = band_n[b] ? e.band_mae[b] / band_n[b] : 0.0;
  return e;
}

void print_window_error(const std::string& name, const DistanceField& field, const char* note = "",
                        const DistanceField* also_observed_by = nullptr) {
  const WindowError e = window_error(field, also_observed_by);
  std::printf("  %-18s %.4f m  bias %+.4f  | %.4f %.4f %.4f %.4f | %3.0f %%%s\n", name.c_str(), e.mae, e.bias,
              e.band_mae[0], e.band_mae[1], e.band_mae[2], e.band_mae[3], 100.0 * e.observed_share, note);
}

std::map<std::string, double> g_loop_median_ms, g_cpu_median_ms;  // per benchmark name, for the summary
std::map<std::string, std::vector<TrajectorySample>> g_trajectories;  // the last plan's, per benchmark name

double largest_deviation(const std::vector<TrajectorySample>& a, const std::vector<TrajectorySample>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) d = std::max(d, (a[i].position - b[i].position).norm());
  return d;
}

// The largest distance from a sample of `a` to the polyline through `b`'s samples.
double directed_path_distance(const std::vector<TrajectorySample>& a, const std::vector<TrajectorySample>& b) {
  double worst = 0.0;
  for (const TrajectorySample& s : a) {
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < b.size(); ++i) {
      const Vec3 p = b[i].position, q = b[i + 1].position;
      const double len2 = (q - p).squaredNorm();
      const double t = len2 > 0.0 ? std::clamp((s.position - p).dot(q - p) / len2, 0.0, 1.0) : 0.0;
      nearest = std::min(nearest, (s.position - (p + t * (q - p))).norm());
    }
    worst = std::max(worst, nearest);
  }
  return worst;
}

// CPU time of this thread: on a machine shared with other jobs the wall clock also counts time
// the thread waited for a core.
double thread_cpu_ms() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

void plan_loop(benchmark::State& state, const std::string& field_name, const Setting& setting) {
  const auto& m = s1_maps();
  const FieldPtr field = field_named(field_name);
  Planner planner(with_setting(m.pipeline, setting), bench::registry());
  std::vector<double> loop_ms, cpu_ms;
  double field_ms = 0.0, total_ms = 0.0, field_points = 0.0, main_iterations = 0.0, successes = 0.0;
  PlanResult last;
  for (auto _ : state) {
    const double cpu_begin = thread_cpu_ms();
    last = planner.plan(m.scenario.start, m.scenario.path, *field);
    cpu_ms.push_back(thread_cpu_ms() - cpu_begin);
    benchmark::DoNotOptimize(last.parameters.data());
    successes += last.success;
    loop_ms.push_back(last.loop_time_ms);
    field_ms += last.field.time_ms;
    total_ms += last.loop_time_ms;
    field_points += static_cast<double>(last.field.points);
    main_iterations += last.stages.empty() ? 0 : last.stages.back().summary.iterations;
  }
  const double n = static_cast<double>(state.iterations());
  // Plans are deterministic: the last one stands for all. Its attempted trajectory is measured
  // even when it failed, so that a wrong plan shows as low ground-truth clearance.
  PlanResult attempted = last;
  if (attempted.attempted_parameters.size()) attempted.parameters = attempted.attempted_parameters;
  const std::vector<TrajectorySample> samples = attempted.sample(401);
  const TrajectoryMetrics truth = measure(samples, last.goal.goal, *m.scenario.truth());
  g_trajectories[field_name + "/" + setting.name] = samples;
  const auto fp32 = g_trajectories.find(std::string("siren_fused/") + setting.name);
  if (field_name != "siren_fused" && field_name != "siren_voxel_taught" && field_name.rfind("siren", 0) == 0 &&
      fp32 != g_trajectories.end()) {
    state.counters["deviation_from_fp32_m"] = largest_deviation(samples, fp32->second);
    state.counters["path_distance_from_fp32_m"] =
        std::max(directed_path_distance(samples, fp32->second), directed_path_distance(fp32->second, samples));
  }
  state.counters["loop_median_ms"] = median(loop_ms);
  state.counters["cpu_median_ms"] = median(cpu_ms);
  state.counters["success"] = successes / n;
  state.counters["gt_min_clearance_m"] = truth.min_clearance_m;
  state.counters["gt_mean_clearance_m"] = truth.mean_clearance_m;
  state.counters["planned_min_m"] = last.min_clearance_planned;
  state.counters["field_share"] = field_ms / total_ms;
  state.counters["field_points"] = field_points / n;
  state.counters["main_iterations"] = main_iterations / n;
  state.SetLabel(to_string(last.status));
  g_loop_median_ms[field_name + "/" + setting.name] = median(loop_ms);
  g_cpu_median_ms[field_name + "/" + setting.name] = median(cpu_ms);
}

void print_summary() {
  for (const auto* table : {&g_loop_median_ms, &g_cpu_median_ms}) {
    std::printf("\nPer-plan median %s, ms (ratios to the fused SIREN path, same run):\n",
                table == &g_loop_median_ms ? "loop time (planner's wall clock)" : "CPU time of the planning thread");
    for (const Setting& s : kSettings) {
      auto get = [&](const char* f) {
        const auto it = table->find(std::string(f) + "/" + s.name);
        return it == table->end() ? 0.0 : it->second;
      };
      const double fused = get("siren_fused");
      if (fused <= 0.0) continue;
      std::printf("  %-9s fused %.3f (AVX2 %.3f, bf16 %.3f) | autograd %.3f (x%.1f) | pointwise %.3f (x%.1f) | voxel %.3f | "
                  "analytic %.3f\n",
                  s.name, fused, get("siren_fused_avx2"), get("siren_fused_bf16"), get("siren_autograd"), get("siren_autograd") / fused,
                  get("siren_pointwise"), get("siren_pointwise") / fused, get("voxel_esdf"), get("analytic"));
    }
  }
  std::printf("\nField error within 2 m of surfaces over the planning window, points the field observed: MAE, mean\n"
              "signed error, MAE at true distances [0, 0.25) [0.25, 0.5) [0.5, 1) [1, 2) m, share of the points observed\n");
  for (const auto& [name, source] : g_sources) print_window_error(name, *source->snapshot());
  if (g_sources.count("siren_voxel_taught")) {
    const FieldPtr teacher = bench::voxel_teacher()->snapshot();
    print_window_error("voxel_teacher", *teacher, " (siren_voxel_taught's teacher: 10 cm, free_ray_radius_voxels 1)");
    print_window_error("siren_voxel_taught", *g_sources["siren_voxel_taught"]->snapshot(), " of the points the teacher observed",
                       teacher.get());
  }
}

}  // namespace

int main(int argc, char** argv) {
  for (const char* field : kFields) {
    for (const Setting& setting : kSettings) {
      benchmark::RegisterBenchmark((std::string("Plan/") + field + "/" + setting.name).c_str(),
                                   [field = std::string(field), setting](benchmark::State& state) {
                                     plan_loop(state, field, setting);
                                   })
          ->Unit(benchmark::kMillisecond);
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  print_summary();
  return 0;
}
