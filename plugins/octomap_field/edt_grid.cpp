#include "edt_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace c3to::octomap_field {

Aabb EdtGridLayout::bounds() const {
  const Vec3 half = Vec3::Constant(0.5 * resolution);
  const Vec3 first = first_centre();
  return Aabb{first - half, first + (size.cast<double>().array() - 1.0).matrix() * resolution + half};
}

EdtGrid::EdtGrid(EdtGridLayout layout, std::vector<float> distance, std::vector<std::uint8_t> known,
                 std::vector<NearestObstacle> nearest, UnknownPolicy policy, double unknown_distance,
                 double unknown_margin, double unknown_max_distance, double saturated_distance,
                 std::uint64_t revision, std::string description)
    : layout_(layout),
      bounds_(layout.bounds()),
      distance_(std::move(distance)),
      known_(std::move(known)),
      nearest_(std::move(nearest)),
      policy_(policy),
      unknown_distance_(unknown_distance),
      unknown_margin_(unknown_margin),
      unknown_max_distance_(unknown_max_distance),
      saturated_distance_(saturated_distance),
      revision_(revision),
      description_(std::move(description)) {}

double EdtGrid::outside_distance(const Vec3& p, Vec3* gradient) const {
  const double half = 0.5 * layout_.resolution;
  gradient->setZero();
  switch (policy_) {
    case UnknownPolicy::kOccupied: {
      // Unobserved space is solid: deeper inside it the farther from the box, so that the
      // gradient points back into the box.
      if (!p.allFinite()) return -half;
      const Vec3 nearest = p.cwiseMax(bounds_.min).cwiseMin(bounds_.max);
      const Vec3 back = nearest - p;
      const double d = back.norm();
      if (d > 0.0) *gradient = back / d;
      return -half - d;
    }
    case UnknownPolicy::kFree: return std::min(saturated_distance_ - unknown_margin_, unknown_max_distance_);
    case UnknownPolicy::kFixed: return unknown_distance_;
  }
  return -half;
}

double EdtGrid::distance_to_corner_obstacles(const Vec3& p, const std::size_t (&corner)[8],
                                             const Eigen::Vector3i (&cell)[8], Vec3* gradient) const {
  const double res = layout_.resolution;
  double best = std::numeric_limits<double>::infinity();
  gradient->setZero();
  for (int k = 0; k < 8; ++k) {
    const NearestObstacle& o = nearest_[corner[k]];
    if (!o.valid()) {
      if (distance_[corner[k]] < best) {
        best = distance_[corner[k]];
        gradient->setZero();
      }
      continue;
    }
    const Eigen::Vector3i voxel = layout_.first_voxel + cell[k] + Eigen::Vector3i(o.dx, o.dy, o.dz);
    const Vec3 lo = voxel.cast<double>() * res;
    const Vec3 away = p - p.cwiseMax(lo).cwiseMin((lo.array() + res).matrix());
    const double d = away.norm();
    if (d < best) {
      best = d;
      *gradient = d > 0.0 ? Vec3(away / d) : Vec3::Zero();
    }
  }
  return best;
}

