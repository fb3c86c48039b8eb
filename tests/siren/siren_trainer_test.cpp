// The fused trainer against libtorch autograd: the loss and every weight and bias gradient on
// random networks and batches, for each sine kernel (AVX-512, AVX2, portable) and pass size;
// AdamW steps; libtorch's own passes with gradient accumulation against one pass.

#include "fused_trainer.hpp"
#include "siren_trainer.hpp"

#include <c3to/error.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <string>

namespace {

using c3to::siren::FusedKernel;
using c3to::siren::FusedTrainer;
using c3to::siren::SirenTrainer;
using c3to::siren::SirenWeights;
using c3to::siren::StepLoss;
using c3to::siren::TrainingOptions;
using c3to::siren::TrainingSet;

const Eigen::Vector3d kLo(-6.0, -6.0, -0.5), kHi(6.0, 6.0, 3.5);

SirenWeights random_network(int layers, int width, std::uint64_t seed) {
  SirenWeights w = c3to::siren::init_siren(layers, width, 30.0f, 30.0f, seed);
  c3to::siren::normalise_to_box(w, kLo, kHi);
  return w;
}

// Exact samples with targets in [-1, 2] m and free-space samples with bounds in [0, 1] m, spread
// over the box (and slightly beyond it).
TrainingSet random_set(int exact, int bound, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(-1.1f, 1.1f), target(-1.0f, 2.0f), upper(0.0f, 1.0f);
  auto points = [&](int n) {
    Eigen::Matrix3Xf p(3, n);
    for (int i = 0; i < n; ++i)
      for (int a = 0; a < 3; ++a)
        p(a, i) = static_cast<float>(0.5 * (kLo[a] + kHi[a]) + 0.5 * (kHi[a] - kLo[a]) * u(rng));
    return p;
  };
  TrainingSet s;
  s.exact_points = points(exact);
  s.exact_targets.resize(exact);
  for (int i = 0; i < exact; ++i) s.exact_targets[i] = target(rng);
  s.bound_points = points(bound);
  s.bounds.resize(bound);
  for (int i = 0; i < bound; ++i) s.bounds[i] = upper(rng);
  return s;
}

double relative(const Eigen::MatrixXf& a, const Eigen::MatrixXf& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), 1e-30f);
}

TrainingOptions options_with_every_term(int chunk) {
  TrainingOptions o;
  o.free_space_weight = 1.5;
  o.chunk_samples = chunk;
  return o;
}

struct Case {
  FusedKernel kernel;
  const char* name;
};

