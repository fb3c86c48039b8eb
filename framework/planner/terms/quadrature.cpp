#include "quadrature.hpp"

#include <cmath>

namespace c3to::terms {

Quadrature gauss_legendre(int n) {
  // Newton's method on the Legendre polynomial P_n from Chebyshev starting points, on [-1, 1],
  // then mapped to [0, 1]. Converges in a few steps for any n a cost term needs.
  Quadrature q;
  q.nodes.resize(n);
  q.weights.resize(n);
  for (int i = 0; i < n; ++i) {
    double x = std::cos(M_PI * (i + 0.75) / (n + 0.5));
    double derivative = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      derivative = n * (x * p1 - p0) / (x * x - 1.0);
      const double step = p1 / derivative;
      x -= step;
      if (std::abs(step) < 1e-15) break;
    }
    // Node i from the top of [-1, 1]: store increasing in [0, 1].
    q.nodes[n - 1 - i] = 0.5 * (x + 1.0);
    q.weights[n - 1 - i] = 1.0 / ((1.0 - x * x) * derivative * derivative);  // 2/(..) on [-1,1], halved
  }
  return q;
}

}  // namespace c3to::terms
