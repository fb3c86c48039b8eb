#include "fused_trainer.hpp"

#include "blas_info.hpp"
#include "simd_kernels.hpp"

#include <c3to/error.hpp>

extern "C" {  // Debian's cblas.h (an alternatives link) may lack the C++ guard
#include <cblas.h>
}

#include <algorithm>
#include <cmath>

namespace c3to::siren {

namespace {

constexpr Eigen::Index kDefaultChunk = 512;

// C (m x n) = alpha op(A) op(B) + beta C, column-major, leading dimensions the row counts.
void gemm(bool trans_a, bool trans_b, Eigen::Index m, Eigen::Index n, Eigen::Index k, const float* a, const float* b,
          float beta, float* c) {
  const auto lda = static_cast<int>(trans_a ? k : m);
  const auto ldb = static_cast<int>(trans_b ? n : k);
  cblas_sgemm(CblasColMajor, trans_a ? CblasTrans : CblasNoTrans, trans_b ? CblasTrans : CblasNoTrans,
              static_cast<int>(m), static_cast<int>(n), static_cast<int>(k), 1.0f, a, lda, b, ldb, beta, c,
              static_cast<int>(m));
}

}  // namespace

FusedTrainer::FusedTrainer(const SirenWeights& initial, const TrainingOptions& options, FusedKernel kernel)
    : w_(initial), options_(options), optimizer_(options.learning_rate, options.weight_decay) {
  const std::string shapes = w_.check_shapes();
  if (!shapes.empty()) throw Error("siren_field: invalid SIREN weights: " + shapes);
  // The trainer takes only the sines from the table (its products are the BLAS's, in float):
  // bf16 queries train with the float kernels' sines, and say so.
  simd_ = select_kernels(kernel);
  if (simd_) simd_ = simd_->float_kernels;
  chunk_ = options.chunk_samples > 0 ? options.chunk_samples : kDefaultChunk;
  dims_.push_back(3);
  for (std::size_t k = 0; k < w_.weights.size(); ++k) {
    dims_.push_back(w_.weights[k].rows());
    dw_.push_back(Eigen::MatrixXf::Zero(w_.weights[k].rows(), w_.weights[k].cols()));
    db_.push_back(Eigen::VectorXf::Zero(w_.biases[k].size()));
    optimizer_.add_parameter(w_.weights[k].size());
    optimizer_.add_parameter(w_.biases[k].size());
  }
  const std::size_t layers = w_.weights.size() - 1;  // sine layers L
  const Eigen::Index widest = *std::max_element(dims_.begin(), dims_.end());
  auto make = [this](Eigen::Index rows) { return std::vector<float>(static_cast<std::size_t>(rows * chunk_)); };
  for (std::size_t k = 0; k <= layers; ++k) {
    a_.push_back(make(dims_[k]));
    q_.push_back(make(dims_[k]));
  }
  for (std::size_t k = 0; k < layers; ++k) {
    c_.push_back(make(dims_[k + 1]));
    zb_.push_back(make(dims_[k + 1]));
  }
  t1_ = make(widest);
  t2_ = make(widest);
  t3_ = make(widest);
  f_.resize(chunk_);
  fbar_.resize(chunk_);
}

std::string FusedTrainer::describe() const {
  return std::string("fused ") + (simd_ ? simd_->name : "portable") + " on " + blas_description();
}

// z (d x n, before the bias) -> sin(w (z + b)) in place, slope = w cos(w (z + b)).
void FusedTrainer::sine(std::size_t k, float* z, Eigen::Index n, float* slope) const {
  const Eigen::Index d = dims_[k + 1];
  const float omega = k == 0 ? w_.omega0_first : w_.omega0;
  if (simd_ && d % simd_->rows_multiple == 0) {
    simd_->sine_layer(z, w_.biases[k].data(), omega, static_cast<int>(d), static_cast<int>(n), slope);
    return;
  }
  MapF x(z, d, n);
  x = (x.colwise() + w_.biases[k]) * omega;
  MapF(slope, d, n) = (omega * x.array().cos()).matrix();
  x = x.array().sin().matrix();
}

void FusedTrainer::pass(Eigen::Index begin, Eigen::Index n, StepLoss& loss) {
  const std::size_t layers = w_.weights.size() - 1;
  const TrainingOptions& o = options_;
  const Eigen::Index d_last = dims_[layers];
  const Eigen::Vector3f& scale = w_.input_scale;

  // Forward.
  MapF(a_[0].data(), 3, n) = (points_.middleCols(begin, n).colwise() - w_.input_offset).array().colwise() * scale.array();
  for (std::size_t k = 0; k < layers; ++k) {
    gemm(false, false, dims_[k + 1], n, dims_[k], w_.weights[k].data(), a_[k].data(), 0.0f, a_[k + 1].data());
    sine(k, a_[k + 1].data(), n, c_[k].data());
  }
  const Eigen::Map<const Eigen::MatrixXf> a_last(a_[layers].data(), d_last, n);
  f_.head(n).transpose().noalias() = w_.weights[layers] * a_last;
  f_.head(n).array() += w_.biases[layers][0];

  // The loss's adjoint of f: L1 on exact samples, iSDF's bound on free-space samples.
  auto fbar = fbar_.head(n);
  fbar.setZero();
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index s = begin + i;
    const float f = f_[i];
    if (s < n_exact_) {
      const float e = f - targets_[s];
      loss.l1 += std::abs(e) / static_cast<double>(n_exact_);
      fbar[i] = static_cast<float>(o.l1_weight / static_cast<double>(n_exact_)) * static_cast<float>((e > 0) - (e < 0));
    } else if (o.free_space_weight > 0.0) {
      const float over = f - targets_[s];
      loss.free_space += (std::max(over, 0.0f) + std::max(-f, 0.0f)) / static_cast<double>(n_bound_);
      fbar[i] = static_cast<float>(o.free_space_weight / static_cast<double>(n_bound_)) *
                static_cast<float>((over > 0) - (f < 0));
    }
  }

