#pragma once
// The options of the ceres solver class, each bound once to its parameter in ceres_options():
// the schema, the copy from parameters and the range check come from that table. They are
// copied into ceres::Solver::Options at construction.

#include <c3to/option_table.hpp>

#include <ceres/types.h>

#include <cstdint>

namespace c3to_ceres {

struct CeresOptions {
  ceres::MinimizerType minimizer = ceres::TRUST_REGION;
  ceres::TrustRegionStrategyType trust_region_strategy = ceres::LEVENBERG_MARQUARDT;  ///< trust_region only
  ceres::LinearSolverType linear_solver = ceres::DENSE_QR;  ///< of the trust-region step
  ceres::LineSearchDirectionType line_search_direction = ceres::LBFGS;  ///< line_search only
  /// Minimizer iterations, in [1, 1e6] (the paper: 50 per stage); 0 would leave every stage at
  /// its start point and still report success.
  std::int64_t max_iterations = 50;
  /// Stop when |cost change| / cost falls below this, in [0, 1]; above 1 every solve stops at once.
  double function_tolerance = 1e-6;
  double gradient_tolerance = 1e-10;   ///< max-norm of the projected gradient, in [0, 1e12]
  double parameter_tolerance = 1e-8;   ///< |step| / (|x| + tolerance), in [0, 1]
  double max_time_s = 0.0;             ///< seconds, wall-time limit of one solve, at most a day; 0: none
  std::int64_t num_threads = 1;        ///< evaluation threads, in [1, 256]
};

inline const c3to::OptionTable<CeresOptions>& ceres_options() {
  using O = CeresOptions;
  static const c3to::OptionTable<O> table = [] {
    c3to::OptionTable<O> t;
    t.choice("minimizer", &O::minimizer, {{"trust_region", ceres::TRUST_REGION}, {"line_search", ceres::LINE_SEARCH}},
             "trust_region or line_search");
    t.choice("trust_region_strategy", &O::trust_region_strategy,
             {{"levenberg_marquardt", ceres::LEVENBERG_MARQUARDT}, {"dogleg", ceres::DOGLEG}},
             "levenberg_marquardt or dogleg (trust_region only)");
    t.choice("linear_solver", &O::linear_solver,
             {{"dense_qr", ceres::DENSE_QR},
              {"dense_normal_cholesky", ceres::DENSE_NORMAL_CHOLESKY},
              {"sparse_normal_cholesky", ceres::SPARSE_NORMAL_CHOLESKY},
              {"cgnr", ceres::CGNR},
              {"dense_schur", ceres::DENSE_SCHUR},
              {"iterative_schur", ceres::ITERATIVE_SCHUR}},
             "linear solver of the trust-region step");
    t.choice("line_search_direction", &O::line_search_direction,
             {{"lbfgs", ceres::LBFGS},
              {"bfgs", ceres::BFGS},
              {"nonlinear_conjugate_gradient", ceres::NONLINEAR_CONJUGATE_GRADIENT},
              {"steepest_descent", ceres::STEEPEST_DESCENT}},
             "search direction of the line_search minimizer");
    // A gradient tolerance or time limit beyond these bounds is a typo, not a setting.
    t.add("max_iterations", &O::max_iterations, "", "maximum minimizer iterations (the paper: 50 per stage)")
        .range(1, 1000000);
    t.add("function_tolerance", &O::function_tolerance, "", "stop when |cost change| / cost falls below this")
        .range(0.0, 1.0);
    t.add("gradient_tolerance", &O::gradient_tolerance, "",
          "stop when the max-norm of the projected gradient falls below this")
        .range(0.0, 1e12);
    t.add("parameter_tolerance", &O::parameter_tolerance, "", "stop when |step| / (|x| + tolerance) falls below this")
        .range(0.0, 1.0);
    t.add("max_time_s", &O::max_time_s, "s", "wall-time limit of one solve (at most a day); 0: none").range(0.0, 86400.0);
    t.add("num_threads", &O::num_threads, "", "threads Ceres uses to evaluate the blocks and Jacobians").range(1, 256);
    return t;
  }();
  return table;
}

}  // namespace c3to_ceres
