// The AVX512_BF16 kernels: the panel product is the float sum of bfloat16-rounded factors for
// every shape the packing meets (odd inner dimensions, partial register blocks, partial point
// blocks), and a whole network evaluated with them stays within bfloat16's rounding of the
// float kernels.

#include "simd_kernels.hpp"
#include "siren_weights.hpp"

#include <c3to/error.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

namespace {

using c3to::siren::FusedKernel;
using c3to::siren::FusedSiren;

// Round to nearest even, as the hardware conversion does.
double bf16(float x) {
  std::uint32_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  bits = ((bits + 0x7fffu + ((bits >> 16) & 1u)) >> 16) << 16;
  float r;
  std::memcpy(&r, &bits, sizeof r);
  return r;
}

class Bf16Kernels : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!c3to::siren::avx512_bf16_available()) {
      // A clear error on such a CPU; the kernels themselves cannot run, so the test is skipped.
      EXPECT_THROW(FusedSiren(c3to::siren::init_siren(1, 16, 30.0f, 30.0f, 1), FusedKernel::kAvx512Bf16), c3to::Error);
      GTEST_SKIP() << "this CPU lacks AVX-512F or AVX512_BF16 (checked only that the kernel is refused)";
    }
  }
};

TEST_F(Bf16Kernels, ProductIsTheFloatSumOfRoundedFactors) {
  const auto& kernels = c3to::siren::kAvx512Bf16Kernels;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  // m: one and two registers of rows per panel; k: the first layer's 3, odd, a partial and
  // whole conversion blocks of 32; n: partial and whole blocks of 8 points.
  const struct {
    int m, k;
  } shapes[] = {{16, 3}, {48, 7}, {32, 33}, {16, 48}, {256, 256}, {80, 64}};
  for (const auto& s : shapes) {
    for (int n : {1, 7, 8, 13, 130}) {
      SCOPED_TRACE(std::to_string(s.m) + " x " + std::to_string(s.k) + ", " + std::to_string(n) + " points");
      std::vector<float> a(static_cast<std::size_t>(s.m) * s.k), in(static_cast<std::size_t>(s.k) * n);
      for (float& x : a) x = u(rng);
      for (float& x : in) x = u(rng);
      std::vector<float> packed(static_cast<std::size_t>(kernels.packed_floats(s.m, s.k)));
      ASSERT_EQ(packed.size(), static_cast<std::size_t>(s.m) * ((s.k + 1) / 2));
      kernels.pack(a.data(), s.m, s.k, packed.data());
      std::vector<float> out(static_cast<std::size_t>(s.m) * n, NAN);
      kernels.product(packed.data(), s.m, s.k, in.data(), n, out.data());
      double worst_rounded = 0.0, worst_float = 0.0;
      for (int j = 0; j < n; ++j) {
        for (int r = 0; r < s.m; ++r) {
          double rounded = 0.0, exact = 0.0, magnitude = 0.0;
          for (int c = 0; c < s.k; ++c) {
            const float ar = a[static_cast<std::size_t>(c) * s.m + r], x = in[static_cast<std::size_t>(j) * s.k + c];
            rounded += bf16(ar) * bf16(x);
            exact += static_cast<double>(ar) * x;
            magnitude += std::abs(static_cast<double>(ar) * x);
          }
          const double got = out[static_cast<std::size_t>(j) * s.m + r];
          worst_rounded = std::max(worst_rounded, std::abs(got - rounded) / magnitude);
          worst_float = std::max(worst_float, std::abs(got - exact) / magnitude);
        }
      }
      // Float accumulation of k products: a few float epsilons of the magnitude.
      EXPECT_LT(worst_rounded, 1e-6);
      // Against the unrounded factors the error is bfloat16's (2^-8 relative per factor): this
      // says that the factors really were rounded, i.e. the bf16 instructions ran.
      EXPECT_LT(worst_float, 2.0 * std::ldexp(1.0, -8));
      if (s.k > 3) {
        EXPECT_GT(worst_float, 1e-5);
      }
    }
  }
}

// A 4 x 256 SIREN (the paper's size) at initialisation, on points over its box: bf16 products
// against the float AVX-512 kernels. SIREN's initialisation keeps each layer's pre-activations of
// order one, so each hidden layer adds a few 2^-9 of relative error (both factors rounded); the
// first layer, on the coordinates, stays float. Measured: 0.5 % of the range for values, 0.6 %
// for gradients; rounding the coordinates too gave 2.5 % and 3.6 %, and a wrong layout or pairing
// of the factors gives errors of the order of the range itself.
TEST_F(Bf16Kernels, ANetworkStaysWithinBfloat16RoundingOfTheFloatKernels) {
  c3to::siren::SirenWeights w = c3to::siren::init_siren(4, 256, 30.0f, 30.0f, 7);
  c3to::siren::normalise_to_box(w, Eigen::Vector3d(-5, -5, 0), Eigen::Vector3d(5, 5, 4));
  const FusedSiren float_kernels(w, FusedKernel::kAvx512), bf16_kernels(w, FusedKernel::kAvx512Bf16);
  EXPECT_STREQ(bf16_kernels.kernel_name(), "AVX-512 bf16");
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> xy(-5.0, 5.0), z(0.0, 4.0);
  Eigen::Matrix3Xd points(3, 301);
  for (int i = 0; i < points.cols(); ++i) points.col(i) = Eigen::Vector3d(xy(rng), xy(rng), z(rng));
  Eigen::VectorXd v32, v16;
  Eigen::Matrix3Xd g32, g16;
  float_kernels.evaluate(points, v32, &g32);
  bf16_kernels.evaluate(points, v16, &g16);
  const double value_range = v32.cwiseAbs().maxCoeff(), gradient_range = g32.cwiseAbs().maxCoeff();
  const double value_error = (v16 - v32).cwiseAbs().maxCoeff(), gradient_error = (g16 - g32).cwiseAbs().maxCoeff();
  std::printf("values: range %.4g, bf16 error %.3g; gradients: range %.4g, bf16 error %.3g\n", value_range, value_error,
              gradient_range, gradient_error);
  EXPECT_GT(value_error, 0.0);  // bf16 ran
  EXPECT_LT(value_error, 0.015 * value_range);
  EXPECT_LT(gradient_error, 0.015 * gradient_range);
}

}  // namespace
