#pragma once
// The NLopt algorithms the plugin offers, and what each can do.

#include <nlopt.hpp>

#include <string>
#include <vector>

namespace c3to_nlopt {

struct Algorithm {
  const char* name;        ///< NLopt's own name, e.g. "LD_SLSQP"; the `algorithm` parameter value
  nlopt::algorithm id;
  bool uses_gradient;      ///< LD_* methods; LN_* methods never ask for a gradient
  bool equality_constraints;  ///< accepts h(x) = 0 rows (add_equality_mconstraint)
  const char* description;
};

/// Every offered algorithm, in the order the schema lists them.
const std::vector<Algorithm>& algorithms();
/// The names of algorithms(), for the schema's choices.
std::vector<std::string> algorithm_names();
/// The algorithm named `name`; throws c3to::Error for an unknown name.
const Algorithm& find_algorithm(const std::string& name);
/// "LD_SLSQP (gradient-based) or LN_COBYLA (derivative-free)": what to use for constraints.
std::string constrained_alternatives();

}  // namespace c3to_nlopt
