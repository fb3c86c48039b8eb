#include "probes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

namespace c3to::testing::detail {

std::string str(const Vec3& p) {
  std::ostringstream s;
  s << "[" << p.x() << ", " << p.y() << ", " << p.z() << "]";
  return s.str();
}

FieldSamples query(const DistanceField& field, const Points& points, bool gradients) {
  FieldSamples s;
  field.evaluate(points, s, gradients);
  return s;
}

Points to_points(const std::vector<Vec3>& v) {
  Points p(3, static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) p.col(static_cast<Eigen::Index>(i)) = v[i];
  return p;
}

std::vector<Vec3> uniform_points(const Aabb& region, int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::vector<Vec3> out;
  out.reserve(std::size_t(n));
  for (int i = 0; i < n; ++i) {
    Vec3 p;
    for (int a = 0; a < 3; ++a) p[a] = std::uniform_real_distribution<double>(region.min[a], region.max[a])(rng);
    out.push_back(p);
  }
  return out;
}

std::vector<Vec3> near_surface_points(const ConformanceWorld& w, double band, int n, unsigned seed) {
  std::vector<Vec3> out;
  for (const Vec3& p : uniform_points(w.region, 40 * n, seed)) {
    if (std::abs(w.truth.distance(p)) <= band) out.push_back(p);
    if (int(out.size()) == n) break;
  }
  return out;
}

std::vector<Vec3> inside_points(const ConformanceWorld& w, int n, unsigned seed) {
  std::vector<Vec3> out;
  for (const Vec3& p : uniform_points(w.region, 200 * n, seed)) {
    if (w.truth.distance(p) < 0.0) out.push_back(p);
    if (int(out.size()) == n) break;
  }
  return out;
}

double nearest_margin(const World& truth, const Vec3& p) {
  double first = std::numeric_limits<double>::infinity(), second = first;
  for (const Primitive& q : truth.primitives()) {
    const double d = q.distance(p);
    if (d < first) {
      second = first;
      first = d;
    } else if (d < second) {
      second = d;
    }
  }
  return second - first;
}

bool describes_geometry(PointStatus s, const FieldRequest& r) {
  return s == PointStatus::kObserved || (s == PointStatus::kUnknown && r.unknown_space == "occupied");
}

void Tally::report(Violations& out, const std::string& what) const {
  if (checked_ < contract_.min_checked) {
    out.push_back({check_, "only " + std::to_string(checked_) + " " + what + " to check (at least " +
                               std::to_string(contract_.min_checked) + " needed)"});
  }
  report_failures(out, what);
}

void Tally::report_failures(Violations& out, const std::string& what) const {
  if (failed_ > contract_.outlier_fraction * double(checked_)) {
    for (const std::string& e : examples_) {
      out.push_back({check_, e + " (" + std::to_string(failed_) + " of " + std::to_string(checked_) + " " + what +
                                 " failed)"});
    }
  }
}

SeenCells::SeenCells(const ConformanceWorld& w) {
  box_ = w.region;
  box_.min.array() -= 1.0;
  box_.max.array() += 1.0;
  for (const auto* list : {&w.scans, &w.extra_scans})
    for (const SensorScan& scan : *list) {
      const Vec3 o = scan.sensor.position;
      for (const Vec3& hit : scan.cloud.points) {
        const Vec3 ray = hit - o;
        const double length = ray.norm() + 0.3;  // past the hit: a TSDF's truncation band
        const Vec3 dir = ray / std::max(ray.norm(), 1e-9);
        for (double t = 0.0; t <= length; t += 0.05) mark(o + t * dir);
      }
    }
  // Dilate by 3 cells: "seen" means some ray came within about 0.3 m.
  std::unordered_set<long long> grown;
  for (long long k : cells_) {
    const Eigen::Vector3i c = unpack(k);
    for (int dx = -3; dx <= 3; ++dx)
      for (int dy = -3; dy <= 3; ++dy)
        for (int dz = -3; dz <= 3; ++dz) grown.insert(pack(c + Eigen::Vector3i(dx, dy, dz)));
  }
  cells_.swap(grown);
}

}  // namespace c3to::testing::detail
