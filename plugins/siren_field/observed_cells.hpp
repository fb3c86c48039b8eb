#pragma once
// Which cells of a SIREN's observed box its teacher has observed: the snapshot's status comes from
// them (teacher_observed_cell), so that space no scan reached reads as unknown even inside the box
// of all hits.

#include <c3to/distance_field.hpp>

#include <cstdint>
#include <memory>
#include <vector>

namespace c3to::siren {

class ObservedCells {
 public:
  /// The cells of edge `cell` (m, > 0) covering `box`; a cell is observed when `teacher` reports
  /// its centre as kObserved.
  static std::shared_ptr<const ObservedCells> of_teacher(const DistanceField& teacher, const Aabb& box, double cell);

  /// False outside the box.
  bool observed(const Vec3& p) const;
  std::int64_t observed_count() const { return observed_count_; }
  std::int64_t size() const { return static_cast<std::int64_t>(bits_.size()); }

 private:
  Vec3 min_ = Vec3::Zero();
  double cell_ = 1.0;
  std::int64_t nx_ = 0, ny_ = 0, nz_ = 0, observed_count_ = 0;
  std::vector<std::uint8_t> bits_;
};

}  // namespace c3to::siren
