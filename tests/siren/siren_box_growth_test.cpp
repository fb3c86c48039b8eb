// A network's box growing without changing its function: network_box (when and how far the box
// grows), renormalise_to_box (the first layer absorbs the new normalisation: the same values and
// gradients on the fused path and through libtorch), the AdamW moments carried over (the first
// exactly, the second as an upper bound; the fused and libtorch trainers still step alike), and
// training that goes on lowering the error after a growth.

#include "adamw.hpp"
#include "fused_trainer.hpp"
#include "network_box.hpp"
#include "siren_trainer.hpp"
#include "torch_model.hpp"

#include <c3to/error.hpp>

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

namespace {

using namespace c3to::siren;

// The first box and a grown one: the centre moves and every axis scales, by different factors.
const Eigen::Vector3d kLoA(-2.0, -1.5, 0.0), kHiA(3.0, 1.5, 2.0);
const Eigen::Vector3d kLoB(-9.0, -2.5, -1.0), kHiB(21.0, 7.5, 4.0);

SirenWeights network_in_box_a(int layers, int width, std::uint64_t seed) {
  SirenWeights w = init_siren(layers, width, 30.0f, 30.0f, seed);
  normalise_to_box(w, kLoA, kHiA);
  return w;
}

// Points over box A (where the network was trained) and a little beyond it.
c3to::Points points_in_box_a(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  c3to::Points p(3, n);
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) p(a, i) = 0.5 * (kLoA[a] + kHiA[a]) + 0.5 * (kHiA[a] - kLoA[a]) * u(rng);
  return p;
}