  if (o.eikonal_weight > 0.0) {
    // The input gradient: q_L = W_L^T in every column, p_k = q_{k+1} .* c_k, q_k = W_k^T p_k.
    MapF(q_[layers].data(), d_last, n) = w_.weights[layers].transpose().replicate(1, n);
    for (std::size_t k = layers; k-- > 0;) {
      MapF p(t1_.data(), dims_[k + 1], n);
      p = (MapF(q_[k + 1].data(), dims_[k + 1], n).array() * MapF(c_[k].data(), dims_[k + 1], n).array()).matrix();
      gemm(true, false, dims_[k], n, dims_[k + 1], w_.weights[k].data(), p.data(), 0.0f, q_[k].data());
    }
    // The eikonal term and its adjoint qbar_0 of q_0 (df/dx_n; grad_x f = q_0 .* scale).
    MapF qbar(t2_.data(), 3, n);
    const float weight = static_cast<float>(o.eikonal_weight / static_cast<double>(n_total_));
    const float* q0 = q_[0].data();
    for (Eigen::Index i = 0; i < n; ++i) {
      float g[3];
      for (int a = 0; a < 3; ++a) g[a] = q0[3 * i + a] * scale[a];
      const float norm = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
      loss.eikonal += std::abs(norm - 1.0f) / static_cast<double>(n_total_);
      // d|g|/dg = g / |g| (0 at g = 0, as torch's norm), times the sign of |g| - 1.
      const float sign = static_cast<float>((norm > 1.0f) - (norm < 1.0f));
      const float factor = norm > 0.0f ? weight * sign / norm : 0.0f;
      for (int a = 0; a < 3; ++a) qbar(a, i) = factor * g[a] * scale[a];
    }
    // Reverse of the input gradient, layer by layer forwards (one direction per sample).
    float* qbar_k = t2_.data();
    float* pbar_k = t3_.data();
    for (std::size_t k = 0; k < layers; ++k) {
      const Eigen::Index d = dims_[k + 1];
      MapF p(t1_.data(), d, n);
      p = (MapF(q_[k + 1].data(), d, n).array() * MapF(c_[k].data(), d, n).array()).matrix();
      gemm(false, true, d, dims_[k], n, p.data(), qbar_k, 1.0f, dw_[k].data());
      gemm(false, false, d, n, dims_[k], w_.weights[k].data(), qbar_k, 0.0f, pbar_k);
      const float omega = k == 0 ? w_.omega0_first : w_.omega0;
      MapF pbar(pbar_k, d, n);
      MapF(zb_[k].data(), d, n) = (-omega * omega * MapF(a_[k + 1].data(), d, n).array() * pbar.array() *
                                   MapF(q_[k + 1].data(), d, n).array())
                                      .matrix();
      pbar = (pbar.array() * MapF(c_[k].data(), d, n).array()).matrix();  // now qbar_{k+1}
      std::swap(qbar_k, pbar_k);
    }
    dw_[layers].transpose() += MapF(qbar_k, d_last, n).rowwise().sum();
  } else {
    for (std::size_t k = 0; k < layers; ++k) MapF(zb_[k].data(), dims_[k + 1], n).setZero();
  }

