#pragma once
// The options of the nlopt solver class, each bound once to its parameter in nlopt_options():
// the schema, the copy from parameters and the range check come from that table.

#include "algorithms.hpp"

#include <c3to/option_table.hpp>

#include <cstdint>
#include <string>

namespace c3to_nlopt {

struct NloptOptions {
  std::string algorithm = "LD_LBFGS";  ///< one of algorithm_names()
  std::int64_t max_iterations = 50;    ///< NLopt maxeval: objective evaluations, in [1, 1e7]
  double ftol_rel = 1e-8;              ///< relative cost change that stops, in [0, 1]; 0 disables
  double xtol_rel = 1e-8;              ///< relative parameter change that stops, in [0, 1]; 0 disables
  double xtol_abs = 1e-12;             ///< absolute parameter change that stops, in [1e-15, 1]
  double max_time_s = 0.0;             ///< seconds per solve, at most a day; 0: no limit
  double constraint_tolerance = 1e-8;  ///< allowed |h_i(x)| of each equality row, in [0, 1]
  std::int64_t vector_storage = 0;     ///< gradients kept by LD_LBFGS and LD_TNEWTON_*, in [0, 1000]; 0: NLopt chooses
  double initial_step = 0.0;           ///< first step of LN_* methods, in [0, 1e6]; 0: NLopt chooses
};

inline const c3to::OptionTable<NloptOptions>& nlopt_options() {
  using O = NloptOptions;
  static const c3to::OptionTable<O> table = [] {
    c3to::OptionTable<O> t;
    t.add("algorithm", &O::algorithm, "",
          "NLopt algorithm; LD_* use the analytic gradient, LN_* are derivative-free; only LD_SLSQP and "
          "LN_COBYLA accept constraint terms")
        .one_of(algorithm_names());
    t.add("max_iterations", &O::max_iterations, "",
          "NLopt maxeval: counts objective evaluations (one batched field query each), not iterations")
        .range(1, 10000000);
    t.add("ftol_rel", &O::ftol_rel, "", "stop when a step changes the cost by less than this fraction of it; 0 disables")
        .range(0.0, 1.0);
    t.add("xtol_rel", &O::xtol_rel, "", "stop when a step changes every parameter by less than this fraction; 0 disables")
        .range(0.0, 1.0);
    t.add("xtol_abs", &O::xtol_abs, "",
          "stop when a step changes every parameter by less than this; > 0, as LN_COBYLA never ends without it")
        .range(1e-15, 1.0);
    t.add("max_time_s", &O::max_time_s, "s", "wall-clock limit per solve; 0 means no limit").range(0.0, 86400.0);
    t.add("constraint_tolerance", &O::constraint_tolerance, "",
          "allowed |h_i(x)| of each equality constraint row; also the feasibility test of `converged`")
        .range(0.0, 1.0);
    t.add("vector_storage", &O::vector_storage, "",
          "gradients kept by LD_LBFGS and LD_TNEWTON_*; 0 lets NLopt choose (for 15 parameters: max_iterations)")
        .range(0, 1000);
    t.add("initial_step", &O::initial_step, "",
          "first step on every parameter for LN_* methods; 0 lets NLopt choose (|x_i|, or 1 where x_i = 0)")
        .range(0.0, 1e6);
    return t;
  }();
  return table;
}

}  // namespace c3to_nlopt
