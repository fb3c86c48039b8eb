#pragma once
// What the conformance checks (field_checks.cpp) probe a field with and how they count: probe
// points of the world, batched queries, and a tally of the failures per check.

#include "c3to/testing/field_conformance.hpp"

#include <string>
#include <unordered_set>
#include <vector>

namespace c3to::testing::detail {

/// "[x, y, z]" for messages.
std::string str(const Vec3& p);

FieldSamples query(const DistanceField& field, const Points& points, bool gradients);
Points to_points(const std::vector<Vec3>& v);

/// Uniform points in the region (fixed seed: every run probes the same points).
std::vector<Vec3> uniform_points(const Aabb& region, int n, unsigned seed);
/// Points of the region within `band` of a surface, on both sides.
std::vector<Vec3> near_surface_points(const ConformanceWorld& w, double band, int n, unsigned seed);
/// Points inside the solids.
std::vector<Vec3> inside_points(const ConformanceWorld& w, int n, unsigned seed);

/// How much nearer the nearest primitive is than the second nearest (infinite for one primitive).
double nearest_margin(const World& truth, const Vec3& p);

/// Whether the value at a point of this status is meant to describe the geometry there.
bool describes_geometry(PointStatus s, const FieldRequest& r);

/// Collects failures of one check; a check may fail on at most outlier_fraction of its points.
class Tally {
 public:
  Tally(std::string check, const FieldContract& c) : check_(std::move(check)), contract_(c) {}
  void pass() { ++checked_; }
  void fail(const std::string& detail) {
    ++checked_;
    ++failed_;
    if (examples_.size() < 5) examples_.push_back(detail);
  }
  /// Appends the violations: the failures beyond the allowance, and too few points checked.
  void report(Violations& out, const std::string& what) const;
  /// Only the failures beyond the allowance.
  void report_failures(Violations& out, const std::string& what) const;

 private:
  std::string check_;
  const FieldContract& contract_;
  int checked_ = 0, failed_ = 0;
  std::vector<std::string> examples_;
};

/// Cells (0.1 m) that a ray of any scan passed within 0.3 m of, over the region grown by 1 m.
class SeenCells {
 public:
  explicit SeenCells(const ConformanceWorld& w);
  bool seen(const Vec3& p) const { return cells_.count(pack(cell(p))) != 0; }

 private:
  Eigen::Vector3i cell(const Vec3& p) const { return ((p - box_.min) / 0.1).array().floor().cast<int>(); }
  static long long pack(const Eigen::Vector3i& c) {
    return (long long)(c.x() + 4096) | ((long long)(c.y() + 4096) << 13) | ((long long)(c.z() + 4096) << 26);
  }
  static Eigen::Vector3i unpack(long long k) {
    return Eigen::Vector3i(int(k & 8191) - 4096, int((k >> 13) & 8191) - 4096, int((k >> 26) & 8191) - 4096);
  }
  void mark(const Vec3& p) {
    if (box_.contains(p)) cells_.insert(pack(cell(p)));
  }
  Aabb box_;
  std::unordered_set<long long> cells_;
};

}  // namespace c3to::testing::detail
