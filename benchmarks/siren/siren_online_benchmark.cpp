// The online SIREN while it flies: times in CPU seconds of the training thread (the process's CPU
// time while the caller waits), because the machine is shared and the wall clock also counts
// time spent waiting for a core.
//   BM_NewObstacle     trained on 4 scans of the test world, then an obstacle appears in front of
//                      the sensor, across the path the planner planned before it: training
//                      rounds on scans of the changed world until the snapshot's mean |f| on the
//                      obstacle's visible face is <= 10 cm and >= 0.3 m of the planned path's
//                      clearance error is gone; each round replans on the new snapshot;
//   BM_PlanningWhileTraining  the planning loop (Planner::plan, the example Ceres pipeline on the
//                      S1 scenario) on the newest snapshot, idle and while the training thread
//                      trains round after round: wall-clock p50 / p95 per plan and their ratio.
// Run: build/bin/siren_online_benchmark

#include "siren_support.hpp"

#include <c3to/planner.hpp>
#include <c3to/scenario.hpp>
#include <c3to/sensor_sim.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <limits>
#include <thread>

namespace {

using siren_test::vec;

double process_cpu_s() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double thread_cpu_ms() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

double wall_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

c3to::LidarOptions lidar_options() {
  c3to::LidarOptions o;
  o.channels = 32;
  o.horizontal_samples = 720;
  o.vertical_fov_min_deg = -45.0;
  o.vertical_fov_max_deg = 30.0;
  o.max_range = 20.0;
  return o;
}

// A 1.2 x 0.6 x 2 m pillar 1.5 m in front of the sensor at the origin, across the path planned
// before it (which bends 0.5 m to +x, away from the sphere): its face y = -1.2 faces the sensor.
const char* kPillar = "  - {type: box, centre: [0.5, -1.5, 1.0], size: [1.2, 0.6, 2.0]}\n";

c3to::Points pillar_face() {
  c3to::Points p(3, 0);
  for (double x = -0.05; x <= 1.05; x += 0.05)
    for (double z = 0.3; z <= 1.8; z += 0.1) {
      p.conservativeResize(3, p.cols() + 1);
      p.col(p.cols() - 1) = c3to::Vec3(x, -1.2, z);
    }
  return p;
}

double face_error(const c3to::DistanceField& field, const c3to::Points& face) {
  c3to::FieldSamples s;
  field.evaluate(face, s, false);
  return s.distance.cwiseAbs().mean();
}

// The smallest distance the field reads along the path's points.
double min_along(const c3to::DistanceField& field, const c3to::Points& path) {
  c3to::FieldSamples s;
  field.evaluate(path, s, false);
  return s.distance.minCoeff();
}

double min_along(const c3to::World& world, const c3to::Points& path) {
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < path.cols(); ++i) d = std::min(d, world.distance(path.col(i)));
  return d;
}

c3to::Points positions(const std::vector<c3to::TrajectorySample>& samples) {
  c3to::Points p(3, static_cast<Eigen::Index>(samples.size()));
  for (std::size_t i = 0; i < samples.size(); ++i) p.col(static_cast<Eigen::Index>(i)) = samples[i].position;
  return p;
}

// The example Ceres pipeline (its field is not used: plans take a snapshot).
c3to::Planner example_planner() {
  return c3to::Planner(c3to::load_pipeline(C3TO_SOURCE_DIR "/examples/pipelines/ceres.yaml", siren_test::registry()),
                       siren_test::registry());
}

