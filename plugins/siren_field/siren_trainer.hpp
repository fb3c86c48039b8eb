#pragma once
// AdamW training of a SIREN on distance samples: the interface, and its libtorch autograd
// implementation (the torch headers stay in siren_trainer.cpp). The fused implementation, with
// hand-derived gradients on BLAS products, is in fused_trainer.hpp.
//
// Loss per step, averaged over the batch:
//   l1_weight      * mean |f(x_i) - d_i|                     over samples with an exact target
//   eikonal_weight * mean | |grad f(x_i)| - 1 |              over every sample
//   free_space_weight * mean( relu(f(x_j) - b_j) + relu(-f(x_j)) )  over free-space samples
//                                                            with an upper bound b_j (iSDF)

#include "siren_weights.hpp"

#include <memory>
#include <string>

namespace c3to::siren {

struct TrainingOptions {
  double learning_rate = 1e-4;
  double weight_decay = 0.012;
  double l1_weight = 5.0;
  double eikonal_weight = 2.0;
  double free_space_weight = 0.0;
  /// Samples per pass; a step over more samples accumulates the gradients of several passes
  /// (the same loss and gradient, less memory: the double backward's intermediates of 36 000
  /// samples are far beyond the caches). 0: the whole set in one pass.
  int chunk_samples = 0;
};

/// Samples of one training round (points in metres).
struct TrainingSet {
  Eigen::Matrix3Xf exact_points;   ///< samples with a known signed distance
  Eigen::VectorXf exact_targets;
  Eigen::Matrix3Xf bound_points;   ///< free-space samples whose distance is at most bound
  Eigen::VectorXf bounds;

  Eigen::Index size() const { return exact_points.cols() + bound_points.cols(); }
};

struct StepLoss {
  double total = 0.0;
  double l1 = 0.0;       ///< mean absolute error over the exact samples (metres)
  double eikonal = 0.0;
  double free_space = 0.0;
};

/// One network under training. Call from one thread at a time.
class Trainer {
 public:
  virtual ~Trainer() = default;
  /// One AdamW step over the whole set.
  virtual StepLoss step(const TrainingSet& set) = 0;
  /// The loss and its gradient with respect to every weight and bias (in `gradient`, shaped like
  /// the weights), without changing the network.
  virtual StepLoss gradients(const TrainingSet& set, SirenWeights& gradient) = 0;
  /// The current weights (a copy, for a snapshot).
  virtual SirenWeights weights() const = 0;
  /// Moves the input normalisation to the box [lo, hi] without changing the network's function
  /// (renormalise_to_box) and carries the first layer's optimiser moments over to the new
  /// variables (renormalise_first_layer_moments in adamw.hpp); training continues from there.
  virtual void renormalise_to_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) = 0;
  /// E.g. "libtorch autograd" or "fused AVX-512 on OpenBLAS 0.3.21 ...".
  virtual std::string describe() const = 0;
};

/// The libtorch autograd trainer (the reference the fused one is tested against).
class SirenTrainer final : public Trainer {
 public:
  SirenTrainer(const SirenWeights& initial, const TrainingOptions& options);
  ~SirenTrainer() override;
  SirenTrainer(const SirenTrainer&) = delete;
  SirenTrainer& operator=(const SirenTrainer&) = delete;

  StepLoss step(const TrainingSet& set) override;
  StepLoss gradients(const TrainingSet& set, SirenWeights& gradient) override;
  SirenWeights weights() const override;
  void renormalise_to_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) override;
  std::string describe() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace c3to::siren