class FusedGradients : public ::testing::TestWithParam<Case> {
 protected:
  // On a CPU without the kernel's instruction set the trainer refuses it with a clear error
  // (checked here), and the test, which needs the kernel, is skipped and says why.
  void SetUp() override {
    const FusedKernel k = GetParam().kernel;
    const char* missing = k == FusedKernel::kAvx512 ? (__builtin_cpu_supports("avx512f") ? nullptr : "avx512f")
                          : k == FusedKernel::kAvx2
                              ? (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") ? nullptr : "avx2/fma")
                              : nullptr;
    if (missing) {
      EXPECT_THROW(FusedTrainer(random_network(1, 16, 1), TrainingOptions{}, k), c3to::Error)
          << "the " << GetParam().name << " kernel accepted on a CPU without " << missing;
      GTEST_SKIP() << "the " << GetParam().name << " kernel cannot run: this CPU lacks " << missing
                   << " (checked only that the trainer refuses it)";
    }
  }
};

// Widths that are and are not multiples of the SIMD sine kernels' rows (16), 1 to 3 sine
// layers; pass sizes that divide the set, do not, and exceed it.
TEST_P(FusedGradients, MatchLibtorchAutograd) {
  const struct {
    int layers, width, exact, bound, chunk;
  } shapes[] = {{1, 16, 40, 0, 0}, {2, 32, 300, 200, 128}, {3, 48, 257, 63, 100}, {3, 64, 500, 0, 1000}, {2, 20, 90, 30, 7}};
  std::uint64_t seed = 11;
  for (const auto& sh : shapes) {
    SCOPED_TRACE(std::to_string(sh.layers) + " x " + std::to_string(sh.width) + ", " + std::to_string(sh.exact) + "+" +
                 std::to_string(sh.bound) + " samples, passes of " + std::to_string(sh.chunk));
    const SirenWeights w = random_network(sh.layers, sh.width, ++seed);
    const TrainingSet set = random_set(sh.exact, sh.bound, ++seed);
    SirenTrainer reference(w, options_with_every_term(0));
    FusedTrainer fused(w, options_with_every_term(sh.chunk), GetParam().kernel);
    SirenWeights g_ref, g_fused;
    const StepLoss l_ref = reference.gradients(set, g_ref);
    const StepLoss l_fused = fused.gradients(set, g_fused);
    EXPECT_NEAR(l_fused.total, l_ref.total, 1e-4 * std::abs(l_ref.total));
    EXPECT_NEAR(l_fused.l1, l_ref.l1, 1e-4 * std::abs(l_ref.l1));
    EXPECT_NEAR(l_fused.eikonal, l_ref.eikonal, 1e-4 * std::abs(l_ref.eikonal));
    EXPECT_NEAR(l_fused.free_space, l_ref.free_space, 1e-4 * std::abs(l_ref.free_space) + 1e-12);
    ASSERT_EQ(g_fused.weights.size(), g_ref.weights.size());
    double worst = 0.0;
    for (std::size_t k = 0; k < g_ref.weights.size(); ++k) {
      ASSERT_GT(g_ref.weights[k].cwiseAbs().maxCoeff(), 0.0f) << "layer " << k << " gets no gradient";
      const double ew = relative(g_fused.weights[k], g_ref.weights[k]);
      const double eb = relative(g_fused.biases[k], g_ref.biases[k]);
      EXPECT_LT(ew, 1e-4) << "weight of layer " << k;
      EXPECT_LT(eb, 1e-4) << "bias of layer " << k;
      worst = std::max({worst, ew, eb});
    }
    std::printf("%d x %d, %d+%d samples, passes of %d: worst relative gradient error %.2e\n", sh.layers, sh.width,
                sh.exact, sh.bound, sh.chunk, worst);
  }
}

// A few AdamW steps from the same start end at the same weights.
TEST_P(FusedGradients, AdamWStepsMatchLibtorch) {
  const SirenWeights w = random_network(2, 32, 5);
  TrainingOptions reference_options = options_with_every_term(0), fused_options = options_with_every_term(64);
  reference_options.learning_rate = fused_options.learning_rate = 1e-3;  // not the default: moves below are ~lr
  SirenTrainer reference(w, reference_options);
  FusedTrainer fused(w, fused_options, GetParam().kernel);
  for (int step = 0; step < 5; ++step) {
    const TrainingSet set = random_set(200, 50, 100 + step);
    reference.step(set);
    fused.step(set);
  }
  const SirenWeights a = fused.weights(), b = reference.weights();
  for (std::size_t k = 0; k < b.weights.size(); ++k) {
    // The update moved every weight by ~lr per step; they agree far below that.
    EXPECT_LT((a.weights[k] - b.weights[k]).cwiseAbs().maxCoeff(), 1e-5) << "layer " << k;
    EXPECT_LT((a.biases[k] - b.biases[k]).cwiseAbs().maxCoeff(), 1e-5) << "layer " << k;
    EXPECT_GT((b.weights[k] - w.weights[k]).cwiseAbs().maxCoeff(), 1e-3) << "layer " << k << " did not train";
  }
}

INSTANTIATE_TEST_SUITE_P(Kernels, FusedGradients,
                         ::testing::Values(Case{FusedKernel::kAvx512, "avx512"}, Case{FusedKernel::kAvx2, "avx2"},
                                           Case{FusedKernel::kPortable, "portable"}),
                         [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

// libtorch with gradient accumulation over passes gives the one-pass loss and gradient.
TEST(TorchTrainer, PassesAddUpToTheWholeSet) {
  const SirenWeights w = random_network(2, 32, 9);
  const TrainingSet set = random_set(333, 111, 10);
  SirenTrainer whole(w, options_with_every_term(0)), chunked(w, options_with_every_term(100));
  SirenWeights ga, gb;
  const StepLoss la = whole.gradients(set, ga), lb = chunked.gradients(set, gb);
  EXPECT_NEAR(lb.total, la.total, 1e-5 * la.total);
  for (std::size_t k = 0; k < ga.weights.size(); ++k) EXPECT_LT(relative(gb.weights[k], ga.weights[k]), 1e-5);
}

}  // namespace