  // Reverse of the forward pass.
  dw_[layers].noalias() += fbar.transpose() * a_last.transpose();
  db_[layers][0] += fbar.sum();
  float* abar = t1_.data();
  float* next = t2_.data();
  MapF(abar, d_last, n).noalias() = w_.weights[layers].transpose() * fbar.transpose();
  for (std::size_t k = layers; k-- > 0;) {
    const Eigen::Index d = dims_[k + 1];
    MapF zbar(abar, d, n);
    zbar = (zbar.array() * MapF(c_[k].data(), d, n).array() + MapF(zb_[k].data(), d, n).array()).matrix();
    gemm(false, true, d, dims_[k], n, abar, a_[k].data(), 1.0f, dw_[k].data());
    db_[k] += zbar.rowwise().sum();
    if (k > 0) {
      gemm(true, false, dims_[k], n, d, w_.weights[k].data(), abar, 0.0f, next);
      std::swap(abar, next);
    }
  }
}

StepLoss FusedTrainer::accumulate(const TrainingSet& set) {
  n_exact_ = set.exact_points.cols();
  n_bound_ = set.bound_points.cols();
  n_total_ = n_exact_ + n_bound_;
  points_.resize(3, n_total_);
  targets_.resize(n_total_);
  points_.leftCols(n_exact_) = set.exact_points;
  points_.rightCols(n_bound_) = set.bound_points;
  targets_.head(n_exact_) = set.exact_targets;
  targets_.tail(n_bound_) = set.bounds;
  for (std::size_t k = 0; k < dw_.size(); ++k) {
    dw_[k].setZero();
    db_[k].setZero();
  }
  StepLoss loss;
  for (Eigen::Index begin = 0; begin < n_total_; begin += chunk_) pass(begin, std::min(chunk_, n_total_ - begin), loss);
  loss.total = options_.l1_weight * loss.l1 + options_.eikonal_weight * loss.eikonal +
               (options_.free_space_weight > 0.0 ? options_.free_space_weight * loss.free_space : 0.0);
  return loss;
}

StepLoss FusedTrainer::step(const TrainingSet& set) {
  const StepLoss loss = accumulate(set);
  optimizer_.begin_step();
  for (std::size_t k = 0; k < w_.weights.size(); ++k) {
    optimizer_.update(2 * k, w_.weights[k].data(), dw_[k].data());
    optimizer_.update(2 * k + 1, w_.biases[k].data(), db_[k].data());
  }
  return loss;
}

void FusedTrainer::renormalise_to_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const InputRenormalisation change = c3to::siren::renormalise_to_box(w_, lo, hi);
  const Eigen::Index width = w_.weights.front().rows();
  // Parameters 0 and 1 are W_1 and b_1 (the order of add_parameter), W_1 column-major like Eigen's.
  renormalise_first_layer_moments(change, MapF(optimizer_.first_moment(0).data(), width, 3),
                                  optimizer_.first_moment(1).matrix(), MapF(optimizer_.second_moment(0).data(), width, 3),
                                  optimizer_.second_moment(1).matrix());
}

StepLoss FusedTrainer::gradients(const TrainingSet& set, SirenWeights& gradient) {
  const StepLoss loss = accumulate(set);
  gradient = w_;
  gradient.weights = dw_;
  gradient.biases = db_;
  return loss;
}

}  // namespace c3to::siren
