#pragma once
// Training samples of one round (HIO-SDF's two sources):
//  - local samples along LiDAR rays, targets from the nearest cloud point (nanoflann kd-tree);
//  - global samples from the teacher field over the observed region: near-surface points
//    (cloud points jittered) and uniform free-space points.

#include "siren_trainer.hpp"

#include <c3to/distance_field.hpp>

#include <memory>
#include <random>
#include <vector>

namespace c3to::siren {

struct RaySampleOptions {
  int rays = 1000;            ///< rays drawn per cloud (all of them when the cloud is smaller)
  int points_per_ray = 20;    ///< stratified over [0, hit + extension]
  double extension = 0.2;     ///< metres sampled behind the hit (negative distance there)
  double truncation = 0.2;    ///< targets above this become free-space bounds, not exact targets
};

/// The points of one scan and a kd-tree over them (nanoflann), built once per scan and queried
/// by every step of a round.
class ScanPoints {
 public:
  explicit ScanPoints(std::vector<Vec3> hits);
  ~ScanPoints();
  ScanPoints(ScanPoints&&) noexcept;
  const std::vector<Vec3>& hits() const;
  /// Distance from `p` to the nearest hit (hits must not be empty).
  double nearest_distance(const Vec3& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Appends samples along rays from `origin` to points of `scan`: the target is the distance
/// to the nearest point of the scan, negative behind the hit. Samples whose target exceeds the
/// truncation are appended as free-space bounds instead.
void add_ray_samples(const ScanPoints& scan, const Vec3& origin, const RaySampleOptions& options, std::mt19937_64& rng,
                     TrainingSet& set);

struct TeacherSampleOptions {
  int surface_samples = 4000;   ///< cloud points jittered by surface_noise
  int free_samples = 12000;     ///< uniform over the observed region
  double surface_noise = 0.1;   ///< standard deviation (metres) of the jitter
  /// Share of free_samples drawn in the window round the round's sensor positions (their box
  /// grown by window_half_size on every side) instead of over the whole observed region: where
  /// the planner's local window queries the field.
  double window_free_fraction = 0.0;
  double window_half_size = 3.0;  ///< metres
};

/// Appends exact samples from `teacher` (points it reports as observed): near-surface points
/// around `surface` and uniform points in `region`.
void add_teacher_samples(const DistanceField& teacher, const Aabb& region, const std::vector<Vec3>& surface,
                         const TeacherSampleOptions& options, std::mt19937_64& rng, TrainingSet& set);

}  // namespace c3to::siren
