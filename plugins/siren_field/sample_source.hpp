#pragma once
// What the trainer learns from: the scans seen so far (the observed box and a reservoir of
// surface points) and the samples of one training step drawn from them — local samples along
// this round's rays, global samples from the teacher's snapshot.

#include "training_samples.hpp"

#include <c3to/distance_field.hpp>

#include <deque>
#include <random>
#include <vector>

namespace c3to::siren {

/// One integrated cloud, after the range checks.
struct Scan {
  std::vector<Vec3> hits;  ///< finite points within max_range
  Pose sensor;
  PointCloud cloud;        ///< as given, for the teacher
  PointCloud free_ray_ends;  ///< the scan's rays that returned nothing, as given, for the teacher
};

class SampleSource {
 public:
  /// `surface_memory` caps the reservoir of surface points; `recent_surface_fraction` of the
  /// near-surface teacher samples are drawn around the hits of the round being trained (what the
  /// latest scans changed), the rest from the reservoir of all scans.
  SampleSource(const RaySampleOptions& rays, const TeacherSampleOptions& teacher, std::size_t surface_memory,
               double recent_surface_fraction, std::uint64_t seed);

  /// Grows the observed box by the scan's sensor position and hits and remembers its hits
  /// (uniform reservoir sampling once the memory is full).
  void add_scan(const Scan& scan);

  /// Makes `scans` the round's: their kd-trees are built here, once for all steps of the round.
  void begin_round(const std::deque<Scan>& scans);

  /// The samples of one step: `rays` rays shared among the round's scans and, with a teacher,
  /// global samples over the observed box clipped to the teacher's bounds.
  TrainingSet draw(const DistanceField* teacher);

  const Aabb& observed() const { return observed_; }
  std::size_t surface_points() const { return surface_.size(); }

 private:
  RaySampleOptions rays_;
  TeacherSampleOptions teacher_;
  std::size_t surface_memory_;
  double recent_fraction_;
  std::mt19937_64 rng_;
  Aabb observed_;
  std::vector<Vec3> surface_;
  std::size_t surface_seen_ = 0;
  std::vector<ScanPoints> round_;       // this round's scans
  std::vector<Vec3> round_origins_;     // their sensor positions
  std::vector<Vec3> round_hits_;        // all their hits, for the focused surface samples
};

}  // namespace c3to::siren
