#include "observed_cells.hpp"

#include <c3to/error.hpp>

#include <algorithm>
#include <cmath>

namespace c3to::siren {

namespace {
constexpr double kMaxCells = 5e7;  // 50 MB of flags
}  // namespace

std::shared_ptr<const ObservedCells> ObservedCells::of_teacher(const DistanceField& teacher, const Aabb& box, double cell) {
  auto cells = std::make_shared<ObservedCells>();
  if (box.empty()) return cells;
  cells->min_ = box.min;
  cells->cell_ = cell;
  auto count = [&](double extent) { return std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(extent / cell))); };
  cells->nx_ = count(box.size().x());
  cells->ny_ = count(box.size().y());
  cells->nz_ = count(box.size().z());
  const double total = static_cast<double>(cells->nx_) * static_cast<double>(cells->ny_) * static_cast<double>(cells->nz_);
  if (total > kMaxCells) {
    throw Error("teacher_observed_cell " + std::to_string(cell) + " m would need " + std::to_string(total) +
                " cells over the observed box (at most " + std::to_string(kMaxCells) + "); use a larger cell");
  }
  cells->bits_.assign(static_cast<std::size_t>(cells->nx_ * cells->ny_ * cells->nz_), 0);
  // One batch per z layer: the teacher's query, not this loop, is the cost.
  Points centres(3, cells->nx_ * cells->ny_);
  FieldSamples s;
  for (std::int64_t z = 0; z < cells->nz_; ++z) {
    for (std::int64_t y = 0; y < cells->ny_; ++y)
      for (std::int64_t x = 0; x < cells->nx_; ++x)
        centres.col(x + cells->nx_ * y) =
            box.min + cell * Vec3(static_cast<double>(x) + 0.5, static_cast<double>(y) + 0.5, static_cast<double>(z) + 0.5);
    teacher.evaluate(centres, s, false);
    for (Eigen::Index i = 0; i < centres.cols(); ++i) {
      if (s.status[static_cast<std::size_t>(i)] != PointStatus::kObserved) continue;
      cells->bits_[static_cast<std::size_t>(i + centres.cols() * z)] = 1;
      ++cells->observed_count_;
    }
  }
  return cells;
}

bool ObservedCells::observed(const Vec3& p) const {
  if (bits_.empty()) return false;
  const Vec3 q = (p - min_) / cell_;
  const Eigen::Array3d counts(static_cast<double>(nx_), static_cast<double>(ny_), static_cast<double>(nz_));
  if ((q.array() < 0.0).any() || (q.array() > counts).any()) return false;
  // A point on the box's upper faces belongs to the last cell.
  auto index = [](double v, std::int64_t n) { return std::min(static_cast<std::int64_t>(v), n - 1); };
  const std::int64_t x = index(q.x(), nx_), y = index(q.y(), ny_), z = index(q.z(), nz_);
  return bits_[static_cast<std::size_t>(x + nx_ * (y + ny_ * z))] != 0;
}

}  // namespace c3to::siren
