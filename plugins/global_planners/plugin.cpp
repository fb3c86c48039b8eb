// global_planners: grid A* and Lazy Theta* on a grid sampled from a distance field
// (docs/global_planners.md).

#include "planners.hpp"

#include <c3to/global_planner.hpp>
#include <c3to/plugin.hpp>

C3TO_PLUGIN("global_planners",
            c3to::make_class<c3to::GlobalPlanner, c3to::global_planners::AStar>(
                "astar", "Grid A* (26-connected, clearance-cost-aware) on a grid sampled from the field"),
            c3to::make_class<c3to::GlobalPlanner, c3to::global_planners::LazyThetaStar>(
                "lazy_theta_star", "Lazy Theta* (any-angle, clearance-cost-aware) on a grid sampled from the field"))
