// The whole planning loop (goal selection + both stages + validation) on the analytic field of
// the example scenarios, with the paper's settings (50/50 iterations, n_ESDF = 5).
//
//   build/bin/planner_benchmark --benchmark_repetitions=5
//
// Counters per benchmark: loop_median_ms (median of the per-plan loop times measured by the
// planner), field_share (time in field queries / loop time), field_calls and main_iterations
// (per plan).
//
// BM_BarrierSampling/<scenario>/<sampling> compares the paper's n_ESDF = 5 with samples every
// 0.25 m of arc (esdf_barrier `spacing: 0.25`) on S1, S2 and the pole field, same pipeline
// otherwise. Failed plans are measured, not skipped: success (1 or 0), planned_min_m (smallest
// planning-field distance over the validation samples), truth_min_m (exact distance over 401
// samples of the attempted trajectory), barrier_points (samples per main-stage query).

#include "c3to/builtin.hpp"
#include "c3to/pipeline.hpp"
#include "c3to/planner.hpp"
#include "c3to/scenario.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

namespace {

using namespace c3to;

c3to::PluginRegistry& registry() {
  return default_registry();
}

void plan_loop(benchmark::State& state, const std::string& pipeline_file, const std::string& scenario_file) {
  const std::string examples = C3TO_SOURCE_DIR "/examples/";
  const Scenario scenario = load_scenario(examples + "scenarios/" + scenario_file);
  const PipelineConfig config = for_scenario(load_pipeline(examples + "pipelines/" + pipeline_file, registry()), scenario);
  const auto source = create_field(config, registry());
  const FieldPtr field = source->snapshot();
  Planner planner(config, registry());

  std::vector<double> loop_ms;
  double field_ms = 0.0, total_ms = 0.0;
  long field_calls = 0, main_iterations = 0;
  bool all_ok = true;
  for (auto _ : state) {
    PlanResult r = planner.plan(scenario.start, scenario.path, *field);
    benchmark::DoNotOptimize(r.parameters.data());
    all_ok = all_ok && r.success;
    loop_ms.push_back(r.loop_time_ms);
    field_ms += r.field.time_ms;
    total_ms += r.loop_time_ms;
    field_calls += r.field.calls;
    main_iterations += r.stages.back().summary.iterations;
  }
  if (!all_ok) state.SkipWithError("a plan failed");
  std::nth_element(loop_ms.begin(), loop_ms.begin() + loop_ms.size() / 2, loop_ms.end());
  const double n = static_cast<double>(state.iterations());
  state.counters["loop_median_ms"] = loop_ms[loop_ms.size() / 2];
  state.counters["field_share"] = field_ms / total_ms;
  state.counters["field_calls"] = field_calls / n;
  state.counters["main_iterations"] = main_iterations / n;
}

void BM_PlanningLoop_S1_Ceres(benchmark::State& state) { plan_loop(state, "ceres.yaml", "s1_corridor_one_obstacle.yaml"); }
void BM_PlanningLoop_S2_Ceres(benchmark::State& state) { plan_loop(state, "ceres.yaml", "s2_corridor_obstacles.yaml"); }
void BM_PlanningLoop_S1_CeresDynamic(benchmark::State& state) {
  plan_loop(state, "ceres_dynamic.yaml", "s1_corridor_one_obstacle.yaml");
}

void barrier_sampling(benchmark::State& state, const std::string& scenario_file, double spacing) {
  const std::string examples = C3TO_SOURCE_DIR "/examples/";
  const Scenario scenario = load_scenario(examples + "scenarios/" + scenario_file);
  PipelineConfig config = for_scenario(load_pipeline(examples + "pipelines/ceres.yaml", registry()), scenario);
  for (CostConfig& cost : config.stages.back().costs) {
    if (cost.term == "esdf_barrier") cost.params.set("spacing", spacing);
  }
  const auto source = create_field(config, registry());
  const FieldPtr field = source->snapshot();
  Planner planner(config, registry());

  std::vector<double> loop_ms;
  PlanResult r;
  for (auto _ : state) {
    r = planner.plan(scenario.start, scenario.path, *field);
    benchmark::DoNotOptimize(r.parameters.data());
    loop_ms.push_back(r.loop_time_ms);
  }
  std::nth_element(loop_ms.begin(), loop_ms.begin() + loop_ms.size() / 2, loop_ms.end());
  state.counters["loop_median_ms"] = loop_ms[loop_ms.size() / 2];
  state.counters["success"] = r.success ? 1.0 : 0.0;
  state.counters["planned_min_m"] = r.validation.min_clearance;
  const Eigen::VectorXd& flown = r.attempted_parameters.size() > 0 ? r.attempted_parameters : r.parameters;
  const Vec3 goal = r.goal.found ? r.goal.goal : r.start;
  state.counters["truth_min_m"] = measure(r.sample(flown, 401), goal, *scenario.truth()).min_clearance_m;
  const FieldQueryStats& main = r.stages.empty() ? FieldQueryStats{} : r.stages.back().field;
  state.counters["barrier_points"] = main.calls > 0 ? static_cast<double>(main.points) / main.calls : 0.0;
  state.counters["main_iterations"] = r.stages.empty() ? 0 : r.stages.back().summary.iterations;
  state.SetLabel(to_string(r.status));
}

BENCHMARK_CAPTURE(barrier_sampling, S1/n5, "s1_corridor_one_obstacle.yaml", 0.0)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(barrier_sampling, S1/spacing_0.25, "s1_corridor_one_obstacle.yaml", 0.25)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(barrier_sampling, S2/n5, "s2_corridor_obstacles.yaml", 0.0)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(barrier_sampling, S2/spacing_0.25, "s2_corridor_obstacles.yaml", 0.25)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(barrier_sampling, poles/n5, "pole_field.yaml", 0.0)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(barrier_sampling, poles/spacing_0.25, "pole_field.yaml", 0.25)->Unit(benchmark::kMicrosecond);

BENCHMARK(BM_PlanningLoop_S1_Ceres)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PlanningLoop_S2_Ceres)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PlanningLoop_S1_CeresDynamic)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
