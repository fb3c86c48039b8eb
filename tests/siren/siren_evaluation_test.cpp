// The fused Eigen path against libtorch autograd, against finite differences, and the file
// round trip of a network.

#include "siren_support.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

namespace {

using siren_test::kBoundsMax;
using siren_test::kBoundsMin;
using siren_test::make_field;
using siren_test::relative_error;
using siren_test::vec;

c3to::Points random_points(int n, std::uint64_t seed, double margin) {
  std::mt19937_64 rng(seed);
  c3to::Points p(3, n);
  for (int i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) {
      std::uniform_real_distribution<double> u(kBoundsMin[a] - margin, kBoundsMax[a] + margin);
      p(a, i) = u(rng);
    }
  }
  return p;
}

std::map<std::string, c3to::ParamValue> network(std::int64_t layers, std::int64_t width, double omega_first,
                                                double omega, std::int64_t seed, const std::string& evaluator) {
  return {{"hidden_layers", layers},      {"hidden_width", width},           {"omega0_first", omega_first},
          {"omega0", omega},              {"seed", seed},                    {"evaluator", evaluator},
          {"bounds_min", vec(kBoundsMin)}, {"bounds_max", vec(kBoundsMax)}};
}

struct NetCase {
  std::int64_t layers, width;
  double omega_first, omega;
  std::int64_t seed;
  std::string kernel;  // fused_kernel: avx512, avx2 or portable
};

class FusedAgainstLibtorch : public ::testing::TestWithParam<NetCase> {};

