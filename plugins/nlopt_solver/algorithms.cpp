#include "algorithms.hpp"

#include <c3to/error.hpp>

namespace c3to_nlopt {

const std::vector<Algorithm>& algorithms() {
  static const std::vector<Algorithm> table = {
      {"LD_LBFGS", nlopt::LD_LBFGS, true, false, "limited-memory BFGS quasi-Newton, unconstrained"},
      {"LD_MMA", nlopt::LD_MMA, true, false, "method of moving asymptotes (Svanberg), inequality constraints only"},
      {"LD_CCSAQ", nlopt::LD_CCSAQ, true, false, "conservative convex separable quadratic approximations"},
      {"LD_SLSQP", nlopt::LD_SLSQP, true, true, "sequential least-squares quadratic programming, equality constraints"},
      {"LD_TNEWTON_PRECOND_RESTART", nlopt::LD_TNEWTON_PRECOND_RESTART, true, false,
       "preconditioned truncated Newton with restarts, unconstrained"},
      {"LN_COBYLA", nlopt::LN_COBYLA, false, true, "derivative-free linear approximations, equality constraints"},
      {"LN_BOBYQA", nlopt::LN_BOBYQA, false, false, "derivative-free quadratic model (Powell), unconstrained"},
      {"LN_NELDERMEAD", nlopt::LN_NELDERMEAD, false, false, "derivative-free Nelder-Mead simplex, unconstrained"},
      {"LN_SBPLX", nlopt::LN_SBPLX, false, false, "derivative-free subspace simplex (Rowan), unconstrained"},
  };
  return table;
}

std::vector<std::string> algorithm_names() {
  std::vector<std::string> names;
  for (const Algorithm& a : algorithms()) names.emplace_back(a.name);
  return names;
}

const Algorithm& find_algorithm(const std::string& name) {
  for (const Algorithm& a : algorithms()) {
    if (name == a.name) return a;
  }
  throw c3to::Error("nlopt: unknown algorithm '" + name + "'");
}

std::string constrained_alternatives() {
  std::string gradient, free;
  for (const Algorithm& a : algorithms()) {
    if (!a.equality_constraints) continue;
    std::string& list = a.uses_gradient ? gradient : free;
    list += (list.empty() ? "" : ", ") + std::string(a.name);
  }
  return gradient + " (gradient-based) or " + free + " (derivative-free)";
}

}  // namespace c3to_nlopt
