// The registry of bench modes. A mode is one way of executing a run (see c3to::BenchMode).

#include "bench/modes.hpp"

namespace c3to {

std::map<std::string, BenchModeFactory>& bench_modes() {
  static std::map<std::string, BenchModeFactory> modes = {
      {"plan", make_plan_mode},
      {"fly", make_fly_mode},
  };
  return modes;
}

}  // namespace c3to
