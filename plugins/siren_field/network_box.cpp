#include "network_box.hpp"

#include <c3to/error.hpp>

namespace c3to::siren {

Aabb network_box(const Aabb& current, const Aabb& observed, double margin) {
  if (!(margin > 0.0)) throw Error("siren_field: the network box's margin must be > 0 m, got " + std::to_string(margin));
  if (observed.empty()) return current;
  if (current.empty()) return Aabb{observed.min - Vec3::Constant(margin), observed.max + Vec3::Constant(margin)};
  Aabb box = current;
  for (int a = 0; a < 3; ++a) {
    if (observed.min[a] < current.min[a]) box.min[a] = observed.min[a] - margin;
    if (observed.max[a] > current.max[a]) box.max[a] = observed.max[a] + margin;
  }
  return box;
}

}  // namespace c3to::siren
