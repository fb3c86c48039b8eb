// Batched queries of a 4 x 256 SIREN (value + gradient) through the three evaluators, and the
// time of one AdamW training step. Run: build/bin/siren_query_benchmark

#include "siren_support.hpp"
#include "siren_trainer.hpp"
#include "torch_model.hpp"

#include <benchmark/benchmark.h>

#include <random>

namespace {

using siren_test::kBoundsMax;
using siren_test::kBoundsMin;
using siren_test::vec;

// evaluator, fused_kernel
const char* const kEvaluators[][2] = {
    {"fused", "avx512"}, {"fused", "avx2"}, {"fused", "portable"}, {"autograd", "auto"}, {"autograd_pointwise", "auto"}};

c3to::Points random_points(int n) {
  std::mt19937_64 rng(42);
  c3to::Points p(3, n);
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) p(a, i) = std::uniform_real_distribution<double>(kBoundsMin[a], kBoundsMax[a])(rng);
  return p;
}

void BM_Query(benchmark::State& state) {
  const char* evaluator = kEvaluators[state.range(0)][0];
  const char* kernel = kEvaluators[state.range(0)][1];
  const int n = static_cast<int>(state.range(1));
  const auto source = siren_test::make_field(
      "siren_field", {{"evaluator", std::string(evaluator)}, {"fused_kernel", std::string(kernel)},
                      {"bounds_min", vec(kBoundsMin)}, {"bounds_max", vec(kBoundsMax)}});
  const c3to::FieldPtr field = source->snapshot();
  const c3to::Points points = random_points(n);
  c3to::FieldSamples samples;
  field->evaluate(points, samples, true);  // warm-up: libtorch's executor profiles the first runs
  field->evaluate(points, samples, true);
  for (auto _ : state) {
    field->evaluate(points, samples, true);
    benchmark::DoNotOptimize(samples.distance.data());
  }
  state.SetLabel(std::string(evaluator) + (std::string(evaluator) == "fused" ? std::string(" ") + kernel : ""));
  state.counters["points_per_s"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Query)
    ->ArgsProduct({{0, 1, 2, 3, 4}, {5, 50, 1000}})
    ->ArgNames({"evaluator", "points"})
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// One AdamW step (forward, eikonal double backward, update) of a 4 x 256 SIREN on `points`
// samples, as the trainer thread runs it.
void BM_TrainingStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  c3to::siren::set_torch_threads(static_cast<int>(state.range(1)));
  c3to::siren::SirenWeights w = c3to::siren::init_siren(4, 256, 30.0f, 30.0f, 1);
  c3to::siren::normalise_to_box(w, kBoundsMin, kBoundsMax);
  c3to::siren::SirenTrainer trainer(w, c3to::siren::TrainingOptions{});
  c3to::siren::TrainingSet set;
  set.exact_points = random_points(n).cast<float>();
  set.exact_targets = Eigen::VectorXf::Random(n);
  for (auto _ : state) benchmark::DoNotOptimize(trainer.step(set).total);
  c3to::siren::set_torch_threads(1);
  state.counters["samples_per_s"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
}
// Wall time is what counts with 2 threads (CPU time adds both threads up).
BENCHMARK(BM_TrainingStep)
    ->ArgsProduct({{1000, 8000, 36000}, {1, 2}})
    ->ArgNames({"samples", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
