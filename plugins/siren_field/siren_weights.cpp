#include "siren_weights.hpp"

#include "simd_kernels.hpp"

#include <c3to/error.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

namespace c3to::siren {

std::size_t SirenWeights::parameter_count() const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < weights.size(); ++i) n += weights[i].size() + biases[i].size();
  return n;
}

std::string SirenWeights::check_shapes() const {
  std::ostringstream why;
  if (weights.size() < 2 || weights.size() != biases.size()) {
    why << "expected at least one sine layer and a linear output layer, got " << weights.size() << " weight and "
        << biases.size() << " bias tensors";
    return why.str();
  }
  Eigen::Index in = 3;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (weights[i].cols() != in || biases[i].size() != weights[i].rows()) {
      why << "layer " << i << ": weight " << weights[i].rows() << "x" << weights[i].cols() << ", bias "
          << biases[i].size() << " do not follow an input of width " << in;
      return why.str();
    }
    in = weights[i].rows();
  }
  if (in != 1) {
    why << "the output layer has " << in << " outputs, expected 1";
    return why.str();
  }
  return {};
}

SirenWeights init_siren(int hidden_layers, int width, float omega0_first, float omega0, std::uint64_t seed) {
  SirenWeights w;
  w.omega0_first = omega0_first;
  w.omega0 = omega0;
  std::mt19937_64 rng(seed);
  auto uniform = [&rng](Eigen::Index rows, Eigen::Index cols, double bound) {
    std::uniform_real_distribution<double> u(-bound, bound);
    Eigen::MatrixXf m(rows, cols);
    for (Eigen::Index j = 0; j < cols; ++j)
      for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = static_cast<float>(u(rng));
    return m;
  };
  Eigen::Index in = 3;
  for (int layer = 0; layer <= hidden_layers; ++layer) {
    const bool output = layer == hidden_layers;
    const Eigen::Index out = output ? 1 : width;
    const double n = static_cast<double>(in);
    const double bound = layer == 0 ? 1.0 / n : std::sqrt(6.0 / n) / omega0;
    w.weights.push_back(uniform(out, in, bound));
    w.biases.push_back(uniform(out, 1, 1.0 / std::sqrt(n)).col(0));
    in = out;
  }
  return w;
}

void normalise_to_box(SirenWeights& w, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const Eigen::Vector3d half = (0.5 * (hi - lo)).cwiseMax(1e-6);
  w.input_offset = (0.5 * (lo + hi)).cast<float>();
  w.input_scale = half.cwiseInverse().cast<float>();
}

InputRenormalisation renormalise_to_box(SirenWeights& w, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const Eigen::Vector3d c = w.input_offset.cast<double>(), s = w.input_scale.cast<double>();
  normalise_to_box(w, lo, hi);
  // From the float values the forward pass will use, so that only the products' rounding differs.
  InputRenormalisation change;
  change.ratio = s.cwiseQuotient(w.input_scale.cast<double>());
  change.shift = (w.input_offset.cast<double>() - c).cwiseProduct(s);
  const Eigen::MatrixXd w1 = w.weights.front().cast<double>();
  w.biases.front() = (w.biases.front().cast<double>() + w1 * change.shift).cast<float>();
  w.weights.front() = (w1 * change.ratio.asDiagonal()).cast<float>();
  return change;
}

FusedSiren::FusedSiren(SirenWeights weights, FusedKernel kernel) : w_(std::move(weights)) {
  const std::string shapes = w_.check_shapes();
  if (!shapes.empty()) throw Error("siren_field: invalid SIREN weights: " + shapes);
  simd_ = select_kernels(kernel);
  auto packed = [](const SimdKernels* simd, const Eigen::MatrixXf& a) {
    std::vector<float> p;
    if (simd && a.rows() % simd->rows_multiple == 0 && a.cols() <= simd->max_columns) {
      p.resize(static_cast<std::size_t>(simd->packed_floats(static_cast<int>(a.rows()), static_cast<int>(a.cols()))));
      simd->pack(a.data(), static_cast<int>(a.rows()), static_cast<int>(a.cols()), p.data());
    }
    return p;
  };
  for (const auto& m : w_.weights) {
    // The first layer's inputs are the coordinates: in bfloat16 they would step by 2^-8 of the
    // box's half size (3 cm in a 16 m box), so that layer keeps float products (3 columns: cheap).
    const SimdKernels* simd = products_.empty() && simd_ ? simd_->float_kernels : simd_;
    products_.push_back(simd);
    packed_.push_back(packed(simd, m));
    packed_transposed_.push_back(packed(simd, m.transpose()));
    max_width_ = std::max({max_width_, m.rows(), m.cols()});
  }
}

namespace {

// Columns per block: keeps the width x block activations of every layer in cache.
constexpr Eigen::Index kBlock = 128;

// Per-thread working memory of evaluate_block: grown on demand and then reused, so that a
// query allocates nothing (the planner queries a few points thousands of times per second).
struct Scratch {
  std::vector<float> a, b;   // activations / backward vectors, ping-pong
  std::vector<float> slope;  // d sin(omega z) / dz of every sine layer, for the backward pass
};

float* grow(std::vector<float>& v, Eigen::Index size) {
  if (static_cast<Eigen::Index>(v.size()) < size) v.resize(static_cast<std::size_t>(size));
  return v.data();
}

}  // namespace

