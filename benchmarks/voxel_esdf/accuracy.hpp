#pragma once
// Error statistics of a set of voxels (estimate − truth), for the voxel accuracy benchmark.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace c3to::bench {

struct ErrorSummary {
  std::size_t count = 0;      ///< voxels in the set
  std::size_t unreached = 0;  ///< of which the ESDF found no surface (counted with their published value)
  double mae = 0, rmse = 0, bias = 0, p95 = 0, max = 0;  ///< metres
  double sum_sq = 0;          ///< sum of squared errors, m² (shares of the RMSE)
};

class ErrorSet {
 public:
  void add(double error, bool unreached) {
    errors_.push_back(error);
    if (unreached) ++unreached_;
  }
  std::size_t size() const { return errors_.size(); }

  ErrorSummary summary() const {
    ErrorSummary s;
    s.count = errors_.size();
    s.unreached = unreached_;
    if (errors_.empty()) return s;
    std::vector<double> abs_errors;
    abs_errors.reserve(errors_.size());
    double sum_abs = 0, sum = 0;
    for (double e : errors_) {
      sum_abs += std::abs(e);
      s.sum_sq += e * e;
      sum += e;
      abs_errors.push_back(std::abs(e));
    }
    const double n = static_cast<double>(errors_.size());
    s.mae = sum_abs / n;
    s.rmse = std::sqrt(s.sum_sq / n);
    s.bias = sum / n;
    const std::size_t k95 = static_cast<std::size_t>(0.95 * (abs_errors.size() - 1));
    std::nth_element(abs_errors.begin(), abs_errors.begin() + k95, abs_errors.end());
    s.p95 = abs_errors[k95];
    s.max = *std::max_element(abs_errors.begin(), abs_errors.end());
    return s;
  }

 private:
  std::vector<double> errors_;
  std::size_t unreached_ = 0;
};

}  // namespace c3to::bench
