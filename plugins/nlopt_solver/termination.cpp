#include "termination.hpp"

namespace c3to_nlopt {

Termination describe(nlopt::result code, int max_evaluations, double max_time_s) {
  switch (code) {
    case nlopt::SUCCESS: return {"success", true, "NLopt reported success"};
    case nlopt::STOPVAL_REACHED: return {"stop_value", true, "the cost reached the stop value"};
    case nlopt::FTOL_REACHED:
      return {"function_tolerance", true, "the relative cost change fell below ftol_rel"};
    case nlopt::XTOL_REACHED:
      return {"parameter_tolerance", true, "the relative parameter change fell below xtol_rel"};
    case nlopt::MAXEVAL_REACHED:
      return {"max_iterations", false,
              "reached max_iterations = " + std::to_string(max_evaluations) + " objective evaluations"};
    case nlopt::MAXTIME_REACHED:
      return {"max_time", false, "reached max_time_s = " + std::to_string(max_time_s) + " s"};
    case nlopt::ROUNDOFF_LIMITED:
      return {"roundoff_limited", false,
              "roundoff errors limited progress (the result is often still useful)"};
    case nlopt::FORCED_STOP: return {"forced_stop", false, "the run was stopped"};
    case nlopt::INVALID_ARGS: return {"invalid_arguments", false, "NLopt rejected its arguments"};
    case nlopt::OUT_OF_MEMORY: return {"out_of_memory", false, "NLopt ran out of memory"};
    case nlopt::FAILURE:
    default: return {"failure", false, "NLopt reported a generic failure"};
  }
}

}  // namespace c3to_nlopt
