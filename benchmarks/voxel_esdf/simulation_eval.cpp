// The Voxblox "simulation_eval" protocol on the voxel ESDF map:
//   world bounds (-5,-5,-1) .. (5,5,6); a sphere at (0,0,2) radius 2; a wall through (-2,-4,2)
//   with normal (0,1,0); a wall through (4,0,0) with normal (-1,0,0); a cube at (-4,4,2) side 4;
//   a ground plane at z = 0.03. `views` random 320 x 240 depth images, 90 degree FOV, 10 m range,
//   from x, y in [-3.5, 3.5], z in [0.5, 3.5] at least 0.5 m from every surface, random
//   orientations (`--viewpoints voxblox`: Voxblox's own viewpoint generator instead); truncation
//   2 voxels; ESDF max 2 m.
//
// Default protocol, the Voxblox rule: Voxblox's evaluateLayersRmse compares every voxel observed
// in both layers, where the ground-truth layer holds every voxel of the world bounds closer than
// the range to a surface, and ignores voxels behind a surface. Here, as in its mode that ignores
// the errors behind the ground-truth surface: every voxel observed in the map (TSDF weight > 0)
// whose true distance at its centre is >= 0 and below the evaluation range, whatever the sign of
// the estimate; a voxel the ESDF never reached counts with the value the map publishes for it
// (+esdf_max_distance). Error = published voxel value - true distance. (Voxblox's default
// overload ignores the voxels behind the *estimated* surface instead: the "estimate > 0" row.)
// Stricter masks, printed as extra rows: the estimate's sign > 0 (TSDF > 0), and the true
// closest surface point measured as surface (its voxel's TSDF below the truncation; `--loose`:
// its voxel observed at all); "strict" is both, the protocol of earlier versions of this program.
//
//   voxel_simulation_eval --voxel 0.05 [--noise 0.01] [--views 50] [--seed 1] [--projective]
//       [--eval-range 1.8] [--viewpoints box|voxblox] [--loose] [--classify] [--outliers N]
//       [--label TEXT]

#include "accuracy.hpp"
#include "simulation_world.hpp"
#include "voxel_esdf_map.hpp"

#include <c3to/sensor_sim.hpp>
#include <c3to/world.hpp>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <random>
#include <string>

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

/// Masks of the evaluation, as bits of one voxel's record.
enum Mask : unsigned { kSignPositive = 1, kClosestMeasured = 2, kClosestObserved = 4 };

struct MaskRow {
  const char* name;
  unsigned required;
};

