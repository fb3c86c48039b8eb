#pragma once
// NLopt result codes in c3to's words (SolveSummary::termination, ::converged, ::message).

#include <nlopt.hpp>

#include <string>

namespace c3to_nlopt {

struct Termination {
  std::string reason;    ///< e.g. "function_tolerance", "max_iterations", "roundoff_limited"
  bool converged;        ///< a tolerance was met, not a limit or a failure
  std::string message;   ///< one sentence
};

/// `max_evaluations` and `max_time_s` fill in the limit messages.
Termination describe(nlopt::result code, int max_evaluations, double max_time_s);

}  // namespace c3to_nlopt
