// Costs of the OctoMap and mesh fields: geb079 load + EDT build, incremental EDT update after a
// scan, the rolling EDT box's move (rebuild around a new window) and its no-move check, and query cost per point (batched, with gradients) for octomap_field and mesh_field.
//
//   build/bin/field_benchmarks --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include "plugin_fixture.hpp"

#include <c3to/distance_field.hpp>
#include <c3to/io.hpp>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <fstream>
#include <random>

namespace c3to {
namespace {

const std::string kGeb079 = "/usr/share/doc/liboctomap-dev/examples/data/geb079.bt";
const std::string kScan = "/usr/share/doc/liboctomap-dev/examples/data/scan.dat.bz2";

std::shared_ptr<FieldSource> geb079(const std::string& unknown) {
  return test::make_field("octomap_field", "octomap_field",
                          {{"map_file", kGeb079}, {"max_distance", 2.0}, {"unknown_space", unknown}});
}

void BM_Geb079LoadAndEdt(benchmark::State& state) {
  const std::string unknown = state.range(0) ? "occupied" : "free";
  for (auto _ : state) benchmark::DoNotOptimize(geb079(unknown));
  state.SetLabel("unknown_space " + unknown);
}
BENCHMARK(BM_Geb079LoadAndEdt)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_Geb079IncrementalUpdate(benchmark::State& state) {
  // One scan of geb079's corridor (88k points) integrated into the loaded map, then the EDT's
  // incremental update and the snapshot copy; the scan is cut at 10 m.
  const PointCloud scan = io::read_point_cloud(kScan);
  auto field = test::make_field("octomap_field", "octomap_field", {{"map_file", kGeb079}, {"max_range", 10.0},
                                                                   {"unknown_space", std::string("free")}});
  for (auto _ : state) {
    const IntegrationReport r = field->map_updater()->integrate(scan, Pose{});
    benchmark::DoNotOptimize(r);
  }
  state.SetLabel(field->snapshot()->describe().substr(field->snapshot()->describe().rfind("last update")));
}
BENCHMARK(BM_Geb079IncrementalUpdate)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Geb079RollingBoxMove(benchmark::State& state) {
  // octomap_field's rolling EDT box on geb079 (0.08 m) serving a 6 x 6 x 3.2 m window with a
  // 1 m margin: each iteration moves the window 4 m along the corridor, past the box, so the box
  // is rebuilt (EDT, inside distances, snapshot). range(0) = 1: occupied unknown space.
  const std::string unknown = state.range(0) ? "occupied" : "free";
  auto field = test::make_field("octomap_field", "octomap_field", {{"map_file", kGeb079}, {"max_distance", 2.0},
                                                                   {"unknown_space", unknown}, {"rolling_margin", 1.0}});
  const Vec3 window(6.0, 6.0, 3.2);
  int k = 0;
  for (auto _ : state) {
    field->set_region_of_interest(Aabb::from_centre(Vec3(k % 2 ? 4.0 : 0.0, -0.1, 1.2), window));
    ++k;
  }
  state.SetLabel("unknown_space " + unknown + "; " + std::to_string(field->memory_bytes() / (1024 * 1024)) + " MiB");
}
BENCHMARK(BM_Geb079RollingBoxMove)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(6);

void BM_Geb079RollingBoxInside(benchmark::State& state) {
  // A region of interest inside the served box: the check alone, nothing rebuilt.
  auto field = test::make_field("octomap_field", "octomap_field", {{"map_file", kGeb079}, {"max_distance", 2.0},
                                                                   {"unknown_space", std::string("free")}, {"rolling_margin", 1.0}});
  const Vec3 window(6.0, 6.0, 3.2);
  field->set_region_of_interest(Aabb::from_centre(Vec3(0.0, -0.1, 1.2), window));
  int k = 0;
  for (auto _ : state) field->set_region_of_interest(Aabb::from_centre(Vec3(0.1 * (k++ % 5), -0.1, 1.2), window));
}
BENCHMARK(BM_Geb079RollingBoxInside)->Unit(benchmark::kMicrosecond);

Points random_points(int n, const Aabb& box) {
  std::mt19937 rng(5);
  Points p(3, n);
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) p(a, i) = std::uniform_real_distribution<double>(box.min[a], box.max[a])(rng);
  return p;
}

void query_benchmark(benchmark::State& state, const DistanceField& field) {
  const Points p = random_points(static_cast<int>(state.range(0)), field.bounds());
  FieldSamples s;
  for (auto _ : state) {
    field.evaluate(p, s, true);
    benchmark::DoNotOptimize(s.distance.data());
  }
  state.SetItemsProcessed(state.iterations() * p.cols());  // items/s = points per second
}

void BM_OctomapQuery(benchmark::State& state) {
  static const auto field = geb079("free");
  query_benchmark(state, *field->snapshot());
}
BENCHMARK(BM_OctomapQuery)->Arg(1000)->Arg(100000);

/// A closed sphere of radius 5 m: an octahedron subdivided `levels` times (8 * 4^levels triangles).
std::string sphere_obj(int levels) {
  std::vector<Vec3> v = {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1)};
  std::vector<Eigen::Vector3i> f = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    const auto midpoint = [&](int a, int b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      const auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      return mid[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<Eigen::Vector3i> next;
    for (const auto& t : f) {
      const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      next.insert(next.end(), {{t[0], ab, ca}, {ab, t[1], bc}, {ca, bc, t[2]}, {ab, bc, ca}});
    }
    f = next;
  }
  std::string s;
  char line[96];
  for (const Vec3& p : v) {
    std::snprintf(line, sizeof(line), "v %.9g %.9g %.9g\n", 5 * p.x(), 5 * p.y(), 5 * p.z());
    s += line;
  }
  for (const auto& t : f) {
    std::snprintf(line, sizeof(line), "f %d %d %d\n", t[0] + 1, t[1] + 1, t[2] + 1);
    s += line;
  }
  return s;
}

void BM_MeshQuery(benchmark::State& state) {
  const int levels = static_cast<int>(state.range(1));
  const std::string path =
      (std::filesystem::temp_directory_path() / ("c3to_bench_sphere_" + std::to_string(levels) + ".obj")).string();
  { std::ofstream(path) << sphere_obj(levels); }
  auto field = test::make_field("mesh_field", "mesh_field", {{"mesh_file", path}});
  std::filesystem::remove(path);
  state.SetLabel(field->snapshot()->describe().substr(field->snapshot()->describe().find(", ") + 2, 40));
  query_benchmark(state, *field->snapshot());
}
BENCHMARK(BM_MeshQuery)->Args({100000, 4})->Args({100000, 7});

}  // namespace
}  // namespace c3to

BENCHMARK_MAIN();
