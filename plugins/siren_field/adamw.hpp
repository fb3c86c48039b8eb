#pragma once
// AdamW on Eigen float arrays, step for step what torch.optim.AdamW does (betas 0.9 / 0.999,
// eps 1e-8, no amsgrad): decoupled weight decay p *= 1 - lr * wd, then the Adam update with
// bias corrections.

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

 private:
  double lr_, wd_;
  std::int64_t t_ = 0;
  std::vector<Eigen::ArrayXf> m_, v_;  // first and second moment per parameter
};

}  // namespace c3to::siren
