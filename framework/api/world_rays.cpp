// Exact ray casting into a world of primitives: each solid is entered in closed form, the first
// entry into the union is the hit.

#include "c3to/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace c3to {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The parameter interval [lo, hi] of the ray inside one convex solid (lo > hi: never inside).
struct Interval {
  double lo = -kInf;
  double hi = kInf;
  void clip(double a, double b) {
    lo = std::max(lo, a);
    hi = std::min(hi, b);
  }
  bool empty() const { return lo > hi; }
};

/// Narrows `iv` to the ray parameters where |o + t d - c| <= h along one axis (a slab).
void clip_slab(Interval& iv, double o, double d, double c, double h) {
  if (std::abs(d) < 1e-300) {
    if (std::abs(o - c) > h) iv.clip(kInf, -kInf);
    return;
  }
  double t1 = (c - h - o) / d;
  double t2 = (c + h - o) / d;
  if (t1 > t2) std::swap(t1, t2);
  iv.clip(t1, t2);
}

/// Narrows `iv` to where |(o + t d) - c|^2 <= r^2 over the given coordinates (a ball or disc).
template <int Dims>
void clip_round(Interval& iv, const Vec3& o, const Vec3& d, const Vec3& c, double r) {
  const Eigen::Matrix<double, Dims, 1> oc = (o - c).head<Dims>();
  const Eigen::Matrix<double, Dims, 1> dd = d.head<Dims>();
  const double a = dd.squaredNorm();
  const double b = oc.dot(dd);
  const double cc = oc.squaredNorm() - r * r;
  if (a < 1e-300) {
    if (cc > 0.0) iv.clip(kInf, -kInf);
    return;
  }
  const double disc = b * b - a * cc;
  if (disc < 0.0) {
    iv.clip(kInf, -kInf);
    return;
  }
  const double s = std::sqrt(disc);
  iv.clip((-b - s) / a, (-b + s) / a);
}

Interval inside_interval(const Primitive& p, const Vec3& o, const Vec3& d) {
  Interval iv;
  switch (p.type) {
    case Primitive::Type::kSphere:
      clip_round<3>(iv, o, d, p.centre, p.radius);
      break;
    case Primitive::Type::kBox:
      for (int a = 0; a < 3; ++a) clip_slab(iv, o[a], d[a], p.centre[a], 0.5 * p.size[a]);
      break;
    case Primitive::Type::kCylinder:
      clip_round<2>(iv, o, d, p.centre, p.radius);
      clip_slab(iv, o.z(), d.z(), p.centre.z(), 0.5 * p.height);
      break;
    case Primitive::Type::kPlane: {
      // Solid where normal . (x - point) <= 0.
      const double f0 = p.normal.dot(o - p.centre);
      const double fd = p.normal.dot(d);
      if (std::abs(fd) < 1e-300) {
        if (f0 > 0.0) iv.clip(kInf, -kInf);
      } else if (fd < 0.0) {
        iv.clip(-f0 / fd, kInf);
      } else {
        iv.clip(-kInf, -f0 / fd);
      }
      break;
    }
  }
  return iv;
}

}  // namespace

bool cast_ray(const World& world, const Vec3& origin, const Vec3& direction, double max_range, double* range) {
  double best = kInf;
  for (const Primitive& p : world.primitives()) {
    const Interval iv = inside_interval(p, origin, direction);
    if (iv.empty() || iv.hi < 0.0) continue;
    best = std::min(best, std::max(iv.lo, 0.0));
  }
  if (best > max_range) return false;
  *range = best;
  return true;
}

}  // namespace c3to
