#pragma once
// AdamW on Eigen float arrays, step for step what torch.optim.AdamW does (betas 0.9 / 0.999,
// eps 1e-8, no amsgrad): decoupled weight decay p *= 1 - lr * wd, then the Adam update with
// bias corrections.

#include "siren_weights.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace c3to::siren {

class AdamW {
 public:
  AdamW(double learning_rate, double weight_decay) : lr_(learning_rate), wd_(weight_decay) {}

  /// Registers a parameter of `size` floats (in the order step() is given them).
  void add_parameter(Eigen::Index size);
  /// Starts a step: advances the step count used by the bias corrections.
  void begin_step() { ++t_; }
  /// Updates parameter `index` (`size` floats at `p`) from its gradient `g`.
  void update(std::size_t index, float* p, const float* g);
  /// The first (m) and second (v) moment of parameter `index`, for a change of its variables.
  Eigen::ArrayXf& first_moment(std::size_t index) { return m_[index]; }
  Eigen::ArrayXf& second_moment(std::size_t index) { return v_[index]; }

 private:
  double lr_, wd_;
  std::int64_t t_ = 0;
  std::vector<Eigen::ArrayXf> m_, v_;  // first and second moment per parameter
};

/// The first layer's AdamW moments after renormalise_to_box changed its variables (both trainers
/// call this, so they stay step for step alike). The same loss's gradient in the new variables is
/// g_W' = (g_W - g_b u^T) diag(1/r), g_b' = g_b. The first moment, a weighted sum of gradients,
/// becomes exactly what that gradient history gives: m_W' = (m_W - m_b u^T) diag(1/r). The second,
/// a weighted sum of squares, would need the sums of g_W g_b, which AdamW does not keep; it becomes
/// its upper bound by Minkowski's inequality, v_W' = ((sqrt(v_W) + sqrt(v_b) |u|^T) diag(1/r))^2,
/// so that no step of the first layer after a growth is larger than that history's would be (a
/// reset would restart the first layer with full-size steps against a trained network). The bias
/// moments and the step count stay. `m_w`, `v_w`: width x 3 like W_1; `m_b`, `v_b`: width.
void renormalise_first_layer_moments(const InputRenormalisation& change, Eigen::Ref<Eigen::MatrixXf> m_w,
                                     const Eigen::Ref<const Eigen::VectorXf>& m_b, Eigen::Ref<Eigen::MatrixXf> v_w,
                                     const Eigen::Ref<const Eigen::VectorXf>& v_b);

}  // namespace c3to::siren
