// Batched queries of a 4 x 256 SIREN (value + gradient) through the three evaluators, and the
// time of one AdamW training step through each trainer. Run: build/bin/siren_query_benchmark
// (OpenBLAS: OPENBLAS_CORETYPE picks its kernels; LD_LIBRARY_PATH=/usr/lib/x86_64-linux-gnu/atlas
// runs the same binary on ATLAS).

#include "siren_support.hpp"
#include "fused_trainer.hpp"
#include "siren_trainer.hpp"
#include "torch_model.hpp"

#include <benchmark/benchmark.h>

#include <memory>
#include <random>

namespace {

using siren_test::kBoundsMax;
using siren_test::kBoundsMin;
using siren_test::vec;

// evaluator, fused_kernel
const char* const kEvaluators[][2] = {
    {"fused", "avx512"}, {"fused", "avx2"}, {"fused", "portable"}, {"autograd", "auto"}, {"autograd_pointwise", "auto"},
    {"fused", "avx512_bf16"}};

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
    ->ArgsProduct({{0, 1, 2, 3, 4, 5}, {5, 50, 1000}})
    ->ArgNames({"evaluator", "points"})
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// One AdamW step (forward, eikonal double backward, update) of a SIREN on `samples` random
// samples, as the trainer thread runs it, one thread (libtorch's and the BLAS's), through each
// trainer: libtorch autograd over the whole set (the earlier path), libtorch in passes of 4000
// samples with gradient accumulation, and the fused trainer with each sine kernel (products by
// the BLAS, passes of 512). Run under different BLAS libraries / OPENBLAS_CORETYPE settings to
// compare them (the label names the BLAS in use).
const char* const kTrainers[] = {"libtorch", "libtorch_passes_4000", "fused_avx512", "fused_avx2", "fused_portable"};

std::unique_ptr<c3to::siren::Trainer> make_trainer(int path, const c3to::siren::SirenWeights& w, int chunk) {
  using namespace c3to::siren;
  TrainingOptions o;
  if (path <= 1) {
    o.chunk_samples = path == 0 ? 0 : 4000;
    return std::make_unique<SirenTrainer>(w, o);
  }
  o.chunk_samples = chunk;
  const FusedKernel kernel = path == 2 ? FusedKernel::kAvx512 : path == 3 ? FusedKernel::kAvx2 : FusedKernel::kPortable;
  return std::make_unique<FusedTrainer>(w, o, kernel);
}

c3to::siren::TrainingSet random_set(int n) {
  c3to::siren::TrainingSet set;
  set.exact_points = random_points(n).cast<float>();
  set.exact_targets = Eigen::VectorXf::Random(n);
  return set;
}

void training_step(benchmark::State& state, int path, int layers, int width, int samples, int chunk) {
  c3to::siren::set_torch_threads(1);
  c3to::siren::SirenWeights w = c3to::siren::init_siren(layers, width, 30.0f, 30.0f, 1);
  c3to::siren::normalise_to_box(w, kBoundsMin, kBoundsMax);
  const auto trainer = make_trainer(path, w, chunk);
  const c3to::siren::TrainingSet set = random_set(samples);
  for (auto _ : state) benchmark::DoNotOptimize(trainer->step(set).total);
  state.SetLabel(std::string(kTrainers[path]) + " | " + trainer->describe());
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsIterationInvariantRate);
}

// The 4 x 256 network (the paper's) at 1000, 8000 and 36 000 samples per step.
void BM_TrainingStep(benchmark::State& state) {
  training_step(state, static_cast<int>(state.range(0)), 4, 256, static_cast<int>(state.range(1)), 512);
}
BENCHMARK(BM_TrainingStep)
    ->ArgsProduct({{0, 1, 2, 3, 4}, {1000, 8000, 36000}})
    ->ArgNames({"trainer", "samples"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);

// The fused trainer's pass size at 36 000 samples (4 x 256, AVX-512 sines).
void BM_FusedPassSize(benchmark::State& state) {
  training_step(state, 2, 4, 256, 36000, static_cast<int>(state.range(0)));
}
BENCHMARK(BM_FusedPassSize)->Arg(128)->Arg(256)->Arg(512)->Arg(1024)->Arg(2048)->ArgNames({"pass"})->Unit(benchmark::kMillisecond);

// Smaller presets (fused, AVX-512 sines): step time at 8000 and 36 000 samples.
void BM_TrainingStepPreset(benchmark::State& state) {
  training_step(state, 2, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                static_cast<int>(state.range(2)), 512);
}
BENCHMARK(BM_TrainingStepPreset)
    ->ArgsProduct({{3, 4}, {128, 256}, {8000, 36000}})
    ->ArgNames({"layers", "width", "samples"})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
