#pragma once
// AdamW training of a SIREN on distance samples (libtorch autograd; the torch headers stay in
// siren_trainer.cpp).
//
// Loss per step, averaged over the batch:
//   l1_weight      * mean |f(x_i) - d_i|                     over samples with an exact target
//   eikonal_weight * mean | |grad f(x_i)| - 1 |              over every sample
//   free_space_weight * mean( relu(f(x_j) - b_j) + relu(-f(x_j)) )  over free-space samples
//                                                            with an upper bound b_j (iSDF)

#include "siren_weights.hpp"

#include <memory>

namespace c3to::siren {

struct TrainingOptions {
  double learning_rate = 4e-4;
  double weight_decay = 0.012;
  double l1_weight = 5.0;
  double eikonal_weight = 2.0;
  double free_space_weight = 0.0;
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

class SirenTrainer {
 public:
  SirenTrainer(const SirenWeights& initial, const TrainingOptions& options);
  ~SirenTrainer();
  SirenTrainer(const SirenTrainer&) = delete;
  SirenTrainer& operator=(const SirenTrainer&) = delete;

  /// One AdamW step over the whole set. Call from one thread at a time.
  StepLoss step(const TrainingSet& set);
  /// The current weights (a copy, for a snapshot).
  SirenWeights weights() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace c3to::siren