// The instruction set a fused kernel needs and this CPU lacks, or nullptr when it runs.
const char* kernel_missing(FusedKernel k) {
  return k == FusedKernel::kAvx512 ? (__builtin_cpu_supports("avx512f") ? nullptr : "avx512f")
         : k == FusedKernel::kAvx2 ? (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") ? nullptr : "avx2/fma")
                                   : nullptr;
}

TEST(NetworkBox, TheObservedBoxGrownByTheMarginThenFacesMoveOnlyWhenPassed) {
  const c3to::Aabb observed{{0.0, -1.0, 0.5}, {4.0, 1.0, 2.0}};
  const c3to::Aabb first = network_box(c3to::Aabb{}, observed, 1.5);
  EXPECT_TRUE(first.min.isApprox(c3to::Vec3(-1.5, -2.5, -1.0)));
  EXPECT_TRUE(first.max.isApprox(c3to::Vec3(5.5, 2.5, 3.5)));
  // Observed space inside the box, even up to its faces: no growth.
  const c3to::Aabb inside{{-1.5, -2.0, 0.0}, {5.5, 2.5, 3.0}};
  const c3to::Aabb same = network_box(first, inside, 1.5);
  EXPECT_EQ(same.min, first.min);
  EXPECT_EQ(same.max, first.max);
  // The +x face passed by 1 cm moves to 1.5 m beyond; the others stay.
  const c3to::Aabb passed{{0.0, -1.0, 0.5}, {5.51, 1.0, 2.0}};
  const c3to::Aabb grown = network_box(first, passed, 1.5);
  EXPECT_EQ(grown.min, first.min);
  EXPECT_NEAR(grown.max.x(), 7.01, 1e-12);
  EXPECT_EQ(grown.max.y(), first.max.y());
  EXPECT_EQ(grown.max.z(), first.max.z());
  // Nothing observed: the box stays (empty or not).
  EXPECT_TRUE(network_box(c3to::Aabb{}, c3to::Aabb{}, 1.0).empty());
  EXPECT_EQ(network_box(first, c3to::Aabb{}, 1.0).max, first.max);
  EXPECT_THROW(network_box(first, observed, 0.0), c3to::Error);
}

// Values and gradients at fixed points, before and after a growth, on the fused path (every
// kernel the CPU runs) and through libtorch (the module written for the snapshot file).
TEST(InputRenormalisation, TheSameFunctionOnTheFusedPathAndThroughLibtorch) {
  const c3to::Points points = points_in_box_a(300, 4);
  for (const int width : {48, 128}) {
    SCOPED_TRACE("3 x " + std::to_string(width));
    const SirenWeights before = network_in_box_a(3, width, 7);
    SirenWeights after = before;
    const InputRenormalisation change = renormalise_to_box(after, kLoB, kHiB);
    // The normalisation is B's, the first layer changed, the later layers did not.
    EXPECT_TRUE(after.input_offset.isApprox((0.5 * (kLoB + kHiB)).cast<float>()));
    EXPECT_TRUE(after.input_scale.isApprox((0.5 * (kHiB - kLoB)).cwiseInverse().cast<float>()));
    EXPECT_GT((after.weights[0] - before.weights[0]).cwiseAbs().maxCoeff(), 0.1f);
    EXPECT_GT((after.biases[0] - before.biases[0]).cwiseAbs().maxCoeff(), 0.1f);
    EXPECT_EQ(after.weights[1], before.weights[1]);
    EXPECT_TRUE((change.ratio.array() > 1.0).all()) << change.ratio.transpose();

    // The portable kernel always runs; a SIMD kernel this CPU cannot run is named as not checked.
    for (const FusedKernel k : {FusedKernel::kAvx512, FusedKernel::kAvx2, FusedKernel::kPortable}) {
      if (const char* missing = kernel_missing(k)) {
        std::printf("width %d, fused %s: NOT CHECKED, this CPU lacks %s\n", width,
                    k == FusedKernel::kAvx512 ? "avx512" : "avx2", missing);
        continue;
      }
      const FusedSiren a(before, k), b(after, k);
      Eigen::VectorXd va, vb;
      Eigen::Matrix3Xd ga, gb;
      a.evaluate(points, va, &ga);
      b.evaluate(points, vb, &gb);
      const double dv = (va - vb).cwiseAbs().maxCoeff(), dg = (ga - gb).cwiseAbs().maxCoeff();
      std::printf("width %d, fused %s: max |value change| %.2e m (values up to %.2f), max |gradient change| %.2e "
                  "(up to %.1f)\n", width, a.kernel_name(), dv, va.cwiseAbs().maxCoeff(), dg, ga.cwiseAbs().maxCoeff());
      EXPECT_LT(dv, 2e-5 * (1.0 + va.cwiseAbs().maxCoeff())) << a.kernel_name();
      EXPECT_LT(dg, 2e-4 * (1.0 + ga.cwiseAbs().maxCoeff())) << a.kernel_name();
    }
    const c3to::Aabb box_a{kLoA, kHiA}, box_b{kLoB, kHiB};
    Eigen::VectorXd ta, tb;
    Eigen::Matrix3Xd tga, tgb;
    TorchModel::from_siren(before, box_a).evaluate(points, ta, &tga);
    TorchModel::from_siren(after, box_b).evaluate(points, tb, &tgb);
    const double dv = (ta - tb).cwiseAbs().maxCoeff(), dg = (tga - tgb).cwiseAbs().maxCoeff();
    std::printf("width %d, libtorch: max |value change| %.2e m, max |gradient change| %.2e\n", width, dv, dg);
    EXPECT_LT(dv, 2e-5 * (1.0 + ta.cwiseAbs().maxCoeff()));
    EXPECT_LT(dg, 2e-4 * (1.0 + tga.cwiseAbs().maxCoeff()));
  }
}

// Samples of a sphere's signed distance over box A (or any box), with an eikonal term.
TrainingSet sphere_set(int n, std::uint64_t seed, const Eigen::Vector3d& lo = kLoA, const Eigen::Vector3d& hi = kHiA) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const Eigen::Vector3f centre(0.5f, 0.0f, 1.0f);
  TrainingSet s;
  s.exact_points.resize(3, n);
  s.exact_targets.resize(n);
  for (int i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) s.exact_points(a, i) = static_cast<float>(lo[a] + (hi[a] - lo[a]) * u(rng));
    s.exact_targets[i] = (s.exact_points.col(i) - centre).norm() - 0.7f;
  }
  return s;
}

