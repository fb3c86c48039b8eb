// Simulated sensing on ground truths: a VLP-16 revolution (16 x 1800 rays) into a mesh of
// about 100k triangles (target: <= 20 ms on one core), the same into the analytic world of the
// same shapes, and batched exact distances on the mesh.
//
//   build/bin/sim_benchmarks --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include "mesh_shapes.hpp"

#include <c3to/ground_truth.hpp>
#include <c3to/sensor_sim.hpp>

#include <benchmark/benchmark.h>

#include <random>

namespace {

using c3to::Vec3;

/// A 20 x 20 x 4 m hall (floor, ceiling, four walls) with ten spheres of 9800 triangles each:
/// 98,072 triangles. The same solids as an analytic world.
struct Hall {
  c3to::io::TriangleMesh mesh;
  c3to::World world;
  Hall() {
    const std::vector<c3to::Aabb> slabs{
        {Vec3(-10.2, -10.2, -0.2), Vec3(10.2, 10.2, 0.0)}, {Vec3(-10.2, -10.2, 4.0), Vec3(10.2, 10.2, 4.2)},
        {Vec3(-10.2, -10.2, 0.0), Vec3(-10.0, 10.2, 4.0)}, {Vec3(10.0, -10.2, 0.0), Vec3(10.2, 10.2, 4.0)},
        {Vec3(-10.0, -10.2, 0.0), Vec3(10.0, -10.0, 4.0)}, {Vec3(-10.0, 10.0, 0.0), Vec3(10.0, 10.2, 4.0)}};
    for (const auto& b : slabs) {
      c3to::test::append(mesh, c3to::test::box_mesh(b));
      world.add(c3to::test::box_primitive(b));
    }
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> xy(-8.0, 8.0), r(0.4, 1.2);
    for (int i = 0; i < 10; ++i) {
      const Vec3 c(xy(rng), xy(rng), 2.0);
      const double radius = r(rng);
      c3to::test::append(mesh, c3to::test::sphere_mesh(c, radius, 50, 100));
      c3to::Primitive s;
      s.type = c3to::Primitive::Type::kSphere;
      s.centre = c;
      s.radius = radius;
      world.add(s);
    }
  }
};

const Hall& hall() {
  static const Hall h;
  return h;
}

c3to::Pose centre_pose() {
  c3to::Pose p;
  p.position = Vec3(0.3, -0.2, 1.5);
  return p;
}

void BM_Vlp16ScanOfAMesh(benchmark::State& state) {
  const c3to::MeshGroundTruth truth(hall().mesh, "hall");
  c3to::Lidar lidar{c3to::LidarOptions{}};
  std::size_t points = 0;
  for (auto _ : state) {
    const c3to::SensorScan scan = lidar.capture(truth, centre_pose());
    points = scan.cloud.size();
    benchmark::DoNotOptimize(scan.cloud.points.data());
  }
  state.counters["triangles"] = static_cast<double>(truth.triangle_count());
  state.counters["rays"] = static_cast<double>(lidar.ray_directions().size());
  state.counters["hits"] = static_cast<double>(points);
}
BENCHMARK(BM_Vlp16ScanOfAMesh)->Unit(benchmark::kMillisecond);

void BM_Vlp16ScanOfTheAnalyticWorld(benchmark::State& state) {
  const c3to::AnalyticGroundTruth truth(hall().world);
  c3to::Lidar lidar{c3to::LidarOptions{}};
  for (auto _ : state) {
    const c3to::SensorScan scan = lidar.capture(truth, centre_pose());
    benchmark::DoNotOptimize(scan.cloud.points.data());
  }
}
BENCHMARK(BM_Vlp16ScanOfTheAnalyticWorld)->Unit(benchmark::kMillisecond);

void BM_MeshBuild(benchmark::State& state) {
  for (auto _ : state) {
    const c3to::MeshGroundTruth truth(hall().mesh, "hall");
    benchmark::DoNotOptimize(truth.triangle_count());
  }
}
BENCHMARK(BM_MeshBuild)->Unit(benchmark::kMillisecond);

void BM_MeshSignedDistance1000Points(benchmark::State& state) {
  const c3to::MeshGroundTruth truth(hall().mesh, "hall");
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> xy(-9.5, 9.5), z(0.2, 3.8);
  c3to::Points p(3, 1000);
  for (int i = 0; i < p.cols(); ++i) p.col(i) = Vec3(xy(rng), xy(rng), z(rng));
  Eigen::VectorXd d;
  for (auto _ : state) {
    truth.distance(p, d);
    benchmark::DoNotOptimize(d.data());
  }
}
BENCHMARK(BM_MeshSignedDistance1000Points)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
