#pragma once
// The weights of a SIREN MLP and the fused value + gradient evaluation of a batch in float32
// (hand-written forward and backward pass with Eigen). No libtorch here: the planner's hot path
// runs on plain matrices.
//
// Network: x_n = (x - input_offset) .* input_scale  (metres -> roughly [-1, 1] over the map box)
//          h_1 = sin(omega0_first * (W_1 x_n + b_1))
//          h_k = sin(omega0 * (W_k h_{k-1} + b_k))      k = 2 .. L
//          f   = w_out . h_L + b_out                     (metres)

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace c3to::siren {

struct SirenWeights {
  float omega0_first = 30.0f;
  float omega0 = 30.0f;
  Eigen::Vector3f input_offset = Eigen::Vector3f::Zero();
  Eigen::Vector3f input_scale = Eigen::Vector3f::Ones();
  /// Sine layers first, the linear output layer last (1 x width).
  std::vector<Eigen::MatrixXf> weights;
  std::vector<Eigen::VectorXf> biases;

  std::size_t hidden_layers() const { return weights.empty() ? 0 : weights.size() - 1; }
  std::size_t width() const { return weights.empty() ? 0 : static_cast<std::size_t>(weights.front().rows()); }
  std::size_t parameter_count() const;
  /// Empty when the shapes form a 3 -> ... -> 1 chain; otherwise what is wrong.
  std::string check_shapes() const;
};

/// SIREN initialisation (Sitzmann et al. 2020): first layer U(-1/3, 1/3), later layers
/// U(-sqrt(6/n)/omega0, sqrt(6/n)/omega0), biases U(-1/sqrt(n), 1/sqrt(n)) like nn.Linear.
/// Deterministic for a given seed.
SirenWeights init_siren(int hidden_layers, int width, float omega0_first, float omega0, std::uint64_t seed);

/// Sets input_offset / input_scale so that the box [lo, hi] maps to [-1, 1]^3.
void normalise_to_box(SirenWeights& w, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

/// A change of the input normalisation absorbed into the first layer (renormalise_to_box). With
/// x_n = (x - c) .* s before and x_n' = (x - c') .* s' after, x_n = r .* x_n' + u, so
/// W_1 x_n + b_1 = W_1' x_n' + b_1' for W_1' = W_1 diag(r) and b_1' = b_1 + W_1 u.
struct InputRenormalisation {
  Eigen::Vector3d ratio = Eigen::Vector3d::Ones();  ///< r = s / s' per input axis
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();  ///< u = (c' - c) .* s
};

/// Sets the normalisation to the box [lo, hi] (as normalise_to_box) and rewrites the first
/// layer's weights and bias so that the network computes the same function of x (up to float
/// rounding; omega0_first multiplies W_1 x_n + b_1 as a whole, so it is unaffected). Returns the
/// change, for the optimiser's state of the first layer.
InputRenormalisation renormalise_to_box(SirenWeights& w, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

/// Which code runs the fused products and sines.
enum class FusedKernel {
  kAuto,        ///< the widest of AVX-512, AVX2 + FMA the CPU runs, else portable (never bf16)
  kAvx512Bf16,  ///< AVX-512F with AVX512_BF16 products (bfloat16 weights and inputs, float sums)
                ///< and float SLEEF sines (avx512_bf16_kernels.cpp)
  kAvx512,      ///< hand-vectorised AVX-512F products and SLEEF sines (avx512_kernels.cpp)
  kAvx2,        ///< hand-vectorised AVX2 + FMA products and SLEEF sines (avx2_kernels.cpp)
  kPortable,    ///< Eigen, for the build's baseline instruction set
};

struct SimdKernels;

/// A SIREN ready for fused evaluation (keeps packed copies of the weights for the SIMD kernels).
class FusedSiren {
 public:
  /// Throws c3to::Error for kAvx512 / kAvx2 on a CPU without that instruction set, or for
  /// inconsistent shapes.
  FusedSiren(SirenWeights weights, FusedKernel kernel);

  const SirenWeights& weights() const { return w_; }
  /// "AVX-512 bf16", "AVX-512", "AVX2" or "portable".
  const char* kernel_name() const;
  /// Bytes of the weights and of their packed copies.
  std::size_t memory_bytes() const;

  /// Evaluates `points` (3 x N, metres). Writes N values and, when `gradients` is non-null, the
  /// 3 x N gradient with respect to the points in metres. Thread-safe (per-thread scratch).
  void evaluate(const Eigen::Matrix3Xd& points, Eigen::VectorXd& values, Eigen::Matrix3Xd* gradients) const;

 private:
  void evaluate_block(const Eigen::Ref<const Eigen::Matrix3Xd>& points, Eigen::Ref<Eigen::VectorXd> values,
                      Eigen::Matrix3Xd* gradients, Eigen::Index first) const;

  SirenWeights w_;
  const SimdKernels* simd_ = nullptr;  // null: portable
  std::vector<const SimdKernels*> products_;  // per layer: simd_, or its float kernels for the first
  // The SIMD kernels' packed copies of W_k and W_k^T, empty where they do not apply.
  std::vector<std::vector<float>> packed_, packed_transposed_;
  Eigen::Index max_width_ = 3;  // widest layer input or output
};

/// One-off fused evaluation with the portable kernel (for checks; prefer a FusedSiren).
void evaluate_fused(const SirenWeights& w, const Eigen::Matrix3Xd& points, Eigen::VectorXd& values,
                    Eigen::Matrix3Xd* gradients);

}  // namespace c3to::siren
