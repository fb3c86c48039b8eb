#pragma once
// The nlopt solver plugin of this build tree, loaded once per process (tests and benchmarks).

#include <c3to/plugin_registry.hpp>

namespace c3to_test {

inline c3to::PluginRegistry& nlopt_registry() {
  // Never destroyed: plugins are never unloaded and solvers may outlive static destruction order.
  static c3to::PluginRegistry* instance = [] {
    auto* registry = new c3to::PluginRegistry;
    registry->load_file(C3TO_BUILD_DIR "/lib/c3to/plugins/c3to_nlopt_solver.so");
    return registry;
  }();
  return *instance;
}

}  // namespace c3to_test
