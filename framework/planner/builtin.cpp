#include "c3to/builtin.hpp"

#include "terms/terms.hpp"

namespace c3to {

void register_builtin_classes(PluginRegistry& registry) {
  using namespace terms;
  static const ClassInfo classes[] = {
      make_class<CostTerm, WaypointFit>("waypoint_fit", "f01: pass the in-window waypoints at their chord-length taus"),
      make_class<CostTerm, CoefficientSmoothness>(
          "coefficient_smoothness", "f02/f13: penalise the coefficients of order >= 2 (the regularised parameters)"),
      make_class<CostTerm, PathLength>("path_length", "f11: squared chords over n_len subdivisions, or the true arc length"),
      make_class<CostTerm, EsdfBarrier>("esdf_barrier",
                                        "f12: w/(n-1) sum exp(-alpha (o_j - sigma)) at tau_j = j/n, j = 1..n-1"),
      make_class<CostTerm, GoalTerm>("goal", "f14: end the trajectory at the local goal"),
      make_class<CostTerm, DynamicLimits>("dynamic_limits",
                                          "velocity and acceleration hinge limits for the time scale t = tau * T"),
      make_class<CostTerm, RestAtGoal>("rest_at_goal",
                                       "arrive at the path's last waypoint at rest (end velocity and acceleration)"),
      make_class<CostTerm, JerkSmoothness>("jerk_smoothness", "integral of |p'''(tau)|^2 over [0, 1] (exact quadrature)"),
  };
  if (registry.find(classes[0].name) != nullptr) return;
  registry.add_builtin(classes, sizeof(classes) / sizeof(classes[0]));
}

void open_plugins(PluginRegistry& registry, const std::vector<std::string>& extra_directories) {
  registry.index_search_path(extra_directories);
  register_builtin_classes(registry);
}

PluginRegistry& default_registry() {
  // Never destroyed: plugin objects may outlive any scope, and plugins are never unloaded.
  static PluginRegistry* registry = [] {
    auto* r = new PluginRegistry;
    open_plugins(*r);
    return r;
  }();
  return *registry;
}

}  // namespace c3to