TEST_P(FusedAgainstLibtorch, ValuesAndGradientsAgree) {
  const NetCase c = GetParam();
  auto fused_params = network(c.layers, c.width, c.omega_first, c.omega, c.seed, "fused");
  fused_params["fused_kernel"] = c.kernel;
  const char* missing = c.kernel == "avx512" ? (__builtin_cpu_supports("avx512f") ? nullptr : "avx512f")
                        : c.kernel == "avx2"
                            ? (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") ? nullptr : "avx2/fma")
                            : nullptr;
  if (missing) {
    // A clear error on such a CPU; the comparison needs the kernel, so it is skipped.
    EXPECT_THROW(make_field("siren_field", fused_params), c3to::Error)
        << "fused_kernel " << c.kernel << " accepted on a CPU without " << missing;
    GTEST_SKIP() << "fused_kernel " << c.kernel << " cannot run: this CPU lacks " << missing
                 << " (checked only that the field refuses it)";
  }
  const auto fused = make_field("siren_field", fused_params);
  const char* label = c.kernel == "avx512" ? "(AVX-512)" : c.kernel == "avx2" ? "(AVX2)" : "(portable)";
  EXPECT_NE(fused->snapshot()->describe().find(label), std::string::npos);
  const auto torch = make_field("siren_field", network(c.layers, c.width, c.omega_first, c.omega, c.seed, "autograd"));
  for (int n : {1, 7, 300}) {
    const c3to::Points points = random_points(n, static_cast<std::uint64_t>(c.seed * 100 + n), 1.0);
    c3to::FieldSamples a, b;
    fused->snapshot()->evaluate(points, a, true);
    torch->snapshot()->evaluate(points, b, true);
    EXPECT_LT(relative_error(a.distance, b.distance), 1e-4) << "n = " << n;
    EXPECT_LT(relative_error(a.gradient, b.gradient), 1e-4) << "n = " << n;
    EXPECT_GT(b.gradient.cwiseAbs().maxCoeff(), 1e-3);  // a real, non-constant network
    c3to::FieldSamples values_only;
    fused->snapshot()->evaluate(points, values_only, false);
    EXPECT_EQ(values_only.gradient.cols(), 0);
    EXPECT_EQ((values_only.distance - a.distance).cwiseAbs().maxCoeff(), 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(RandomNetworks, FusedAgainstLibtorch,
                         ::testing::Values(NetCase{1, 8, 30.0, 30.0, 1, "portable"}, NetCase{2, 32, 30.0, 30.0, 2, "portable"},
                                           NetCase{4, 256, 30.0, 30.0, 4, "portable"},
                                           NetCase{1, 8, 30.0, 30.0, 1, "avx2"}, NetCase{2, 32, 30.0, 30.0, 2, "avx2"},
                                           NetCase{3, 64, 10.0, 10.0, 3, "avx2"}, NetCase{4, 256, 30.0, 30.0, 4, "avx2"},
                                           NetCase{3, 48, 5.0, 20.0, 5, "avx2"},
                                           // 20 is no multiple of 8: the AVX2 evaluation falls back to Eigen
                                           NetCase{2, 20, 30.0, 30.0, 6, "avx2"},
                                           NetCase{1, 16, 30.0, 30.0, 1, "avx512"}, NetCase{2, 32, 30.0, 30.0, 2, "avx512"},
                                           NetCase{3, 48, 5.0, 20.0, 5, "avx512"}, NetCase{4, 256, 30.0, 30.0, 4, "avx512"},
                                           // 24 is no multiple of 16: Eigen for those products
                                           NetCase{2, 24, 30.0, 30.0, 6, "avx512"}));

// fused_kernel avx512_bf16 selects the bfloat16 products (siren_bf16_test.cpp checks their
// numerics) and says so; a CPU without them refuses it by name.
TEST(SirenEvaluation, TheBf16KernelIsAskedForByName) {
  auto params = network(2, 32, 30.0, 30.0, 3, "fused");
  params["fused_kernel"] = std::string("avx512_bf16");
  if (!__builtin_cpu_supports("avx512f") || !__builtin_cpu_supports("avx512bf16")) {
    EXPECT_THROW(make_field("siren_field", params), c3to::Error);
    GTEST_SKIP() << "this CPU lacks AVX512_BF16 (checked only that the field refuses it)";
  }
  const auto field = make_field("siren_field", params);
  EXPECT_NE(field->snapshot()->describe().find("(AVX-512 bf16)"), std::string::npos) << field->snapshot()->describe();
}

TEST(SirenEvaluation, PointwiseAutogradEqualsBatched) {
  const auto batched = make_field("siren_field", network(2, 32, 30.0, 30.0, 11, "autograd"));
  const auto pointwise = make_field("siren_field", network(2, 32, 30.0, 30.0, 11, "autograd_pointwise"));
  const c3to::Points points = random_points(20, 5, 0.0);
  c3to::FieldSamples a, b;
  batched->snapshot()->evaluate(points, a, true);
  pointwise->snapshot()->evaluate(points, b, true);
  EXPECT_LT(relative_error(a.distance, b.distance), 1e-5);
  EXPECT_LT(relative_error(a.gradient, b.gradient), 1e-5);
}

TEST(SirenEvaluation, GradientMatchesFiniteDifferences) {
  for (const char* evaluator : {"fused", "autograd"}) {
    const auto field = make_field("siren_field", network(3, 32, 30.0, 30.0, 21, evaluator));
    const c3to::FieldPtr f = field->snapshot();
    const c3to::Points points = random_points(25, 9, 0.0);
    c3to::FieldSamples s;
    f->evaluate(points, s, true);
    const double h = 1e-3;  // metres; float32 rounding stays well below the tolerance
    for (int i = 0; i < points.cols(); ++i) {
      for (int a = 0; a < 3; ++a) {
        c3to::Vec3 plus = points.col(i), minus = points.col(i);
        plus[a] += h;
        minus[a] -= h;
        const double fd = (f->distance(plus) - f->distance(minus)) / (2.0 * h);
        EXPECT_NEAR(s.gradient(a, i), fd, 2e-3 * std::max(1.0, std::abs(fd))) << evaluator << " point " << i << " axis " << a;
      }
    }
  }
}

TEST(SirenEvaluation, StatusesBeforeTraining) {
  const auto field = make_field("siren_field", network(1, 8, 30.0, 30.0, 1, "auto"));
  c3to::Points points(3, 3);
  points.col(0) = c3to::Vec3(0.0, 0.0, 1.0);  // inside bounds, nothing observed yet
  points.col(1) = c3to::Vec3(50.0, 0.0, 1.0);
  points.col(2) = c3to::Vec3(std::nan(""), 0.0, 1.0);
  c3to::FieldSamples s;
  field->snapshot()->evaluate(points, s, true);
  EXPECT_EQ(s.status[0], c3to::PointStatus::kUnknown);
  EXPECT_EQ(s.status[1], c3to::PointStatus::kOutside);
  EXPECT_EQ(s.status[2], c3to::PointStatus::kOutside);
  EXPECT_EQ(s.distance[2], 0.0);
  EXPECT_EQ(s.gradient.col(2).norm(), 0.0);
  EXPECT_TRUE(std::isfinite(s.distance[0]) && std::isfinite(s.distance[1]));
  EXPECT_NE(field->snapshot()->describe().find("fused"), std::string::npos);
  EXPECT_NE(field->map_updater(), nullptr);
  EXPECT_GT(field->memory_bytes(), 0u);
}

TEST(SirenEvaluation, SavedNetworkLoadsBackWithBoundsAndSameValues) {
  const auto original = make_field("siren_field", network(2, 24, 30.0, 15.0, 31, "fused"));
  const std::string path = testing::TempDir() + "siren_round_trip.pt";
  original->save(path);
  // No bounds given: the file's bounds_min / bounds_max attributes are used.
  const auto loaded = make_field("siren_field", {{"model", path}});
  const auto loaded_torch = make_field("siren_field", {{"model", path}, {"evaluator", "autograd"}});
  EXPECT_NE(loaded->snapshot()->describe().find("fused"), std::string::npos) << loaded->snapshot()->describe();
  EXPECT_EQ(loaded->snapshot()->bounds().min, kBoundsMin);
  EXPECT_EQ(loaded->snapshot()->bounds().max, kBoundsMax);
  const c3to::Points points = random_points(50, 3, 0.5);
  c3to::FieldSamples a, b, c;
  original->snapshot()->evaluate(points, a, true);
  loaded->snapshot()->evaluate(points, b, true);
  loaded_torch->snapshot()->evaluate(points, c, true);
  EXPECT_EQ((a.distance - b.distance).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_LT(relative_error(c.distance, a.distance), 1e-4);
  EXPECT_LT(relative_error(c.gradient, a.gradient), 1e-4);
  EXPECT_EQ(b.status[0] == c3to::PointStatus::kUnknown, false);  // a loaded model counts as observed
  std::remove(path.c_str());
}

}  // namespace
