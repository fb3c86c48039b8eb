// Accuracy of the online-trained 4 x 256 SIREN over training time, lock-step rounds (one scan,
// one training round), the mean absolute error against the exact distance after every round:
//   BM_OnlineAccuracy             sphere-traced scans of the test world, the analytic field as
//                                 the teacher; points within 2 m of a surface;
//   BM_OnlineAccuracyVoxelTeacher the voxel ESDF benchmark world (Voxblox simulation_eval, see
//                                 benchmarks/voxel_esdf) scanned by a simulated 64-ring LiDAR,
//                                 voxel_esdf_field (5 cm) as the teacher (the paper's and
//                                 HIO-SDF's design); free-space points within 2 m of a surface
//                                 that the teacher observed.
// Run: build/bin/siren_accuracy_benchmark (a few minutes per benchmark).

#include "simulation_world.hpp"
#include "siren_support.hpp"

#include <c3to/sensor_sim.hpp>

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <random>

namespace {

using siren_test::kBoundsMax;
using siren_test::kBoundsMin;
using siren_test::vec;

struct Scan {
  c3to::PointCloud cloud;
  c3to::Pose pose;
};

// Evaluation points and their exact distances.
struct Probe {
  c3to::Points points;
  std::vector<double> truth;
};

// Mean absolute error over the probe, and over its points within 0.5 m of a surface.
double mean_absolute_error(const c3to::DistanceField& field, const Probe& probe, double* near_mae) {
  c3to::FieldSamples s;
  field.evaluate(probe.points, s, false);
  double sum = 0.0, near_sum = 0.0;
  int near = 0;
  for (int i = 0; i < probe.points.cols(); ++i) {
    const double e = std::abs(s.distance[i] - probe.truth[i]);
    sum += e;
    if (std::abs(probe.truth[i]) < 0.5) {
      near_sum += e;
      ++near;
    }
  }
  *near_mae = near_sum / std::max(near, 1);
  return sum / static_cast<double>(probe.points.cols());
}

// Per-round sample counts scaled from the defaults (36000) to ~`samples` per step, so that a run
// takes minutes on a CPU; everything else at the defaults (4 x 256, omega0 30, AdamW 1e-4 / 0.012,
// 50 epochs for 5 updates then 10, 5 L1 + 2 eikonal).
std::map<std::string, c3to::ParamValue> siren_params(const c3to::Aabb& box, std::int64_t samples) {
  return {{"bounds_min", vec(box.min)},           {"bounds_max", vec(box.max)},
          {"rays", samples / 30},                 {"points_per_ray", std::int64_t{10}},
          {"surface_samples", samples / 6},       {"free_samples", samples / 2}};
}

double process_cpu_s() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Integrates the scans one per round, printing the error curve; counters of the last round and
// of the last round within 30 s of training CPU time. Training time is wall clock and, because
// the machine may be shared, the process's CPU time while it waits for the training thread
// (the training thread's and the teacher's work).
void train_rounds(benchmark::State& state, c3to::FieldSource& field, const std::vector<Scan>& scans, const Probe& probe) {
  double training_s = 0.0, cpu_s = 0.0, mae = 0.0, near_mae = 0.0, mae_30s = -1.0;
  std::printf("# round  training_s  cpu_s  mae_2m  mae_0.5m   (%lld probe points)\n",
              static_cast<long long>(probe.points.cols()));
  int round = 0;
  for (const Scan& scan : scans) {
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = process_cpu_s();
    field.map_updater()->integrate(scan.cloud, scan.pose);
    field.map_updater()->wait_until_current();
    cpu_s += process_cpu_s() - cpu_start;
    training_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    mae = mean_absolute_error(*field.snapshot(), probe, &near_mae);
    if (cpu_s <= 30.0) mae_30s = mae;
    std::printf("%d %.1f %.1f %.4f %.4f\n", ++round, training_s, cpu_s, mae, near_mae);
    std::fflush(stdout);
  }
  state.counters["mae_2m_m"] = mae;
  state.counters["mae_0.5m_m"] = near_mae;
  state.counters["mae_2m_at_30cpu_s_m"] = mae_30s;
  state.counters["training_s"] = training_s;
  state.counters["training_cpu_s"] = cpu_s;
}

const c3to::World& test_world() {
  static const c3to::World w = c3to::parse_world(siren_test::kWorldYaml, "benchmark world");
  return w;
}

void BM_OnlineAccuracy(benchmark::State& state) {
  const std::vector<c3to::Vec3> path = {{0.0, 0.0, 1.5},  {1.0, -2.5, 1.5}, {-1.0, 0.5, 1.8}, {0.5, 3.5, 1.4},
                                        {-3.5, 0.0, 1.5}, {3.5, -3.0, 2.0}, {-3.0, -4.0, 1.2}, {4.0, 4.0, 1.6},
                                        {0.0, -4.5, 2.2}, {-4.0, 4.0, 1.5}};
  std::vector<Scan> scans;
  for (const c3to::Vec3& origin : path) {
    Scan s;
    s.pose.position = origin;
    s.cloud = siren_test::scan(test_world(), origin, 180, 16);
    scans.push_back(std::move(s));
  }
  Probe probe;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> x(-4.5, 4.5), y(-4.5, 4.5), z(0.02, 3.0);
  while (probe.truth.size() < 4000) {
    const c3to::Vec3 q(x(rng), y(rng), z(rng));
    const double d = test_world().distance(q);
    if (std::abs(d) >= 2.0) continue;
    probe.points.conservativeResize(3, probe.points.cols() + 1);
    probe.points.col(probe.points.cols() - 1) = q;
    probe.truth.push_back(d);
  }
  for (auto _ : state) {
    const c3to::Aabb box{kBoundsMin, kBoundsMax};
    auto field = siren_test::make_field_with_teacher(
        siren_test::component("siren_field", siren_params(box, state.range(0))),
        siren_test::component("analytic_field", {{"world", std::string(siren_test::kWorldYaml)},
                                                 {"bounds_min", vec(kBoundsMin)},
                                                 {"bounds_max", vec(kBoundsMax)}}));
    train_rounds(state, *field, scans, probe);
  }
}
BENCHMARK(BM_OnlineAccuracy)->Arg(4000)->ArgNames({"samples_per_round"})->Iterations(1)->Unit(benchmark::kSecond);

// Random LiDAR poses of the simulation_eval kind: x, y in [-3.5, 3.5], z in [0.5, 3.5], at
// least 0.5 m from every surface, random heading.
std::vector<Scan> simulation_scans(const c3to::World& world, int count) {
  c3to::LidarOptions o;
  o.channels = 64;
  o.horizontal_samples = 1024;
  o.vertical_fov_min_deg = -45.0;
  o.vertical_fov_max_deg = 45.0;
  o.max_range = 20.0;
  c3to::Lidar lidar(o);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> xy(-3.5, 3.5), z(0.5, 3.5), yaw(-3.14159265358979, 3.14159265358979);
  std::vector<Scan> scans;
  while (static_cast<int>(scans.size()) < count) {
    c3to::Pose pose;
    pose.position = c3to::Vec3(xy(rng), xy(rng), z(rng));
    pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw(rng), c3to::Vec3::UnitZ()));
    if (world.distance(pose.position) < 0.5) continue;
    scans.push_back({lidar.capture(world, pose).cloud, pose});
  }
  return scans;
}

