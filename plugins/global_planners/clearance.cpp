#include "clearance.hpp"

#include <algorithm>

namespace c3to::global_planners {

bool SegmentChecker::sample(const Vec3& p, double* distance, PointStatus* status) const {
  ts_.assign(1, 0.0);
  query(p, p, ts_);
  *distance = samples_.distance[0];
  *status = samples_.status[0];
  return status_passable(*status, unknown_is_free_) && *distance >= required_;
}

void SegmentChecker::query(const Vec3& a, const Vec3& b, const std::vector<double>& ts) const {
  // One batch per call: the callers gather every point of a bisection level first.
  const auto n = static_cast<Eigen::Index>(ts.size());
  points_.resize(3, n);
  for (Eigen::Index k = 0; k < n; ++k) points_.col(k) = a + ts[static_cast<std::size_t>(k)] * (b - a);
  field_->evaluate(points_, samples_, false);
  field_points_ += ts.size();
}

bool SegmentChecker::check(const Vec3& a, const Vec3& b, std::vector<Piece>& pieces, Narrowest* narrowest) const {
  if (pieces.empty()) return true;
  const auto at = [&](double t) -> Vec3 { return a + t * (b - a); };
  const double length = (b - a).norm();
  std::vector<double>& ts = ts_;
  ts.clear();
  // A queried point that is itself too close, or not passable, rejects the segment at once.
  const auto accept = [&](std::size_t k, double t) {
    const double d = samples_.distance[static_cast<Eigen::Index>(k)];
    const PointStatus s = samples_.status[k];
    if (!status_passable(s, unknown_is_free_)) {
      narrowest->take(-std::numeric_limits<double>::infinity(), at(t), s);
      return false;
    }
    if (d < required_) {
      narrowest->take(d, at(t), s);
      return false;
    }
    return true;
  };

  // The ends of the pieces nobody has sampled yet, in one batch.
  for (const Piece& p : pieces) {
    if (!p.known0) ts.push_back(p.t0);
    if (!p.known1) ts.push_back(p.t1);
  }
  if (!ts.empty()) {
    query(a, b, ts);
    std::size_t k = 0;
    for (Piece& p : pieces) {
      if (!p.known0) {
        if (!accept(k, p.t0)) return false;
        p.d0 = samples_.distance[static_cast<Eigen::Index>(k++)];
      }
      if (!p.known1) {
        if (!accept(k, p.t1)) return false;
        p.d1 = samples_.distance[static_cast<Eigen::Index>(k++)];
      }
    }
  }

  // Bisection, one batch of midpoints per level.
  std::vector<Piece>& open = pieces;
  std::vector<Piece>& split = split_;
  while (!open.empty()) {
    split.clear();
    ts.clear();
    for (const Piece& p : open) {
      const double l = (p.t1 - p.t0) * length;
      if (0.5 * (p.d0 + p.d1 - l) >= required_) continue;  // proven by the Lipschitz bound
      if (l <= spacing_) {
        // Inconclusive at the finest spacing: an end is closer than required + spacing / 2.
        if (p.d0 <= p.d1) {
          narrowest->take(p.d0, at(p.t0), PointStatus::kObserved);
        } else {
          narrowest->take(p.d1, at(p.t1), PointStatus::kObserved);
        }
        return false;
      }
      split.push_back(p);
      ts.push_back(0.5 * (p.t0 + p.t1));
    }
    if (split.empty()) return true;
    query(a, b, ts);
    open.clear();
    for (std::size_t k = 0; k < split.size(); ++k) {
      if (!accept(k, ts[k])) return false;
      const double dm = samples_.distance[static_cast<Eigen::Index>(k)];
      const Piece& p = split[k];
      open.push_back(Piece{p.t0, ts[k], p.d0, dm, true, true});
      open.push_back(Piece{ts[k], p.t1, dm, p.d1, true, true});
    }
  }
  return true;
}

}  // namespace c3to::global_planners
