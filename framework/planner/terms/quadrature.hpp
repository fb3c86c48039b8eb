#pragma once
// Gauss-Legendre quadrature on [0, 1], for the integral terms (arc length, jerk).

#include <vector>

namespace c3to::terms {

struct Quadrature {
  std::vector<double> nodes;    ///< in (0, 1), increasing
  std::vector<double> weights;  ///< sum to 1
};

/// The n-point rule (exact for polynomials of degree <= 2n - 1). n >= 1.
Quadrature gauss_legendre(int n);

}  // namespace c3to::terms
