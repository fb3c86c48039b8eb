// How the grid planners' cost grows with the window they plan in: A* and Lazy Theta* as local
// planners on a cubic window of 6, 12 and 24 m (0.2 m cells) in a forest of poles, start and goal
// on opposite faces of the window. Each iteration samples the window's grid from the field and
// searches it, as a local planner does every replanning period; the counters split the time.
//
//   build/bin/global_planner_benchmarks --benchmark_repetitions=3 --benchmark_report_aggregates_only=true

#include "plugin_fixture.hpp"

#include <c3to/global_planner.hpp>
#include <c3to/ground_truth.hpp>

#include <benchmark/benchmark.h>

#include <random>

namespace {

using c3to::Vec3;

/// Poles 0.2 - 0.5 m in radius, one per 16 m^2 on average, over 40 x 40 m, with a floor.
c3to::FieldPtr forest() {
  static const c3to::FieldPtr field = [] {
    c3to::World world;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> xy(-20.0, 20.0), r(0.2, 0.5);
    for (int i = 0; i < 100; ++i) {
      c3to::Primitive pole;
      pole.type = c3to::Primitive::Type::kCylinder;
      pole.centre = Vec3(xy(rng), xy(rng), 10.0);
      if (pole.centre.head<2>().norm() < 1.5) continue;  // keep the window's centre free
      pole.radius = r(rng);
      pole.height = 20.0;
      world.add(pole);
    }
    c3to::Primitive floor;
    floor.type = c3to::Primitive::Type::kPlane;
    floor.centre = Vec3(0, 0, -12.0);
    floor.normal = Vec3::UnitZ();
    world.add(floor);
    return c3to::make_ground_truth_field(std::make_shared<c3to::AnalyticGroundTruth>(world),
                                         c3to::Aabb{Vec3(-20, -20, -12), Vec3(20, 20, 12)});
  }();
  return field;
}

void plan_in_window(benchmark::State& state, const char* planner_name) {
  const double window = static_cast<double>(state.range(0));
  c3to::PluginRegistry& registry = c3to::test::registry_with("global_planners");
  const auto planner = registry.create<c3to::GlobalPlanner>(planner_name, c3to::test::make_params(registry, planner_name, {}));
  const c3to::FieldPtr field = forest();
  c3to::GlobalPlanRequest request;
  request.field = field.get();
  request.bounds = c3to::Aabb::from_centre(Vec3::Zero(), Vec3::Constant(window));
  request.start = Vec3(-0.45 * window, 0.1, 0.0);
  request.goal = Vec3(0.45 * window, -0.1, 0.0);
  c3to::GlobalPlanResult r;
  double grid_ms = 0, search_ms = 0;
  for (auto _ : state) {
    r = planner->plan(request);
    grid_ms += r.grid_ms;
    search_ms += r.search_ms;
  }
  if (r.status != c3to::GlobalPlanStatus::kFound) state.SkipWithError(r.message.c_str());
  const double n = static_cast<double>(state.iterations());
  state.counters["cells"] = static_cast<double>(r.grid_cells);
  state.counters["expansions"] = static_cast<double>(r.expansions);
  state.counters["grid_ms"] = grid_ms / n;
  state.counters["search_ms"] = search_ms / n;
  state.counters["length_m"] = r.length_m;
}

void BM_AStarWindow(benchmark::State& state) { plan_in_window(state, "astar"); }
void BM_LazyThetaStarWindow(benchmark::State& state) { plan_in_window(state, "lazy_theta_star"); }
BENCHMARK(BM_AStarWindow)->Arg(6)->Arg(12)->Arg(24)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_LazyThetaStarWindow)->Arg(6)->Arg(12)->Arg(24)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
