#include "bench/field_accuracy.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace c3to::bench {

namespace {

// Grid points per batch of truth and field queries.
constexpr std::int64_t kChunk = 1 << 16;

// Sums of one mask; |errors| are kept as floats for the percentile (half the memory of a
// 2e8-point grid, and far finer than the millimetres reported).
struct Accumulator {
  double sum = 0.0, sum_abs = 0.0, sum_squares = 0.0, max_abs = 0.0;
  std::vector<float> abs_errors;

  void add(double error) {
    const double a = std::abs(error);
    sum += error;
    sum_abs += a;
    sum_squares += error * error;
    max_abs = std::max(max_abs, a);
    abs_errors.push_back(static_cast<float>(a));
  }

  ErrorStats stats() {
    ErrorStats s;
    s.points = static_cast<std::int64_t>(abs_errors.size());
    if (s.points == 0) return s;
    const double n = static_cast<double>(s.points);
    s.mae = sum_abs / n;
    s.rmse = std::sqrt(sum_squares / n);
    s.bias = sum / n;
    s.max = max_abs;
    const auto rank = static_cast<std::size_t>(std::ceil(0.95 * n)) - 1;
    std::nth_element(abs_errors.begin(), abs_errors.begin() + static_cast<std::ptrdiff_t>(rank), abs_errors.end());
    s.p95 = abs_errors[rank];
    return s;
  }
};

}  // namespace

Vec3 EvaluationGrid::point(std::int64_t index) const {
  const std::int64_t x = index % nx, y = (index / nx) % ny, z = index / (nx * ny);
  return first + resolution * Vec3(static_cast<double>(x), static_cast<double>(y), static_cast<double>(z));
}

std::int64_t EvaluationGrid::index_of(const Vec3& p) const {
  const Vec3 corner = first - Vec3::Constant(0.5 * resolution);  // the lowest voxel's lower corner
  const Eigen::Array3d cell = ((p - corner) / resolution).array().floor();
  if ((cell < 0.0).any() || cell.x() >= static_cast<double>(nx) || cell.y() >= static_cast<double>(ny) ||
      cell.z() >= static_cast<double>(nz)) {
    return -1;
  }
  const auto x = static_cast<std::int64_t>(cell.x()), y = static_cast<std::int64_t>(cell.y()),
             z = static_cast<std::int64_t>(cell.z());
  return x + nx * (y + ny * z);
}

EvaluationGrid evaluation_grid(const Aabb& box, double resolution) {
  EvaluationGrid grid;
  grid.resolution = resolution;
  const Vec3 size = box.size();
  // A tolerance so that an extent that is a whole number of voxels in decimal is one in binary.
  auto count = [&](double extent) { return std::max<std::int64_t>(1, static_cast<std::int64_t>(std::floor(extent / resolution + 1e-6))); };
  grid.nx = count(size.x());
  grid.ny = count(size.y());
  grid.nz = count(size.z());
  const Vec3 covered = resolution * Vec3(static_cast<double>(grid.nx), static_cast<double>(grid.ny), static_cast<double>(grid.nz));
  grid.first = box.min + 0.5 * (size - covered) + Vec3::Constant(0.5 * resolution);
  return grid;
}

std::vector<bool> ray_swept_points(const EvaluationGrid& grid, const std::vector<SensorScan>& scans) {
  std::vector<bool> swept(static_cast<std::size_t>(grid.size()), false);
  for (const SensorScan& scan : scans) {
    const Vec3 origin = scan.sensor.position;
    for (const Vec3& hit : scan.cloud.points) {
      const double length = (hit - origin).norm();
      const int steps = std::max(1, static_cast<int>(std::ceil(length / (0.5 * grid.resolution))));
      for (int k = 0; k <= steps; ++k) {
        const std::int64_t index = grid.index_of(origin + (hit - origin) * (static_cast<double>(k) / steps));
        if (index >= 0) swept[static_cast<std::size_t>(index)] = true;
      }
    }
  }
  return swept;
}

Aabb evaluation_box(const BenchSpec& spec, const Scenario& scenario) {
  if (!spec.accuracy_window.isZero()) return Aabb::from_centre(scenario.start, spec.accuracy_window);
  return spec.accuracy_box.empty() ? scenario.truth()->bounds() : spec.accuracy_box;
}

FieldAccuracy measure_field_accuracy(const DistanceField& field, const GroundTruth& truth, const EvaluationGrid& grid,
                                     double range, const std::vector<bool>& swept) {
  FieldAccuracy result;
  result.grid_points = grid.size();
  Accumulator observed, strict, swept_errors;
  // In chunks: the truth first, so that the field is queried only where the mask may keep a point.
  Points points(3, kChunk), in_range(3, kChunk);
  Eigen::VectorXd true_distance, kept_truth(kChunk);
  std::vector<std::int64_t> kept_index(kChunk);
  FieldSamples estimate;
  for (std::int64_t begin = 0; begin < grid.size(); begin += kChunk) {
    const std::int64_t n = std::min(kChunk, grid.size() - begin);
    points.resize(3, n);
    for (std::int64_t i = 0; i < n; ++i) points.col(i) = grid.point(begin + i);
    truth.distance(points, true_distance);
    Eigen::Index kept = 0;
    in_range.resize(3, n);
    for (std::int64_t i = 0; i < n; ++i) {
      if (!(true_distance[i] >= 0.0 && true_distance[i] < range)) continue;
      in_range.col(kept) = points.col(i);
      kept_truth[kept] = true_distance[i];
      kept_index[static_cast<std::size_t>(kept)] = begin + i;
      ++kept;
    }
    result.in_range_points += kept;
    if (kept == 0) continue;
    in_range.conservativeResize(3, kept);
    field.evaluate(in_range, estimate, false);
    for (Eigen::Index i = 0; i < kept; ++i) {
      const double error = estimate.distance[i] - kept_truth[i];
      if (!swept.empty() && swept[static_cast<std::size_t>(kept_index[static_cast<std::size_t>(i)])]) swept_errors.add(error);
      if (estimate.status[static_cast<std::size_t>(i)] != PointStatus::kObserved) continue;
      observed.add(error);
      if (estimate.distance[i] > 0.0) strict.add(error);
    }
  }
  result.observed = observed.stats();
  result.strict = strict.stats();
  result.swept = swept_errors.stats();
  return result;
}

}  // namespace c3to::bench
