#pragma once
// Worlds of vertical poles in the open (no floor or walls), shared by the free-ray tests of the
// mapping fields: most LiDAR rays return nothing there.

#include "c3to/world.hpp"

namespace c3to::test {

/// A vertical cylinder of `radius` standing from z = 0 to z = 3 at (x, y).
inline Primitive open_pole(double x, double y, double radius) {
  Primitive p;
  p.type = Primitive::Type::kCylinder;
  p.centre = Vec3(x, y, 1.5);
  p.radius = radius;
  p.height = 3.0;
  return p;
}

/// Two poles in the open: their surfaces 1.0 m apart across y = 0 at x = 3.
inline World two_open_poles() { return World({open_pole(3.0, 0.9, 0.4), open_pole(3.0, -0.9, 0.4)}); }

}  // namespace c3to::test
