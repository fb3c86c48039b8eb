#pragma once
// The classes compiled into the framework itself: the built-in cost terms.
//
//   waypoint_fit            f01: p(tau_i) - w_i for every in-window waypoint (3 residuals each)
//   coefficient_smoothness  f02/f13: the regularised parameters c (Trajectory::regularised_parameters);
//                           norm: l2 (default) squares them, norm: l1 is the paper's sum of |c|,
//                           smoothed as sqrt(c^2 + eps^2) - eps (l1_epsilon eps, default 1e-3 m;
//                           residual c / sqrt(sqrt(c^2 + eps^2) + eps), smooth through c = 0)
//   path_length             f11: squared chords over `samples` subdivisions, or the true arc length
//   esdf_barrier            f12: w/(n-1) sum_j exp(-alpha (o_j - sigma)) over tau_j = j/n, j = 1..n-1
//   goal                    f14: p(1) - goal
//   dynamic_limits          beyond the paper: velocity and acceleration hinges for a time scale
//   jerk_smoothness         beyond the paper: the integral of |p'''(tau)|^2 over [0, 1]
//   rest_at_goal            beyond the paper: p'(1) / T and p''(1) / T^2 when the local goal is the
//                           path's last waypoint (PlanningContext::goal_is_final), so that a flight's
//                           last plans arrive at rest instead of circling the goal; nothing otherwise
//
// Each term's parameters are documented in its schema (`c3to plugins` prints them).

#include "c3to/plugin_registry.hpp"

#include <string>
#include <vector>

namespace c3to {

/// Registers the built-in classes into `registry`. Idempotent: a registry that already holds
/// them is left unchanged. load_pipeline and parse_pipeline call it, so that pipelines can name
/// the built-in terms without any plugin.
void register_builtin_classes(PluginRegistry& registry);

/// How every c3to program fills its registry: indexes the plugins of
/// PluginRegistry::search_path(extra_directories) (each plugin is loaded when one of its classes
/// is first asked for, so a pipeline loads only what it names and a broken unrelated plugin is a
/// warning) and registers the built-in classes.
void open_plugins(PluginRegistry& registry, const std::vector<std::string>& extra_directories = {});

/// A process-wide registry with the plugins of the default search path (see
/// PluginRegistry::search_path) and the built-in classes, loaded on first use (thread-safe).
/// For tools, tests and benchmarks; a program that needs its own plugin paths makes its own
/// PluginRegistry. Throws c3to::Error, on first use, for a bad plugin on the path.
PluginRegistry& default_registry();

}  // namespace c3to