// The derivation behind the moments: on the same samples, the gradient in the new variables is
// g_W' = (g_W - g_b u^T) diag(1/r), g_b' = g_b, and the later layers' gradients do not change.
TEST(InputRenormalisation, GradientsInTheNewVariablesFollowFromTheOld) {
  const TrainingSet set = sphere_set(400, 3);
  const SirenWeights w = network_in_box_a(2, 32, 8);
  auto check = [&](Trainer& trainer, const char* name) {
    SCOPED_TRACE(name);
    SirenWeights old_gradient, new_gradient;
    trainer.gradients(set, old_gradient);
    SirenWeights moved = w;
    const InputRenormalisation change = renormalise_to_box(moved, kLoB, kHiB);
    trainer.renormalise_to_box(kLoB, kHiB);
    trainer.gradients(set, new_gradient);
    Eigen::MatrixXf expected = old_gradient.weights[0];
    for (int j = 0; j < 3; ++j)
      expected.col(j) = ((old_gradient.weights[0].col(j) - old_gradient.biases[0] * static_cast<float>(change.shift[j])) /
                         static_cast<float>(change.ratio[j]));
    const float scale = old_gradient.weights[0].cwiseAbs().maxCoeff();
    EXPECT_LT((new_gradient.weights[0] - expected).cwiseAbs().maxCoeff(), 1e-3f * scale);
    EXPECT_LT((new_gradient.biases[0] - old_gradient.biases[0]).cwiseAbs().maxCoeff(),
              1e-3f * old_gradient.biases[0].cwiseAbs().maxCoeff());
    for (std::size_t k = 1; k < w.weights.size(); ++k) {
      EXPECT_LT((new_gradient.weights[k] - old_gradient.weights[k]).cwiseAbs().maxCoeff(),
                1e-3f * old_gradient.weights[k].cwiseAbs().maxCoeff())
          << "layer " << k;
    }
  };
  TrainingOptions o;
  FusedTrainer fused(w, o, FusedKernel::kAuto);
  check(fused, "fused");
  SirenTrainer torch(w, o);
  check(torch, "libtorch");
}

// AdamW's moments over one gradient history, kept in the old variables and carried over, against
// those of the same history fed in the new variables: the first moment agrees, the second is
// bounded above.
TEST(AdamWMoments, TheFirstCarriedOverExactlyTheSecondAsAnUpperBound) {
  const int width = 16, steps = 40;
  InputRenormalisation change;
  change.ratio = Eigen::Vector3d(2.5, 4.0, 1.7);
  change.shift = Eigen::Vector3d(-0.8, 2.1, 0.4);
  AdamW old_variables(1e-3, 0.0), new_variables(1e-3, 0.0);
  for (AdamW* a : {&old_variables, &new_variables}) {
    a->add_parameter(width * 3);
    a->add_parameter(width);
  }
  std::mt19937_64 rng(12);
  std::normal_distribution<float> n(0.0f, 1.0f);
  Eigen::MatrixXf p_old = Eigen::MatrixXf::Zero(width, 3), p_new = p_old;
  Eigen::VectorXf b_old = Eigen::VectorXf::Zero(width), b_new = b_old;
  for (int t = 0; t < steps; ++t) {
    // Correlated weight and bias gradients (as a first layer's are: g_W = sum g_z x_n^T).
    Eigen::VectorXf gb(width);
    Eigen::MatrixXf gw(width, 3);
    for (int i = 0; i < width; ++i) {
      gb[i] = n(rng);
      for (int j = 0; j < 3; ++j) gw(i, j) = 0.6f * gb[i] + 0.5f * n(rng);
    }
    Eigen::MatrixXf gw_new = gw;
    for (int j = 0; j < 3; ++j)
      gw_new.col(j) = (gw.col(j) - gb * static_cast<float>(change.shift[j])) / static_cast<float>(change.ratio[j]);
    old_variables.begin_step();
    old_variables.update(0, p_old.data(), gw.data());
    old_variables.update(1, b_old.data(), gb.data());
    new_variables.begin_step();
    new_variables.update(0, p_new.data(), gw_new.data());
    new_variables.update(1, b_new.data(), gb.data());
  }
  using MapF = Eigen::Map<Eigen::MatrixXf>;
  renormalise_first_layer_moments(change, MapF(old_variables.first_moment(0).data(), width, 3),
                                  old_variables.first_moment(1).matrix(),
                                  MapF(old_variables.second_moment(0).data(), width, 3),
                                  old_variables.second_moment(1).matrix());
  const Eigen::ArrayXf& m = old_variables.first_moment(0);
  const Eigen::ArrayXf& m_ref = new_variables.first_moment(0);
  EXPECT_LT((m - m_ref).abs().maxCoeff(), 1e-5f * m_ref.abs().maxCoeff());
  const Eigen::ArrayXf& v = old_variables.second_moment(0);
  const Eigen::ArrayXf& v_ref = new_variables.second_moment(0);
  EXPECT_TRUE((v >= v_ref * (1.0f - 1e-5f)).all());
  // An upper bound, not a reset: within the few-fold of (|a| + |b|)^2 against (a - b)^2.
  EXPECT_LT((v / v_ref).maxCoeff(), 20.0f);
  std::printf("second moment carried over / fed in the new variables: median %.2f, max %.2f\n",
              [&] { std::vector<float> r(v.data(), v.data() + v.size());
                    for (std::size_t i = 0; i < r.size(); ++i) r[i] /= v_ref[static_cast<Eigen::Index>(i)];
                    std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
                    return static_cast<double>(r[r.size() / 2]); }(),
              static_cast<double>((v / v_ref).maxCoeff()));
  // The bias moments are untouched.
  EXPECT_EQ((old_variables.first_moment(1) - new_variables.first_moment(1)).abs().maxCoeff(), 0.0f);
}