void EdtGrid::evaluate_batch(const Points& points, FieldSamples& out, bool with_gradients) const {
  const double inv_res = 1.0 / layout_.resolution;
  const Eigen::Vector3i& n = layout_.size;
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const Vec3 p = points.col(i);
    if (with_gradients) out.gradient.col(i).setZero();
    if (!p.allFinite() || !bounds_.contains(p)) {
      Vec3 g;
      out.distance[i] = outside_distance(p, &g);
      if (with_gradients) out.gradient.col(i) = g;
      out.status[i] = PointStatus::kOutside;
      continue;
    }
    int cell[3], i0[3], i1[3];
    double t[3];
    bool clamped[3];
    for (int a = 0; a < 3; ++a) {
      // The voxel holding p, as OctoMap's coordToKey() finds it (see EdtGridLayout).
      const double v = std::floor(p[a] * inv_res);
      cell[a] = static_cast<int>(std::clamp(v - layout_.first_voxel[a], 0.0, double(n[a] - 1)));
      // Continuous cell coordinate: integer values at cell centres.
      const double u = p[a] * inv_res - (layout_.first_voxel[a] + 0.5);
      // Between the outermost cell centres and the grid's faces the value is held constant.
      i0[a] = static_cast<int>(std::clamp(std::floor(u), 0.0, double(std::max(n[a] - 2, 0))));
      i1[a] = std::min(i0[a] + 1, n[a] - 1);
      const double frac = u - i0[a];
      clamped[a] = frac < 0.0 || frac > 1.0 || n[a] == 1;
      t[a] = n[a] == 1 ? 0.0 : std::clamp(frac, 0.0, 1.0);
    }
    const bool known = known_[layout_.index(cell[0], cell[1], cell[2])] != 0;
    out.status[i] = known ? PointStatus::kObserved : PointStatus::kUnknown;
    if (!known && policy_ == UnknownPolicy::kFixed) {
      out.distance[i] = unknown_distance_;
      continue;
    }
    std::size_t corner[8];
    Eigen::Vector3i corner_cell[8];
    for (int k = 0; k < 8; ++k) {
      corner_cell[k] = Eigen::Vector3i(k & 1 ? i1[0] : i0[0], k & 2 ? i1[1] : i0[1], k & 4 ? i1[2] : i0[2]);
      corner[k] = layout_.index(corner_cell[k].x(), corner_cell[k].y(), corner_cell[k].z());
    }
    // Outside the obstacles every corner reads the point's own distance to the nearest obstacle
    // box (see the header); inside one (distance 0) the corners' own distances.
    Vec3 exact_gradient = Vec3::Zero();
    const double exact = nearest_.empty() ? 0.0 : distance_to_corner_obstacles(p, corner, corner_cell, &exact_gradient);
    const bool use_exact = exact > 0.0;
    // Under kFree unknown corners read less the margin and at most the ceiling, corner by corner:
    // continuous across the border between observed and unseen cells.
    const bool free_unknown = policy_ == UnknownPolicy::kFree;
    double v[2][2][2];
    double exact_weight = 0.0;  // the interpolation weight of the corners whose value follows `exact`
    for (int k = 0; k < 8; ++k) {
      const int a = k & 1, b = (k >> 1) & 1, c = (k >> 2) & 1;
      const double base = use_exact ? exact : double(distance_[corner[k]]);
      const bool unknown_free = free_unknown && !known_[corner[k]];
      const bool capped = unknown_free && base - unknown_margin_ > unknown_max_distance_;
      v[a][b][c] = capped ? unknown_max_distance_ : unknown_free ? base - unknown_margin_ : base;
      if (!capped) exact_weight += (a ? t[0] : 1.0 - t[0]) * (b ? t[1] : 1.0 - t[1]) * (c ? t[2] : 1.0 - t[2]);
    }
    // Interpolate along x, then y, then z; the gradient is the exact derivative of this
    // trilinear polynomial (zero along an axis where the position was held constant), plus,
    // where the corners follow the exact distance, its gradient in their share.
    double vx[2][2], dvx[2][2];
    for (int b = 0; b < 2; ++b)
      for (int c = 0; c < 2; ++c) {
        vx[b][c] = v[0][b][c] + t[0] * (v[1][b][c] - v[0][b][c]);
        dvx[b][c] = v[1][b][c] - v[0][b][c];
      }
    double vxy[2], dx_xy[2], dy_xy[2];
    for (int c = 0; c < 2; ++c) {
      vxy[c] = vx[0][c] + t[1] * (vx[1][c] - vx[0][c]);
      dx_xy[c] = dvx[0][c] + t[1] * (dvx[1][c] - dvx[0][c]);
      dy_xy[c] = vx[1][c] - vx[0][c];
    }
    out.distance[i] = vxy[0] + t[2] * (vxy[1] - vxy[0]);
    if (with_gradients) {
      const double gx = dx_xy[0] + t[2] * (dx_xy[1] - dx_xy[0]);
      const double gy = dy_xy[0] + t[2] * (dy_xy[1] - dy_xy[0]);
      const double gz = vxy[1] - vxy[0];
      out.gradient.col(i) << (clamped[0] ? 0.0 : gx * inv_res), (clamped[1] ? 0.0 : gy * inv_res),
          (clamped[2] ? 0.0 : gz * inv_res);
      if (use_exact) out.gradient.col(i) += exact_weight * exact_gradient;
    }
  }
}

}  // namespace c3to::octomap_field
