#pragma once
// A distance field against the exact ground truth on a regular grid (the accuracy mode's
// measurement), after Voxblox's simulation_eval: the points the field reports as observed whose
// true signed distance is in [0, range), whatever the sign of the estimate; and, so that fields
// are compared on the same points, the points a mapping ray passed through, whatever each field
// reports there.

#include "c3to/bench.hpp"
#include "c3to/distance_field.hpp"
#include "c3to/ground_truth.hpp"
#include "c3to/sensor_sim.hpp"

#include <cstdint>
#include <limits>
#include <vector>

namespace c3to::bench {

/// Accuracy grids above this many points are refused when the bench file is read: a world
/// with a plane is 100 m wide (World::bounds), 8e9 points at 5 cm.
constexpr double kMaxAccuracyGridPoints = 2e8;

/// The centres of the whole voxels of edge `resolution` that fit in `box`, centred in it (at
/// least one per axis).
struct EvaluationGrid {
  Vec3 first = Vec3::Zero();   ///< the centre of the lowest corner's voxel
  double resolution = 0.05;
  std::int64_t nx = 0, ny = 0, nz = 0;

  std::int64_t size() const { return nx * ny * nz; }
  /// x varies fastest.
  Vec3 point(std::int64_t index) const;
  /// The index of the voxel holding `p`, or -1 outside the grid.
  std::int64_t index_of(const Vec3& p) const;
};

EvaluationGrid evaluation_grid(const Aabb& box, double resolution);

/// Per grid point (EvaluationGrid index): whether a ray of `scans` passed through its voxel on the
/// way from the sensor to a hit, the hit's voxel included (rays without a hit are not in a
/// scan's cloud). Sampled every half voxel along each ray. The same for every field built from
/// those scans, so errors over it compare fields on the same points.
std::vector<bool> ray_swept_points(const EvaluationGrid& grid, const std::vector<SensorScan>& scans);
/// The window of spec.accuracy_window centred on the scenario's start, else spec.accuracy_box,
/// else the ground truth's bounds.
Aabb evaluation_box(const BenchSpec& spec, const Scenario& scenario);

/// Errors (field - truth) of one mask of grid points.
struct ErrorStats {
  std::int64_t points = 0;
  double mae = std::numeric_limits<double>::quiet_NaN();   ///< mean |error|, metres
  double rmse = std::numeric_limits<double>::quiet_NaN();
  double bias = std::numeric_limits<double>::quiet_NaN();  ///< mean error: > 0 reads too far from surfaces
  double p95 = std::numeric_limits<double>::quiet_NaN();   ///< 95th percentile of |error| (nearest rank)
  double max = std::numeric_limits<double>::quiet_NaN();   ///< largest |error|
};

struct FieldAccuracy {
  std::int64_t grid_points = 0;
  std::int64_t in_range_points = 0;  ///< true distance in [0, range), observed or not
  ErrorStats observed;               ///< and observed by the field (the default mask)
  ErrorStats strict;                 ///< and observed with an estimate > 0
  ErrorStats swept;                  ///< in range and swept by a mapping ray, whatever the field's status
};

/// `swept`: ray_swept_points of the grid, or empty (then FieldAccuracy::swept stays empty).
FieldAccuracy measure_field_accuracy(const DistanceField& field, const GroundTruth& truth, const EvaluationGrid& grid,
                                     double range, const std::vector<bool>& swept = {});

}  // namespace c3to::bench
