// The Voxblox "simulation_eval" protocol on the voxel ESDF map:
//   world bounds (-5,-5,-1) .. (5,5,6); a sphere at (0,0,2) radius 2; a wall through (-2,-4,2)
//   with normal (0,1,0); a wall through (4,0,0) with normal (-1,0,0); a cube at (-4,4,2) side 4;
//   a ground plane at z = 0.03. `views` random 320 x 240 depth images, 90 degree FOV, 10 m range,
//   from x, y in [-3.5, 3.5], z in [0.5, 3.5] at least 0.5 m from every surface, random
//   orientations; truncation 2 voxels; ESDF max 2 m.
// Errors against the analytic distance over observed free-space voxel centres with
// 0 < d < 1.8 m whose true closest surface point lies in an observed voxel: MAE, RMSE, bias, p95;
// trilinear MAE and gradient 1 - cos at random points of the same kind; % unreached.
//
//   voxel_simulation_eval --voxel 0.05 [--noise 0.01] [--views 50] [--seed 1] [--projective]

#include "simulation_world.hpp"
#include "voxel_esdf_map.hpp"

#include <c3to/sensor_sim.hpp>
#include <c3to/world.hpp>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <random>

namespace {

using namespace c3to;

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / v.size();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Voxblox simulation_eval protocol on the voxel_esdf_field core"};
  double voxel = 0.05, noise = 0.0;
  int views = 50, random_points = 200000;
  std::uint64_t seed = 1;
  bool projective = false;
  bool loose = false;
  int outliers = 0;
  double max_incidence = 80.0;
  app.add_option("--voxel", voxel, "voxel size in metres")->check(CLI::PositiveNumber);
  app.add_option("--noise", noise, "range noise standard deviation in metres")->check(CLI::NonNegativeNumber);
  app.add_option("--views", views, "number of random views")->check(CLI::PositiveNumber);
  app.add_option("--seed", seed, "seed of the views and the noise");
  app.add_option("--random-points", random_points, "random points for the interpolation metrics");
  app.add_option("--max-incidence", max_incidence, "non-projective grazing limit, degrees");
  app.add_flag("--projective", projective, "projective TSDF instead of Voxfield's non-projective one");
  app.add_flag("--loose", loose, "count a closest point as observed when its voxel was merely passed by a ray");
  app.add_option("--outliers", outliers, "print this many of the largest voxel errors, for diagnosis");
  CLI11_PARSE(app, argc, argv);

  const World world = bench::simulation_world();
  const Aabb bounds = bench::simulation_bounds();
  voxel::Config config;
  config.voxel_size = voxel;
  config.truncation_voxels = 2.0;
  config.esdf_max_distance = 2.0;
  config.non_projective = !projective;
  config.max_incidence_deg = max_incidence;
  config.max_range = 10.0;
  config.min_range = 0.0;
  config.bounds = bounds;
  voxel::VoxelEsdfMap map(config, "simulation_eval");

  DepthCameraOptions camera_options;
  camera_options.width = 320;
  camera_options.height = 240;
  camera_options.horizontal_fov_deg = 90.0;
  camera_options.max_range = 10.0;
  camera_options.range_noise_stddev = noise;
  camera_options.seed = seed + 1000;
  DepthCamera camera(camera_options);

  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uxy(-3.5, 3.5), uz(0.5, 3.5);
  std::normal_distribution<double> gauss;
  std::vector<double> tsdf_ms, esdf_ms, publish_ms, tsdf_cpu, esdf_cpu, publish_cpu;
  for (int k = 0; k < views; ++k) {
    Pose pose;
    do {
      pose.position = Vec3(uxy(rng), uxy(rng), uz(rng));
    } while (world.distance(pose.position) < 0.5);
    pose.orientation = Eigen::Quaterniond(gauss(rng), gauss(rng), gauss(rng), gauss(rng)).normalized();
    const SensorScan scan = camera.capture(world, pose);
    const voxel::FrameReport r = map.integrate(scan.cloud, scan.sensor);
    tsdf_ms.push_back(r.tsdf_ms);
    esdf_ms.push_back(r.esdf_ms);
    publish_ms.push_back(r.publish_ms);
    tsdf_cpu.push_back(r.tsdf_cpu_ms);
    esdf_cpu.push_back(r.esdf_cpu_ms);
    publish_cpu.push_back(r.publish_cpu_ms);
  }

  const auto snap = map.snapshot();
  voxel::VoxelGrid& grid = map.grid();
  auto observed = [&](const Vec3& p) {
    const voxel::Index3 v = grid.voxel_of(p);
    const voxel::Block* b = grid.find(grid.block_of(v));
    return b && b->tsdf[grid.local_index(v)].weight > 0.0f;
  };
  // True closest point observed: the voxel holding it was observed (--loose), or it was measured
  // as surface: its TSDF is below the truncation (rays ended near it, not only passed by).
  auto closest_observed = [&](const Vec3& p, double d, const Vec3& g) {
    const Vec3 q = p - d * g;
    if (loose) return observed(q);
    const voxel::Index3 v = grid.voxel_of(q);
    const voxel::Block* b = grid.find(grid.block_of(v));
    return b && b->tsdf[grid.local_index(v)].weight > 0.0f &&
           b->tsdf[grid.local_index(v)].distance < 0.99f * static_cast<float>(config.truncation());
  };

