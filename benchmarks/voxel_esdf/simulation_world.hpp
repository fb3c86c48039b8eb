#pragma once
// The Voxblox simulation_eval world (see simulation_eval.cpp), shared by the voxel benchmarks.

#include <c3to/world.hpp>

namespace c3to::bench {

inline Primitive make_primitive(Primitive::Type type, const Vec3& centre, double radius = 0.0,
                                const Vec3& size = Vec3::Zero(), const Vec3& normal = Vec3::UnitZ()) {
  Primitive p;
  p.type = type;
  p.centre = centre;
  p.radius = radius;
  p.size = size;
  p.normal = normal.normalized();
  return p;
}

/// Sphere (0,0,2) r 2; walls through (-2,-4,2) normal +y and through (4,0,0) normal -x; cube
/// (-4,4,2) side 4; ground plane z = 0.03. Bounds (-5,-5,-1) .. (5,5,6).
inline World simulation_world() {
  using T = Primitive::Type;
  return World({make_primitive(T::kSphere, Vec3(0, 0, 2), 2.0),
                make_primitive(T::kPlane, Vec3(-2, -4, 2), 0, Vec3::Zero(), Vec3::UnitY()),
                make_primitive(T::kPlane, Vec3(4, 0, 0), 0, Vec3::Zero(), -Vec3::UnitX()),
                make_primitive(T::kBox, Vec3(-4, 4, 2), 0, Vec3::Constant(4.0)),
                make_primitive(T::kPlane, Vec3(0, 0, 0.03), 0, Vec3::Zero(), Vec3::UnitZ())});
}

inline Aabb simulation_bounds() { return Aabb{Vec3(-5, -5, -1), Vec3(5, 5, 6)}; }

}  // namespace c3to::bench