// The fused and the libtorch trainer carry the optimiser over alike: steps, a growth, steps.
TEST(InputRenormalisation, FusedAndLibtorchTrainersStillStepAlike) {
  const SirenWeights w = network_in_box_a(2, 32, 5);
  TrainingOptions o;
  o.learning_rate = 1e-3;
  SirenTrainer reference(w, o);
  FusedTrainer fused(w, o, FusedKernel::kAuto);
  for (int step = 0; step < 8; ++step) {
    if (step == 4) {
      reference.renormalise_to_box(kLoB, kHiB);
      fused.renormalise_to_box(kLoB, kHiB);
    }
    const TrainingSet set = sphere_set(300, 50 + step);
    reference.step(set);
    fused.step(set);
  }
  const SirenWeights a = fused.weights(), b = reference.weights();
  EXPECT_TRUE(a.input_offset.isApprox(b.input_offset));
  EXPECT_TRUE(a.input_scale.isApprox(b.input_scale));
  for (std::size_t k = 0; k < b.weights.size(); ++k) {
    EXPECT_LT((a.weights[k] - b.weights[k]).cwiseAbs().maxCoeff(), 1e-5) << "layer " << k;
    EXPECT_LT((a.biases[k] - b.biases[k]).cwiseAbs().maxCoeff(), 1e-5) << "layer " << k;
  }
}

double mean_error(const SirenWeights& w, const TrainingSet& probe) {
  Eigen::VectorXd values;
  evaluate_fused(w, probe.exact_points.cast<double>(), values, nullptr);
  return (values - probe.exact_targets.cast<double>()).cwiseAbs().mean();
}

// Training goes on after a growth: the error at fixed probe points keeps falling, the step right
// after the growth does not undo what was learnt, and it ends near the run without a growth.
TEST(InputRenormalisation, TrainingAfterAGrowthStillReducesTheError) {
  for (const bool fused_trainer : {true, false}) {
    SCOPED_TRACE(fused_trainer ? "fused" : "libtorch");
    const SirenWeights w = network_in_box_a(2, 64, 21);
    TrainingOptions o;
    o.learning_rate = 1e-3;
    auto make = [&]() -> std::unique_ptr<Trainer> {
      if (fused_trainer) return std::make_unique<FusedTrainer>(w, o, FusedKernel::kAuto);
      return std::make_unique<SirenTrainer>(w, o);
    };
    std::unique_ptr<Trainer> grown = make(), fixed = make();
    const TrainingSet probe = sphere_set(2000, 999);
    const int before_growth = 60, after_growth = 60;
    for (int step = 0; step < before_growth; ++step) {
      const TrainingSet set = sphere_set(500, step);
      grown->step(set);
      fixed->step(set);
    }
    const double at_growth = mean_error(grown->weights(), probe);
    grown->renormalise_to_box(kLoB, kHiB);
    EXPECT_NEAR(mean_error(grown->weights(), probe), at_growth, 1e-5);  // the growth alone changes nothing
    grown->step(sphere_set(500, before_growth));
    const double after_one = mean_error(grown->weights(), probe);
    for (int step = 1; step < after_growth; ++step) grown->step(sphere_set(500, before_growth + step));
    for (int step = 0; step < after_growth; ++step) fixed->step(sphere_set(500, before_growth + step));
    const double end_grown = mean_error(grown->weights(), probe), end_fixed = mean_error(fixed->weights(), probe);
    std::printf("%s: mean error at the growth %.4f m, one step later %.4f m, %d steps later %.4f m (without a growth "
                "%.4f m)\n", fused_trainer ? "fused" : "libtorch", at_growth, after_one, after_growth, end_grown, end_fixed);
    EXPECT_LT(after_one, 1.05 * at_growth);
    EXPECT_LT(end_grown, 0.8 * at_growth);
    EXPECT_LT(end_grown, 1.5 * end_fixed);
  }
}

}  // namespace
