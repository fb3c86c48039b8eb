#include "siren_weights.hpp"

#include "avx2_kernels.hpp"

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

FusedSiren::FusedSiren(SirenWeights weights, FusedKernel kernel) : w_(std::move(weights)) {
  const std::string shapes = w_.check_shapes();
  if (!shapes.empty()) throw Error("siren_field: invalid SIREN weights: " + shapes);
  if (kernel == FusedKernel::kAvx2 && !avx2_available()) {
    throw Error("siren_field: fused_kernel avx2 needs a CPU with AVX2 and FMA; use auto or portable");
  }
  avx2_ = kernel == FusedKernel::kAvx2 || (kernel == FusedKernel::kAuto && avx2_available());
  for (const auto& m : w_.weights) row_major_.push_back(m.transpose());
}

namespace {
// Columns per block: keeps the width x block activations of every layer in cache.
constexpr Eigen::Index kBlock = 128;
}  // namespace

void FusedSiren::evaluate_block(const Eigen::Ref<const Eigen::Matrix3Xd>& points, Eigen::Ref<Eigen::VectorXd> values,
                                Eigen::Matrix3Xd* gradients, Eigen::Index first) const {
  const std::size_t layers = w_.weights.size() - 1;  // sine layers
  const Eigen::Index n = points.cols();
  const int ni = static_cast<int>(n);
  // The kernels need the summed dimension in multiples of 8 (every layer but the first).
  auto fits = [this](std::size_t k) { return avx2_ && w_.weights[k].cols() % 8 == 0; };
  Eigen::MatrixXf h = ((points.cast<float>().colwise() - w_.input_offset).array().colwise() * w_.input_scale.array())
                          .matrix();
  // d(sin(omega z))/dz of every sine layer, kept for the backward pass.
  std::vector<Eigen::MatrixXf> slope(gradients ? layers : 0);
  Eigen::MatrixXf z;
  for (std::size_t k = 0; k <= layers; ++k) {
    const Eigen::MatrixXf& wk = w_.weights[k];
    if (fits(k)) {
      z.resize(wk.rows(), n);
      avx2_forward(row_major_[k].data(), w_.biases[k].data(), static_cast<int>(wk.rows()), static_cast<int>(wk.cols()),
                   h.data(), ni, z.data());
    } else {
      z.noalias() = wk * h;
      z.colwise() += w_.biases[k];
    }
    if (k == layers) break;
    const float omega = k == 0 ? w_.omega0_first : w_.omega0;
    z *= omega;
    h = z.array().sin().matrix();
    if (gradients) slope[k] = (omega * z.array().cos()).matrix();
  }
  values.segment(first, n) = z.row(0).transpose().cast<double>();
  if (!gradients) return;
  // Backward: g = df/dh_k, starting from the output layer's row.
  Eigen::MatrixXf g = w_.weights[layers].transpose().replicate(1, n);
  Eigen::MatrixXf next;
  for (std::size_t k = layers; k-- > 0;) {
    g.array() *= slope[k].array();
    const Eigen::MatrixXf& wk = w_.weights[k];
    if (fits(k)) {
      next.resize(wk.cols(), n);
      avx2_backward(row_major_[k].data(), static_cast<int>(wk.rows()), static_cast<int>(wk.cols()), g.data(), ni,
                    next.data());
    } else {
      next.noalias() = wk.transpose() * g;
    }
    g.swap(next);
  }
  gradients->middleCols(first, n) = (g.array().colwise() * w_.input_scale.array()).matrix().cast<double>();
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
