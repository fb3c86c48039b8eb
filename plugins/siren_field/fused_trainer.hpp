#pragma once
// The SIREN trainer without autograd: the loss's gradient with respect to every weight, eikonal
// term included, derived by hand and computed with BLAS products (sgemm) and the fused query
// kernels' vectorised sines, in passes of a fixed number of samples over buffers that are
// allocated once. Matches SirenTrainer (libtorch autograd) to float rounding (tested).
//
// Per pass of n samples (columns), with a_0 = x_n the normalised points, for sine layer k:
//   forward          z_k = W_k a_k + b_k,  a_{k+1} = sin(w_k z_k),  c_k = w_k cos(w_k z_k);
//                    f = W_L a_L + b_L
//   input gradient   q_L = W_L^T,  p_k = q_{k+1} .* c_k,  q_k = W_k^T p_k;  grad_x f = q_0 .* scale
//   its reverse      (one direction per sample, the loss's adjoint of q_0):
//                    pbar_k = W_k qbar_k,  dW_k += p_k qbar_k^T,  qbar_{k+1} = pbar_k .* c_k,
//                    zbar_k = -w_k^2 a_{k+1} .* pbar_k .* q_{k+1},  dW_L += sum qbar_L^T
//   the forward's reverse  abar_L = W_L^T fbar,  zbar_k += abar_{k+1} .* c_k,
//                    dW_k += zbar_k a_k^T,  db_k += sum zbar_k,  abar_k = W_k^T zbar_k
// Six products of each hidden W per sample (libtorch's double backward does more, and keeps
// every intermediate of the whole set alive).

#include "adamw.hpp"
#include "siren_trainer.hpp"

#include <vector>

namespace c3to::siren {

struct SimdKernels;

class FusedTrainer final : public Trainer {
 public:
  /// `kernel` picks the sine kernels (as for queries); the products are the BLAS's.
  /// options.chunk_samples = 0 means 512 samples per pass. Throws c3to::Error for a kernel the
  /// CPU lacks or inconsistent shapes.
  FusedTrainer(const SirenWeights& initial, const TrainingOptions& options, FusedKernel kernel);

  StepLoss step(const TrainingSet& set) override;
  StepLoss gradients(const TrainingSet& set, SirenWeights& gradient) override;
  SirenWeights weights() const override { return w_; }
  void renormalise_to_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) override;
  std::string describe() const override;

 private:
  using MapF = Eigen::Map<Eigen::MatrixXf>;
  StepLoss accumulate(const TrainingSet& set);
  void pass(Eigen::Index begin, Eigen::Index n, StepLoss& loss);
  void sine(std::size_t k, float* z, Eigen::Index n, float* slope) const;

  SirenWeights w_;
  TrainingOptions options_;
  const SimdKernels* simd_ = nullptr;  // null: portable sines
  AdamW optimizer_;
  Eigen::Index chunk_ = 512;
  std::vector<Eigen::Index> dims_;  // d_0 = 3, d_{k+1} = rows of W_k

  // The set of this step, merged: exact samples first, then free-space bounds.
  Eigen::Matrix3Xf points_;
  Eigen::VectorXf targets_;
  Eigen::Index n_exact_ = 0, n_total_ = 0, n_bound_ = 0;

  // Gradient accumulators, shaped like the weights.
  std::vector<Eigen::MatrixXf> dw_;
  std::vector<Eigen::VectorXf> db_;

  // Per-pass buffers (d x chunk floats each, allocated once): activations a_k, slopes c_k, the
  // input gradient's q_k, the injected adjoints zbar_k, and three temporaries.
  std::vector<std::vector<float>> a_, c_, q_, zb_;
  std::vector<float> t1_, t2_, t3_;
  Eigen::VectorXf f_, fbar_;
};

}  // namespace c3to::siren
