#pragma once
// A TorchScript module mapping [N,3] points (metres) to [N] or [N,1] distances (metres): load,
// validate, save, and evaluate with batched autograd. The only interface to libtorch's JIT; the
// torch headers stay inside torch_model.cpp (they compile slowly).

#include "siren_weights.hpp"

#include <c3to/types.hpp>

#include <memory>
#include <optional>
#include <string>

namespace c3to::siren {

class TorchModel {
 public:
  /// Loads and checks `path`: a readable TorchScript archive whose forward maps a float [N,3]
  /// tensor to [N] or [N,1]. Throws c3to::Error naming the file and what was expected.
  static TorchModel load(const std::string& path);
  /// A TorchScript module with the structure and weights of `w` (the file format this plugin
  /// writes), carrying `bounds` as the attributes bounds_min / bounds_max.
  static TorchModel from_siren(const SirenWeights& w, const Aabb& bounds);

  /// Writes the module to `path` atomically: a temporary file in the same folder, then rename.
  /// Throws c3to::Error naming the file on failure.
  void save(const std::string& path) const;

  /// One batched forward for all columns, and when `gradients` is non-null one autograd pass.
  void evaluate(const Points& points, Eigen::VectorXd& values, Eigen::Matrix3Xd* gradients) const;
  /// The same one point at a time (a forward and an autograd pass per point, as the paper's
  /// authors query their network); kept to measure against.
  void evaluate_pointwise(const Points& points, Eigen::VectorXd& values, Eigen::Matrix3Xd* gradients) const;

  /// The SIREN weights when the module is a recognised SIREN MLP: parameters in order forming
  /// alternating [out,in] weights and [out] biases from 3 inputs to 1 output, a float attribute
  /// `omega0` (and optionally `omega0_first`), optional `input_offset` / `input_scale` [3]
  /// tensors, and values that match the module's own forward on probe points. Otherwise empty.
  std::optional<SirenWeights> as_siren() const;
  /// The module's bounds_min / bounds_max attributes, when it has both.
  std::optional<Aabb> stored_bounds() const;

  const std::string& origin() const { return origin_; }

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;
  std::string origin_;
};

/// Limits libtorch's intra-op threads and the BLAS's threads (process-wide settings).
void set_torch_threads(int threads);

}  // namespace c3to::siren