  std::vector<double> errors;
  struct Outlier {
    double error;
    Vec3 centre, site;
    double truth;
    float tsdf;
  };
  std::vector<Outlier> worst;
  std::size_t unreached = 0;
  grid.for_each_block([&](const voxel::Block* b) {
    for (int i = 0; i < grid.voxels_per_block(); ++i) {
      const voxel::TsdfVoxel& t = b->tsdf[i];
      if (t.weight <= 0.0f || t.distance <= 0.0f) continue;
      const Vec3 c = grid.centre(grid.voxel_coords(*b, i));
      if (!bounds.contains(c)) continue;
      Vec3 g;
      const double d = world.distance(c, &g);
      if (!(d > 0.0 && d < 1.8) || !closest_observed(c, d, g)) continue;
      if (b->esdf[i].distance == voxel::kUnreached) {
        ++unreached;
        continue;  // counted, and excluded from the error statistics
      }
      float value = 0;
      snap->voxel_value(grid.voxel_coords(*b, i), &value);
      errors.push_back(value - d);
      if (outliers > 0 && std::abs(value - d) > 0.05) {
        worst.push_back({value - d, c, map.esdf().site_point(b->esdf[i]), d, t.distance});
      }
    }
  });
  double sum_abs = 0, sum_sq = 0, sum = 0;
  std::vector<double> abs_errors;
  for (double e : errors) {
    sum_abs += std::abs(e);
    sum_sq += e * e;
    sum += e;
    abs_errors.push_back(std::abs(e));
  }
  std::sort(abs_errors.begin(), abs_errors.end());
  const double n = std::max<double>(1.0, errors.size());
  const double p95 = abs_errors.empty() ? 0.0 : abs_errors[static_cast<std::size_t>(0.95 * (abs_errors.size() - 1))];

  // Interpolation and gradient at random points.
  std::uniform_real_distribution<double> ux(bounds.min.x(), bounds.max.x()), uy(bounds.min.y(), bounds.max.y()),
      uzb(bounds.min.z(), bounds.max.z());
  Points pts(3, random_points);
  for (int k = 0; k < random_points; ++k) pts.col(k) = Vec3(ux(rng), uy(rng), uzb(rng));
  FieldSamples samples;
  snap->evaluate(pts, samples, true);
  double interp_abs = 0, grad = 0;
  std::size_t interp_n = 0, grad_n = 0;
  for (int k = 0; k < random_points; ++k) {
    if (samples.status[k] != PointStatus::kObserved) continue;
    const Vec3 p = pts.col(k);
    Vec3 g;
    const double d = world.distance(p, &g);
    if (!(d > 0.0 && d < 1.8) || !closest_observed(p, d, g) || samples.distance[k] <= 0.0) continue;
    interp_abs += std::abs(samples.distance[k] - d);
    ++interp_n;
    const Vec3 ge = samples.gradient.col(k);
    if (ge.norm() > 1e-9) {
      grad += 1.0 - ge.normalized().dot(g);
      ++grad_n;
    }
  }

  std::sort(worst.begin(), worst.end(), [](const Outlier& a, const Outlier& b) { return std::abs(a.error) > std::abs(b.error); });
  if (outliers > 0) std::printf("%zu voxels with |error| > 5 cm\n", worst.size());
  for (int k = 0; k < outliers && k < static_cast<int>(worst.size()); ++k) {
    const Outlier& o = worst[k];
    std::printf("  error %+.3f at [%.3f %.3f %.3f] true %.3f, site point [%.3f %.3f %.3f] (true distance there %+.3f), tsdf %.3f\n",
                o.error, o.centre.x(), o.centre.y(), o.centre.z(), o.truth, o.site.x(), o.site.y(), o.site.z(),
                world.distance(o.site), o.tsdf);
  }
  std::printf("voxel %.3f m, noise %.3f m, %d views, %s TSDF, seed %llu, %s closest-point rule\n", voxel, noise,
              views, projective ? "projective" : "non-projective", static_cast<unsigned long long>(seed),
              loose ? "loose (voxel observed)" : "strict (voxel measured as surface)");
  std::printf("evaluated voxels %zu, random points %zu, blocks %zu, memory %.1f MB\n", errors.size() + unreached,
              interp_n, grid.num_blocks(), map.memory_bytes() / 1048576.0);
  std::printf("wall ms/frame: TSDF median %.1f mean %.1f | ESDF median %.1f mean %.1f max %.1f | publish median %.1f\n",
              median(tsdf_ms), mean(tsdf_ms), median(esdf_ms), mean(esdf_ms),
              *std::max_element(esdf_ms.begin(), esdf_ms.end()), median(publish_ms));
  std::printf("CPU ms/frame:  TSDF median %.1f mean %.1f | ESDF median %.1f mean %.1f max %.1f | publish median %.1f\n",
              median(tsdf_cpu), mean(tsdf_cpu), median(esdf_cpu), mean(esdf_cpu),
              *std::max_element(esdf_cpu.begin(), esdf_cpu.end()), median(publish_cpu));
  std::printf("| voxel | noise | TSDF | ESDF CPU ms/frame (median) | TSDF CPU ms/frame (median) | MAE mm | RMSE mm | bias mm | p95 mm | interp MAE mm | grad 1-cos | unreached |\n");
  std::printf("| %.0f cm | %.0f cm | %s | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.4f | %.2f%% |\n", voxel * 100,
              noise * 100, projective ? "projective" : "non-projective", median(esdf_cpu), median(tsdf_cpu),
              1000 * sum_abs / n, 1000 * std::sqrt(sum_sq / n), 1000 * sum / n, 1000 * p95,
              1000 * interp_abs / std::max<std::size_t>(1, interp_n), grad / std::max<std::size_t>(1, grad_n),
              100.0 * unreached / std::max<std::size_t>(1, errors.size() + unreached));
  return 0;
}