/// One row: the mask's statistics and its share of the Voxblox-rule set's sum of squared errors.
void print_summary_row(const std::string& label, const char* mask, const bench::ErrorSummary& s, double total_sq) {
  std::printf("| %s | %s | %zu | %.1f | %.1f | %+.1f | %.1f | %.0f | %zu | %.0f%% |\n", label.c_str(), mask, s.count,
              1000 * s.mae, 1000 * s.rmse, 1000 * s.bias, 1000 * s.p95, 1000 * s.max, s.unreached,
              total_sq > 0 ? 100.0 * s.sum_sq / total_sq : 0.0);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Voxblox simulation_eval protocol on the voxel_esdf_field core"};
  double voxel = 0.05, noise = 0.0;
  int views = 50, random_points = 200000;
  std::uint64_t seed = 1;
  bool projective = false;
  bool loose = false;
  bool classify = false;
  int outliers = 0;
  double max_incidence = 80.0;
  double eval_range = 1.8;
  std::string label = "c3to";
  std::string viewpoints = "box";
  app.add_option("--voxel", voxel, "voxel size in metres")->check(CLI::PositiveNumber);
  app.add_option("--noise", noise, "range noise standard deviation in metres")->check(CLI::NonNegativeNumber);
  app.add_option("--views", views, "number of random views")->check(CLI::PositiveNumber);
  app.add_option("--seed", seed, "seed of the views and the noise");
  app.add_option("--random-points", random_points, "random points for the interpolation metrics")
      ->check(CLI::PositiveNumber);
  app.add_option("--max-incidence", max_incidence, "non-projective grazing limit, degrees");
  app.add_option("--eval-range", eval_range, "evaluate voxels whose true distance is below this, metres")
      ->check(CLI::PositiveNumber);
  app.add_flag("--projective", projective, "projective TSDF instead of Voxfield's non-projective one");
  app.add_flag("--loose", loose,
               "the closest-point mask accepts a closest point whose voxel was merely passed by a ray");
  app.add_flag("--classify", classify, "break down the voxels the stricter masks drop, for diagnosis");
  app.add_option("--outliers", outliers, "print this many of the largest voxel errors, for diagnosis");
  app.add_option("--label", label, "first column of the result rows");
  app.add_option("--viewpoints", viewpoints,
                 "box: origins in [-3.5,3.5]^2 x [0.5,3.5], uniform orientations; voxblox: Voxblox's own "
                 "generator (origins in [min/2, max + min/4] of the world bounds, view direction uniform in a "
                 "cube, normalised)")
      ->check(CLI::IsMember({"box", "voxblox"}));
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
  config.bounds_min = bounds.min;
  config.bounds_max = bounds.max;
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
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Vec3 space_min = bounds.min / 2.0, space_max = bounds.max + bounds.min / 4.0;
  int generated = 0;
  for (int k = 0; k < views; ++k) {
    Pose pose;
    if (viewpoints == "box") {
      do {
        pose.position = Vec3(uxy(rng), uxy(rng), uz(rng));
      } while (world.distance(pose.position) < 0.5);
      pose.orientation = Eigen::Quaterniond(gauss(rng), gauss(rng), gauss(rng), gauss(rng)).normalized();
    } else {
      // As Voxblox's SimulationServer::generatePlausibleViewpoint: 50 attempts, then stop.
      bool ok = false;
      for (int attempt = 0; attempt < 50 && !ok; ++attempt) {
        const Vec3 r(unit(rng), unit(rng), unit(rng));
        pose.position = space_min + (space_max - space_min).cwiseProduct((r + Vec3::Ones()) / 2.0);
        ok = world.distance(pose.position) >= 0.5;
      }
      if (!ok) break;
      const Vec3 dir = Vec3(unit(rng), unit(rng), unit(rng)).normalized();
      pose.orientation = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitX(), dir);
    }
    ++generated;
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
  const float trunc = static_cast<float>(config.truncation());
  // The mask bits of a point with true distance d >= 0 and true gradient g (the closest surface
  // point is p - d g) and estimated sign `positive`.
  auto mask_of = [&](const Vec3& p, double d, const Vec3& g, bool positive) {
    unsigned m = positive ? kSignPositive : 0u;
    const voxel::Index3 v = grid.voxel_of(p - d * g);
    const voxel::Block* b = grid.find(grid.block_of(v));
    if (b && b->tsdf[grid.local_index(v)].weight > 0.0f) {
      m |= kClosestObserved;
      if (b->tsdf[grid.local_index(v)].distance < 0.99f * trunc) m |= kClosestMeasured;
    }
    return m;
  };
  const unsigned closest_bit = loose ? kClosestObserved : kClosestMeasured;
  const MaskRow rows[] = {
      {"Voxblox rule (default)", 0u},
      {"estimate > 0", kSignPositive},
      {loose ? "closest point observed" : "closest point measured as surface", closest_bit},
      {loose ? "strict, loose closest point (both masks)" : "strict (both masks)", kSignPositive | closest_bit},
  };
  constexpr int kRows = 4;

  // Diagnosis classes of the voxels the strict mask drops (disjoint).
  const char* class_names[] = {"estimate <= 0, truth < 0.5 voxel", "estimate <= 0, truth 0.5-1 voxel",
                               "estimate <= 0, truth 1-2 voxels",  "estimate <= 0, truth >= 2 voxels",
                               "estimate > 0, closest point only passed by rays",
                               "estimate > 0, closest point never observed"};
  constexpr int kClasses = 6;
  const std::vector<Primitive>& prims = world.primitives();
  std::vector<std::vector<std::size_t>> class_by_primitive(kClasses, std::vector<std::size_t>(prims.size(), 0));
  // Surfaces above every camera origin (z > 3.5 m) face away from all views when they face up.
  std::vector<std::size_t> class_closest_above(kClasses, 0);

  bench::ErrorSet sets[kRows];
  bench::ErrorSet classes[kClasses];
  std::vector<Vec3> extra_centres;  // --classify: centres of the Voxblox-rule voxels
  std::vector<float> extra_values;
  struct Outlier {
    double error;
    Vec3 centre, site;
    double truth;
    float tsdf;
    unsigned mask;
  };
  std::vector<Outlier> worst;
  grid.for_each_block([&](const voxel::Block* b) {
    for (int i = 0; i < grid.voxels_per_block(); ++i) {
      const voxel::TsdfVoxel& t = b->tsdf[i];
      if (t.weight <= 0.0f) continue;
      const voxel::Index3 vc = grid.voxel_coords(*b, i);
      const Vec3 c = grid.centre(vc);
      if (!bounds.contains(c)) continue;
      Vec3 g;
      const double d = world.distance(c, &g);
      if (!(d >= 0.0 && d < eval_range)) continue;
      float value = 0;
      snap->voxel_value(vc, &value);
      const bool unreached = b->esdf[i].distance == voxel::kUnreached;
      const double e = value - d;
      const unsigned m = mask_of(c, d, g, t.distance > 0.0f);
      for (int r = 0; r < kRows; ++r) {
        if ((m & rows[r].required) == rows[r].required) sets[r].add(e, unreached);
      }
      const unsigned strict = kSignPositive | closest_bit;
      if (classify && (m & strict) != strict) {
        int k;
        if (!(m & kSignPositive)) {
          const double dv = d / voxel;
          k = dv < 0.5 ? 0 : dv < 1.0 ? 1 : dv < 2.0 ? 2 : 3;
        } else {
          k = (m & kClosestObserved) ? 4 : 5;
        }
        classes[k].add(e, unreached);
        std::size_t nearest = 0;
        double best = 1e300;
        for (std::size_t q = 0; q < prims.size(); ++q) {
          const double dq = prims[q].distance(c);
          if (dq < best) best = dq, nearest = q;
        }
        ++class_by_primitive[k][nearest];
        if ((c - d * g).z() > 3.5) ++class_closest_above[k];
      }
      if (classify) {
        extra_centres.push_back(c);
        extra_values.push_back(value);
      }
      if (outliers > 0 && std::abs(e) > 0.05) {
        worst.push_back({e, c, unreached ? Vec3::Constant(NAN) : map.esdf().site_point(b->esdf[i]), d, t.distance, m});
      }
    }
  });

  // Interpolation and gradient at random points whose 8 corners are observed, under the
  // Voxblox rule and under the strict masks.
  std::uniform_real_distribution<double> ux(bounds.min.x(), bounds.max.x()), uy(bounds.min.y(), bounds.max.y()),
      uzb(bounds.min.z(), bounds.max.z());
  Points pts(3, random_points);
  for (int k = 0; k < random_points; ++k) pts.col(k) = Vec3(ux(rng), uy(rng), uzb(rng));
  FieldSamples samples;
  snap->evaluate(pts, samples, true);
  double interp_abs[2] = {0, 0}, grad[2] = {0, 0};
  std::size_t interp_n[2] = {0, 0}, grad_n[2] = {0, 0};
  for (int k = 0; k < random_points; ++k) {
    if (samples.status[k] != PointStatus::kObserved) continue;
    const Vec3 p = pts.col(k);
    Vec3 g;
    const double d = world.distance(p, &g);
    if (!(d >= 0.0 && d < eval_range)) continue;
    const unsigned m = mask_of(p, d, g, samples.distance[k] > 0.0);
    const Vec3 ge = samples.gradient.col(k);
    for (int r = 0; r < 2; ++r) {
      const unsigned required = r == 0 ? 0u : (kSignPositive | closest_bit);
      if ((m & required) != required) continue;
      interp_abs[r] += std::abs(samples.distance[k] - d);
      ++interp_n[r];
      if (ge.norm() > 1e-9) {
        grad[r] += 1.0 - ge.normalized().dot(g);
        ++grad_n[r];
      }
    }
  }

  std::printf("viewpoints %s (%d generated)\n", viewpoints.c_str(), generated);
  std::printf("voxel %.3f m, noise %.3f m, %d views, %s TSDF, seed %llu, evaluation range [0, %.2f) m, %s closest-point mask\n",
              voxel, noise, views, projective ? "projective" : "non-projective", static_cast<unsigned long long>(seed),
              eval_range, loose ? "loose (voxel observed)" : "strict (voxel measured as surface)");
  std::printf("blocks %zu, memory %.1f MB, random points kept: %zu (Voxblox rule), %zu (strict)\n", grid.num_blocks(),
              map.memory_bytes() / 1048576.0, interp_n[0], interp_n[1]);
  std::printf("wall ms/frame: TSDF median %.1f mean %.1f | ESDF median %.1f mean %.1f max %.1f | publish median %.1f\n",
              median(tsdf_ms), mean(tsdf_ms), median(esdf_ms), mean(esdf_ms),
              *std::max_element(esdf_ms.begin(), esdf_ms.end()), median(publish_ms));
  std::printf("CPU ms/frame:  TSDF median %.1f mean %.1f | ESDF median %.1f mean %.1f max %.1f | publish median %.1f\n",
              median(tsdf_cpu), mean(tsdf_cpu), median(esdf_cpu), mean(esdf_cpu),
              *std::max_element(esdf_cpu.begin(), esdf_cpu.end()), median(publish_cpu));

  const bench::ErrorSummary all = sets[0].summary();
  std::printf("\nVoxels kept by each mask (error = published voxel value - true distance; unreached voxels count):\n");
  std::printf("| configuration | mask | voxels | MAE mm | RMSE mm | bias mm | p95 mm | max mm | unreached | share of sum e^2 |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (int r = 0; r < kRows; ++r) print_summary_row(label, rows[r].name, sets[r].summary(), all.sum_sq);

  if (classify) {
    std::printf("\nVoxels of the Voxblox rule that the strict mask drops (%zu), by class:\n",
                sets[0].size() - sets[kRows - 1].size());
    std::printf("| configuration | class | voxels | MAE mm | RMSE mm | bias mm | p95 mm | max mm | unreached | share of sum e^2 |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    for (int k = 0; k < kClasses; ++k) print_summary_row(label, class_names[k], classes[k].summary(), all.sum_sq);
    std::printf("voxels whose true closest point lies above every camera origin (z > 3.5 m):");
    for (int k = 0; k < kClasses; ++k) std::printf(" %zu", class_closest_above[k]);
    std::printf(" (same class order)\n");
    std::printf("nearest primitive of each class (");
    for (std::size_t q = 0; q < prims.size(); ++q) std::printf("%s%s", q ? " / " : "", prims[q].type_name());
    std::printf("):\n");
    for (int k = 0; k < kClasses; ++k) {
      std::printf("  %-48s", class_names[k]);
      for (std::size_t q = 0; q < prims.size(); ++q) std::printf(" %8zu", class_by_primitive[k][q]);
      std::printf("\n");
    }
    // At a voxel centre the trilinear interpolant equals the voxel's value: check it.
    Points centres(3, static_cast<Eigen::Index>(extra_centres.size()));
    for (std::size_t k = 0; k < extra_centres.size(); ++k) centres.col(static_cast<Eigen::Index>(k)) = extra_centres[k];
    FieldSamples at_centres;
    snap->evaluate(centres, at_centres, false);
    double worst_diff = 0;
    for (std::size_t k = 0; k < extra_centres.size(); ++k)
      worst_diff = std::max(worst_diff, std::abs(at_centres.distance[static_cast<Eigen::Index>(k)] - extra_values[k]));
    std::printf("trilinear query at the %zu evaluated voxel centres vs the voxel values: max |difference| %.2g m\n",
                extra_centres.size(), worst_diff);
  }

  std::sort(worst.begin(), worst.end(), [](const Outlier& a, const Outlier& b) { return std::abs(a.error) > std::abs(b.error); });
  if (outliers > 0) std::printf("\n%zu evaluated voxels with |error| > 5 cm\n", worst.size());
  for (int k = 0; k < outliers && k < static_cast<int>(worst.size()); ++k) {
    const Outlier& o = worst[k];
    std::printf("  error %+.3f at [%.3f %.3f %.3f] true %.3f, site point [%.3f %.3f %.3f] (true distance there %+.3f), tsdf %+.3f, %s, closest point %s\n",
                o.error, o.centre.x(), o.centre.y(), o.centre.z(), o.truth, o.site.x(), o.site.y(), o.site.z(),
                o.site.allFinite() ? world.distance(o.site) : NAN, o.tsdf,
                (o.mask & kSignPositive) ? "estimate > 0" : "estimate <= 0",
                (o.mask & kClosestMeasured) ? "measured" : (o.mask & kClosestObserved) ? "passed by rays" : "unobserved");
  }

  // The summary rows: Voxblox rule first, the strict masks after it.
  const bench::ErrorSummary strict = sets[kRows - 1].summary();
  std::printf("\n| configuration | mask | voxels | ESDF CPU ms/frame (median) | TSDF CPU ms/frame (median) | MAE mm | RMSE mm | bias mm | p95 mm | interp MAE mm | grad 1-cos | unreached |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  const bench::ErrorSummary* summaries[2] = {&all, &strict};
  for (int r = 0; r < 2; ++r) {
    const bench::ErrorSummary& s = *summaries[r];
    std::printf("| %s | %s | %zu | %.1f | %.1f | %.1f | %.1f | %+.1f | %.1f | %.1f | %.4f | %.2f%% |\n", label.c_str(),
                r == 0 ? "Voxblox rule" : rows[kRows - 1].name, s.count, median(esdf_cpu), median(tsdf_cpu),
                1000 * s.mae, 1000 * s.rmse, 1000 * s.bias, 1000 * s.p95,
                1000 * interp_abs[r] / std::max<std::size_t>(1, interp_n[r]), grad[r] / std::max<std::size_t>(1, grad_n[r]),
                100.0 * s.unreached / std::max<std::size_t>(1, s.count));
  }
  return 0;
}