void BM_OnlineAccuracyVoxelTeacher(benchmark::State& state) {
  const c3to::World world = c3to::bench::simulation_world();
  const c3to::Aabb box = c3to::bench::simulation_bounds();
  const std::vector<Scan> scans = simulation_scans(world, static_cast<int>(state.range(1)));
  const std::map<std::string, c3to::ParamValue> voxel = {
      {"voxel_size", 0.05},
      {"free_ray_radius_voxels", 1.0},  // carve every voxel a ray passes: a LiDAR's rays are sparse
      {"max_range", 20.0},
      // The ESDF re-propagates a surface point that moved more than this (voxels) between scans:
      // most of the teacher's cost (0.75 s of CPU per scan at the default 0.1, 0.42 s at 0.5,
      // its own MAE within 2 m 6.8 -> 10.4 mm, still 5x below the network's goal).
      {"site_update_voxels", static_cast<double>(state.range(6)) / 100.0},
      {"bounds_min", vec(box.min)},
      {"bounds_max", vec(box.max)}};
  // The probe: free-space points within 2 m of a surface that a twin of the teacher, fed all the
  // scans, reports as observed (the region any teacher could teach).
  const auto twin = siren_test::make_field("voxel_esdf_field", voxel);
  const double twin_cpu = process_cpu_s();
  for (const Scan& s : scans) twin->map_updater()->integrate(s.cloud, s.pose);
  twin->map_updater()->wait_until_current();
  // What the teacher alone costs per scan (the training thread pays it too, before each round).
  std::printf("# teacher integration: %.2f s CPU per scan\n", (process_cpu_s() - twin_cpu) / static_cast<double>(scans.size()));
  const c3to::FieldPtr teacher_map = twin->snapshot();
  Probe probe;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);

  c3to::Points q(3, 1);
  c3to::FieldSamples s;
  while (probe.truth.size() < 4000) {
    for (int a = 0; a < 3; ++a) q(a, 0) = box.min[a] + u(rng) * (box.max[a] - box.min[a]);
    const double d = world.distance(q.col(0));
    if (!(d > 0.0 && d < 2.0)) continue;
    teacher_map->evaluate(q, s, false);
    if (s.status[0] != c3to::PointStatus::kObserved) continue;
    probe.points.conservativeResize(3, probe.points.cols() + 1);
    probe.points.col(probe.points.cols() - 1) = q.col(0);
    probe.truth.push_back(d);
  }
  double teacher_near = 0.0;
  const double teacher_mae = mean_absolute_error(*teacher_map, probe, &teacher_near);
  std::printf("# teacher (voxel_esdf_field 5 cm, all scans): mae_2m %.4f mae_0.5m %.4f\n", teacher_mae, teacher_near);
  for (auto _ : state) {
    auto params = siren_params(box, state.range(0));
    params["trainer"] = std::string(state.range(2) == 0 ? "fused" : "libtorch");
    params["hidden_layers"] = state.range(3);
    params["hidden_width"] = state.range(4);
    params["initial_updates"] = state.range(5);
    params["learning_rate"] = static_cast<double>(state.range(7)) * 1e-5;
    params["epochs"] = state.range(8);
    auto field = siren_test::make_field_with_teacher(siren_test::component("siren_field", params),
                                                     siren_test::component("voxel_esdf_field", voxel));
    train_rounds(state, *field, scans, probe);
  }
  state.counters["teacher_mae_2m_m"] = teacher_mae;
}
// trainer 0: fused, 1: libtorch; the network's layers and width; rounds of 50 steps before the
// rounds of 10 (initial_updates); the teacher's site_update_voxels in hundredths of a voxel (10:
// the plugin's default 0.1); AdamW's learning rate in 1e-5 (10: the default 1e-4); the steps of
// a later round (epochs, default 10).
BENCHMARK(BM_OnlineAccuracyVoxelTeacher)
    ->Args({4000, 30, 0, 4, 256, 5, 10, 10, 10})   // the plugin's defaults
    ->Args({4000, 30, 0, 4, 256, 5, 10, 40, 10})
    ->Args({4000, 30, 1, 4, 256, 5, 10, 10, 10})   // the libtorch trainer
    ->Args({4000, 30, 0, 4, 256, 1, 50, 10, 10})   // one initial round, a cheaper teacher
    ->Args({4000, 30, 0, 4, 256, 1, 50, 40, 10})
    ->Args({4000, 30, 0, 4, 256, 1, 50, 100, 10})
    ->Args({4000, 30, 0, 4, 256, 1, 50, 3, 10})
    ->Args({4000, 30, 0, 3, 128, 5, 10, 10, 10})
    ->Args({4000, 30, 0, 3, 128, 5, 10, 40, 10})
    ->Args({4000, 30, 0, 4, 128, 5, 10, 10, 10})
    ->Args({4000, 30, 0, 4, 128, 5, 10, 40, 10})
    ->ArgNames({"samples_per_round", "scans", "trainer", "layers", "width", "initial", "site_update",
                "learning_rate", "epochs"})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