// Arguments: layers, width, samples per step (~), recent_surface_fraction in percent, AdamW
// steps per round after the 4 initial rounds (50 steps each) that map the world before, AdamW's
// learning rate in 1e-5.
void BM_NewObstacle(benchmark::State& state) {
  const int layers = static_cast<int>(state.range(0)), width = static_cast<int>(state.range(1));
  const std::int64_t samples = state.range(2);
  const double recent = 0.01 * static_cast<double>(state.range(3));
  const std::int64_t epochs = state.range(4);
  const double learning_rate = 1e-5 * static_cast<double>(state.range(5));
  const c3to::World before = c3to::parse_world(siren_test::kWorldYaml, "test world");
  const c3to::World after = c3to::parse_world(std::string(siren_test::kWorldYaml) + kPillar, "test world + pillar");
  c3to::Lidar lidar(lidar_options());
  const std::vector<c3to::Vec3> path = {{0.0, 2.0, 1.5}, {-1.5, 0.5, 1.5}, {1.0, -3.0, 1.5}, {0.0, 0.0, 1.5}};
  const c3to::Points face = pillar_face();
  c3to::Planner planner = example_planner();
  const auto exact_before = siren_test::make_field("analytic_field", {{"world", std::string(siren_test::kWorldYaml)},
                                                                      {"bounds_min", vec(siren_test::kBoundsMin)},
                                                                      {"bounds_max", vec(siren_test::kBoundsMax)}});
  const std::map<std::string, c3to::ParamValue> voxel = {{"voxel_size", 0.05},
                                                         {"free_ray_radius_voxels", 1.0},
                                                         {"max_range", 20.0},
                                                         {"bounds_min", vec(siren_test::kBoundsMin)},
                                                         {"bounds_max", vec(siren_test::kBoundsMax)}};
  for (auto _ : state) {
    const auto field = siren_test::make_field_with_teacher(
        siren_test::component("siren_field", {{"bounds_min", vec(siren_test::kBoundsMin)},
                                              {"bounds_max", vec(siren_test::kBoundsMax)},
                                              {"hidden_layers", std::int64_t{layers}},
                                              {"hidden_width", std::int64_t{width}},
                                              {"rays", samples / 20},
                                              {"points_per_ray", std::int64_t{10}},
                                              {"surface_samples", samples / 4},
                                              {"free_samples", samples / 4},
                                              {"recent_surface_fraction", recent},
                                              {"initial_updates", std::int64_t{4}},
                                              {"epochs", epochs},
                                              {"learning_rate", learning_rate}}),
        siren_test::component("voxel_esdf_field", voxel));
    c3to::Pose pose;
    for (const c3to::Vec3& p : path) {  // the map before the pillar appears
      pose.position = p;
      field->map_updater()->integrate(lidar.capture(before, pose).cloud, pose);
      field->map_updater()->wait_until_current();
    }
    // The plan of the vehicle at the sensor towards the pillar's place, made on the exact map of
    // the world before it (the same path for every network): straight through where the pillar
    // will stand. Its clearance error is what the field reads along it minus the changed world's
    // truth there (inside the pillar).
    const c3to::Vec3 start(0.0, 0.0, 1.5);
    c3to::GlobalPath route;
    for (double y = 0.0; y >= -3.5; y -= 0.5) route.waypoints.emplace_back(0.0, y, 1.5);
    const c3to::PlanResult planned = planner.plan(start, route, *exact_before->snapshot());
    const c3to::Points planned_path = positions(planned.sample(101));
    const double truth_min = min_along(after, planned_path);
    const double error_before = min_along(*field->snapshot(), planned_path) - truth_min;
    std::printf("# %dx%d, ~%lld samples/step, recent %.2f, %lld steps per round, learning rate %g: before the pillar, mean |f| on its "
                "face %.3f m; the plan made then (%s) has true clearance %.3f m with the pillar, the field reads "
                "%.3f m more\n", layers, width, static_cast<long long>(samples), recent, static_cast<long long>(epochs),
                learning_rate, face_error(*field->snapshot(), face), c3to::to_string(planned.status), truth_min, error_before);
    std::printf("# round  cpu_s  wall_s  face_error_m  path_clearance_error_m  replan  replan_true_clearance_m\n");
    const double cpu0 = process_cpu_s(), wall0 = wall_s();
    double seen_cpu = -1.0, seen_wall = -1.0, error = 0.0, path_error = error_before;
    pose.position = start;
    for (int round = 1; round <= 8; ++round) {  // the sensor keeps scanning from where it is
      field->map_updater()->integrate(lidar.capture(after, pose).cloud, pose);
      field->map_updater()->wait_until_current();
      const double cpu = process_cpu_s() - cpu0, wall = wall_s() - wall0;
      const c3to::FieldPtr snapshot = field->snapshot();
      error = face_error(*snapshot, face);
      path_error = min_along(*snapshot, planned_path) - truth_min;
      // What the vehicle would do with this snapshot: replan (ground-truth clearance of the
      // trajectory it would fly; the hold-position fallback when the plan fails).
      const c3to::PlanResult replan = planner.plan(start, route, *snapshot);
      const double replan_clearance = min_along(after, positions(replan.sample(101)));
      std::printf("%d %.2f %.2f %.3f %.3f %s %.3f\n", round, cpu, wall, error, path_error,
                  c3to::to_string(replan.status), replan_clearance);
      if (error <= 0.10 && error_before - path_error >= 0.3 && seen_cpu < 0) {
        seen_cpu = cpu;
        seen_wall = wall;
        break;
      }
    }
    state.counters["seen_cpu_s"] = seen_cpu;
    state.counters["seen_wall_s"] = seen_wall;
    state.counters["face_error_m"] = error;
    state.counters["path_error_before_m"] = error_before;
    state.counters["path_error_removed_m"] = error_before - path_error;
  }
}
BENCHMARK(BM_NewObstacle)
    ->Args({4, 256, 8000, 0, 10, 10})
    ->Args({4, 256, 8000, 50, 10, 10})
    ->Args({4, 256, 8000, 0, 10, 40})
    ->Args({4, 256, 8000, 50, 10, 40})
    ->Args({4, 256, 8000, 50, 3, 10})
    ->Args({3, 128, 8000, 50, 10, 10})
    ->Args({3, 128, 8000, 50, 10, 40})
    ->Args({4, 128, 8000, 50, 10, 10})
    ->Args({4, 128, 8000, 50, 10, 40})
    ->ArgNames({"layers", "width", "samples", "recent_pct", "steps", "learning_rate"})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