bool avx2_available() { return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"); }
bool avx512_available() { return __builtin_cpu_supports("avx512f"); }
bool avx512_bf16_available() { return avx512_available() && __builtin_cpu_supports("avx512bf16"); }

const SimdKernels* select_kernels(FusedKernel kernel) {
  if (kernel == FusedKernel::kAvx512Bf16) {
    if (!avx512_bf16_available()) {
      throw Error("siren_field: fused_kernel avx512_bf16 needs a CPU with AVX-512F and AVX512_BF16; use auto, avx512, "
                  "avx2 or portable");
    }
    return &kAvx512Bf16Kernels;
  }
  if (kernel == FusedKernel::kAvx512 && !avx512_available()) {
    throw Error("siren_field: fused_kernel avx512 needs a CPU with AVX-512F; use auto, avx2 or portable");
  }
  if (kernel == FusedKernel::kAvx2 && !avx2_available()) {
    throw Error("siren_field: fused_kernel avx2 needs a CPU with AVX2 and FMA; use auto or portable");
  }
  if (kernel == FusedKernel::kAvx512 || (kernel == FusedKernel::kAuto && avx512_available())) return &kAvx512Kernels;
  if (kernel == FusedKernel::kAvx2 || (kernel == FusedKernel::kAuto && avx2_available())) return &kAvx2Kernels;
  return nullptr;
}

const char* FusedSiren::kernel_name() const { return simd_ ? simd_->name : "portable"; }

std::size_t FusedSiren::memory_bytes() const {
  std::size_t floats = w_.parameter_count();
  for (std::size_t k = 0; k < packed_.size(); ++k) floats += packed_[k].size() + packed_transposed_[k].size();
  return floats * sizeof(float);
}

void FusedSiren::evaluate_block(const Eigen::Ref<const Eigen::Matrix3Xd>& points, Eigen::Ref<Eigen::VectorXd> values,
                                Eigen::Matrix3Xd* gradients, Eigen::Index first) const {
  using MapF = Eigen::Map<Eigen::MatrixXf>;
  const std::size_t layers = w_.weights.size() - 1;  // sine layers
  const Eigen::Index n = points.cols();
  const int ni = static_cast<int>(n);
  thread_local Scratch scratch;
  float* in = grow(scratch.a, max_width_ * n);
  float* out = grow(scratch.b, max_width_ * n);
  float* slopes = gradients ? grow(scratch.slope, static_cast<Eigen::Index>(layers) * max_width_ * n) : nullptr;

  MapF(in, 3, n) = ((points.cast<float>().colwise() - w_.input_offset).array().colwise() * w_.input_scale.array()).matrix();
  for (std::size_t k = 0; k < layers; ++k) {
    const Eigen::MatrixXf& wk = w_.weights[k];
    const Eigen::Index rows = wk.rows();
    const float omega = k == 0 ? w_.omega0_first : w_.omega0;
    float* slope = slopes ? slopes + static_cast<Eigen::Index>(k) * max_width_ * n : nullptr;
    MapF z(out, rows, n);
    if (!packed_[k].empty()) {
      products_[k]->product(packed_[k].data(), static_cast<int>(rows), static_cast<int>(wk.cols()), in, ni, out);
      simd_->sine_layer(out, w_.biases[k].data(), omega, static_cast<int>(rows), ni, slope);
    } else {
      z.noalias() = wk * MapF(in, wk.cols(), n);
      z = ((z.colwise() + w_.biases[k]) * omega);
      if (slope) MapF(slope, rows, n) = (omega * z.array().cos()).matrix();
      z = z.array().sin().matrix();
    }
    std::swap(in, out);
  }
  const Eigen::MatrixXf& w_out = w_.weights[layers];
  const MapF h(in, w_out.cols(), n);
  values.segment(first, n) = ((w_out * h).row(0).array() + w_.biases[layers][0]).transpose().cast<double>();
  if (!gradients) return;
  // Backward: g = df/dh_k, starting from the output layer's row.
  MapF(out, w_out.cols(), n) = w_out.transpose().replicate(1, n);
  std::swap(in, out);
  for (std::size_t k = layers; k-- > 0;) {
    const Eigen::MatrixXf& wk = w_.weights[k];
    MapF g(in, wk.rows(), n);
    g.array() *= MapF(slopes + static_cast<Eigen::Index>(k) * max_width_ * n, wk.rows(), n).array();
    if (!packed_transposed_[k].empty()) {
      products_[k]->product(packed_transposed_[k].data(), static_cast<int>(wk.cols()), static_cast<int>(wk.rows()), in, ni, out);
    } else {
      MapF(out, wk.cols(), n).noalias() = wk.transpose() * g;
    }
    std::swap(in, out);
  }
  gradients->middleCols(first, n) = (MapF(in, 3, n).array().colwise() * w_.input_scale.array()).matrix().cast<double>();
}

void FusedSiren::evaluate(const Eigen::Matrix3Xd& points, Eigen::VectorXd& values, Eigen::Matrix3Xd* gradients) const {
  const Eigen::Index n = points.cols();
  values.resize(n);
  if (gradients) gradients->resize(3, n);
  for (Eigen::Index first = 0; first < n; first += kBlock) {
    const Eigen::Index count = std::min(kBlock, n - first);
    evaluate_block(points.middleCols(first, count), values, gradients, first);
  }
}

void evaluate_fused(const SirenWeights& w, const Eigen::Matrix3Xd& points, Eigen::VectorXd& values,
                    Eigen::Matrix3Xd* gradients) {
  FusedSiren(w, FusedKernel::kPortable).evaluate(points, values, gradients);
}

}  // namespace c3to::siren
