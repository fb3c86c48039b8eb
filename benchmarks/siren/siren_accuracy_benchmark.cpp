// Accuracy of the online-trained 4 x 256 SIREN: simulated LiDAR scans of an analytic world
// (sphere tracing), the analytic field as the teacher, lock-step rounds; the mean absolute
// error against the exact distance at points within 2 m of a surface, after every round, over
// the cumulative training time. Run: build/bin/siren_accuracy_benchmark (a few minutes).

#include "siren_support.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <random>

namespace {

using siren_test::kBoundsMax;
using siren_test::kBoundsMin;
using siren_test::vec;

const c3to::World& world() {
  static const c3to::World w = c3to::parse_world(siren_test::kWorldYaml, "benchmark world");
  return w;
}

c3to::Points near_surface_points(int n) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> x(-4.5, 4.5), y(-4.5, 4.5), z(0.02, 3.0);
  c3to::Points p(3, n);
  for (int i = 0; i < n;) {
    const c3to::Vec3 q(x(rng), y(rng), z(rng));
    if (std::abs(world().distance(q)) < 2.0) p.col(i++) = q;
  }
  return p;
}

double mean_absolute_error(const c3to::DistanceField& field, const c3to::Points& points, double* near_mae) {
  c3to::FieldSamples s;
  field.evaluate(points, s, false);
  double sum = 0.0, near_sum = 0.0;
  int near = 0;
  for (int i = 0; i < points.cols(); ++i) {
    const double truth = world().distance(points.col(i));
    const double e = std::abs(s.distance[i] - truth);
    sum += e;
    if (std::abs(truth) < 0.5) {
      near_sum += e;
      ++near;
    }
  }
  *near_mae = near_sum / std::max(near, 1);
  return sum / static_cast<double>(points.cols());
}

void BM_OnlineAccuracy(benchmark::State& state) {
  const std::int64_t samples_per_round = state.range(0);
  const std::vector<c3to::Vec3> path = {{0.0, 0.0, 1.5},  {1.0, -2.5, 1.5}, {-1.0, 0.5, 1.8}, {0.5, 3.5, 1.4},
                                        {-3.5, 0.0, 1.5}, {3.5, -3.0, 2.0}, {-3.0, -4.0, 1.2}, {4.0, 4.0, 1.6},
                                        {0.0, -4.5, 2.2}, {-4.0, 4.0, 1.5}};
  const c3to::Points points = near_surface_points(4000);
  for (auto _ : state) {
    // Defaults (4 x 256, omega0 30, AdamW 4e-4 / 0.012, 50 epochs for 5 updates then 10, 5 L1 +
    // 2 eikonal) except the per-round sample counts, scaled so the run takes minutes on a CPU.
    auto field = siren_test::make_field(
        "siren_field", {{"bounds_min", vec(kBoundsMin)},
                        {"bounds_max", vec(kBoundsMax)},
                        {"rays", samples_per_round / 30},
                        {"points_per_ray", std::int64_t{10}},
                        {"surface_samples", samples_per_round / 6},
                        {"free_samples", samples_per_round / 2}});
    field->set_teacher(siren_test::make_field(
        "analytic_field", {{"world", std::string(siren_test::kWorldYaml)}, {"bounds_min", vec(kBoundsMin)},
                           {"bounds_max", vec(kBoundsMax)}}));
    double training_s = 0.0, mae = 0.0, near_mae = 0.0;
    std::printf("# samples/round %lld: round  training_s  mae_2m  mae_0.5m\n", static_cast<long long>(samples_per_round));
    int round = 0;
    for (const c3to::Vec3& origin : path) {
      c3to::Pose pose;
      pose.position = origin;
      const c3to::PointCloud cloud = siren_test::scan(world(), origin, 180, 16);
      const auto start = std::chrono::steady_clock::now();
      field->map_updater()->integrate(cloud, pose);
      field->map_updater()->wait_until_current();
      training_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      mae = mean_absolute_error(*field->snapshot(), points, &near_mae);
      std::printf("%d %.1f %.4f %.4f\n", ++round, training_s, mae, near_mae);
      std::fflush(stdout);
    }
    state.counters["mae_2m_m"] = mae;
    state.counters["mae_0.5m_m"] = near_mae;
    state.counters["training_s"] = training_s;
  }
}
BENCHMARK(BM_OnlineAccuracy)->Arg(4000)->ArgNames({"samples_per_round"})->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