void BM_PlanningWhileTraining(benchmark::State& state) {
  const std::string scenario_file = C3TO_SOURCE_DIR "/examples/scenarios/s1_corridor_one_obstacle.yaml";
  const c3to::Scenario scenario = c3to::load_scenario(scenario_file);
  const c3to::PipelineConfig pipeline =
      c3to::for_scenario(c3to::load_pipeline(C3TO_SOURCE_DIR "/examples/pipelines/ceres.yaml", siren_test::registry()), scenario);
  const c3to::Aabb box{c3to::Vec3(-3.0, -4.5, -0.5), c3to::Vec3(13.0, 4.5, 4.5)};
  c3to::Lidar lidar(lidar_options());
  std::vector<c3to::SensorScan> scans;
  for (const c3to::Vec3& p : {c3to::Vec3(-1.0, 0.0, 1.5), c3to::Vec3(1.2, -1.0, 1.5), c3to::Vec3(4.0, 0.0, 1.5)}) {
    c3to::Pose pose;
    pose.position = p;
    scans.push_back(lidar.capture(scenario.world, pose));
  }
  const auto field = siren_test::make_field_with_teacher(
      siren_test::component("siren_field", {{"bounds_min", vec(box.min)}, {"bounds_max", vec(box.max)},
                                            {"rays", std::int64_t{400}}, {"points_per_ray", std::int64_t{10}},
                                            {"surface_samples", std::int64_t{2000}},
                                            {"free_samples", std::int64_t{2000}}, {"initial_updates", std::int64_t{1}}}),
      siren_test::component("voxel_esdf_field", {{"voxel_size", 0.1}, {"free_ray_radius_voxels", 1.0},
                                                 {"max_range", 20.0}, {"bounds_min", vec(box.min)},
                                                 {"bounds_max", vec(box.max)}}));
  for (const auto& s : scans) field->map_updater()->integrate(s.cloud, s.sensor);
  field->map_updater()->wait_until_current();
  c3to::Planner planner(pipeline, siren_test::registry());
  const int plans = static_cast<int>(state.range(0));
  // Wall-clock and this thread's CPU milliseconds per plan.
  auto plan_times = [&](std::vector<double>& cpu_ms) {
    std::vector<double> ms;
    for (int i = 0; i < plans; ++i) {
      const auto begin = std::chrono::steady_clock::now();
      const double cpu_begin = thread_cpu_ms();
      const c3to::PlanResult r = planner.plan(scenario.start, scenario.path, *field->snapshot());
      benchmark::DoNotOptimize(r.parameters.data());
      cpu_ms.push_back(thread_cpu_ms() - cpu_begin);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count());
    }
    return ms;
  };
  for (auto _ : state) {
    std::vector<double> idle_cpu, busy_cpu;
    const std::vector<double> idle = plan_times(idle_cpu);
    std::atomic<bool> done{false};
    std::atomic<int> rounds{0};
    std::thread feeder([&] {  // waits on the training thread, which does the work
      for (std::size_t i = 0; !done; ++i) {
        const auto& s = scans[i % scans.size()];
        field->map_updater()->integrate(s.cloud, s.sensor);
        field->map_updater()->wait_until_current();
        ++rounds;
      }
    });
    const std::vector<double> busy = plan_times(busy_cpu);
    done = true;
    feeder.join();
    state.counters["idle_p50_ms"] = percentile(idle, 0.5);
    state.counters["idle_p95_ms"] = percentile(idle, 0.95);
    state.counters["training_p50_ms"] = percentile(busy, 0.5);
    state.counters["training_p95_ms"] = percentile(busy, 0.95);
    state.counters["p95_ratio"] = percentile(busy, 0.95) / percentile(idle, 0.95);
    state.counters["idle_cpu_p95_ms"] = percentile(idle_cpu, 0.95);
    state.counters["training_cpu_p95_ms"] = percentile(busy_cpu, 0.95);
    state.counters["rounds_during"] = rounds.load();
  }
}
BENCHMARK(BM_PlanningWhileTraining)->Arg(60)->Arg(600)->ArgNames({"plans"})->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
