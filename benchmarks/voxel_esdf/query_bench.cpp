// Google Benchmark: batched trilinear queries (distance + gradient) and snapshot publishing on a
// 10 cm map of the simulation_eval world built from 10 views.

#include "simulation_world.hpp"
#include "voxel_esdf_map.hpp"

#include <c3to/sensor_sim.hpp>

#include <benchmark/benchmark.h>

#include <random>

namespace {

using namespace c3to;

voxel::VoxelEsdfMap& map() {
  static voxel::VoxelEsdfMap* m = [] {
    const World world = bench::simulation_world();
    voxel::Config c;
    c.voxel_size = 0.1;
    const Aabb bounds = bench::simulation_bounds();
    c.bounds_min = bounds.min;
    c.bounds_max = bounds.max;
    auto* result = new voxel::VoxelEsdfMap(c);
    DepthCamera camera(DepthCameraOptions{});
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> uxy(-3.5, 3.5), uz(0.5, 3.5);
    std::normal_distribution<double> g;
    for (int k = 0; k < 10; ++k) {
      Pose pose;
      do {
        pose.position = Vec3(uxy(rng), uxy(rng), uz(rng));
      } while (world.distance(pose.position) < 0.5);
      pose.orientation = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized();
      const SensorScan s = camera.capture(world, pose);
      result->integrate(s.cloud, s.sensor);
    }
    return result;
  }();
  return *m;
}

// Points along a short path, as a planner's cost evaluation queries them.
Points path_points(int n) {
  Points p(3, n);
  for (int i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / std::max(1, n - 1);
    p.col(i) = Vec3(-3 + 6 * t, 2.5 * std::sin(3 * t), 1.0 + t);
  }
  return p;
}

void BM_EvaluateWithGradients(benchmark::State& state) {
  const auto snap = map().snapshot();
  const Points pts = path_points(static_cast<int>(state.range(0)));
  FieldSamples out;
  for (auto _ : state) {
    snap->evaluate(pts, out, true);
    benchmark::DoNotOptimize(out.distance.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_EvaluateWithGradients)->Arg(1)->Arg(100)->Arg(10000);

void BM_PublishSnapshot(benchmark::State& state) {
  voxel::VoxelEsdfMap& m = map();
  for (auto _ : state) m.publish();
}
BENCHMARK(BM_PublishSnapshot)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
