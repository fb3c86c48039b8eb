#pragma once
// Triangle meshes of simple shapes for the ground-truth tests and benchmarks.

#include <c3to/io.hpp>
#include <c3to/world.hpp>

#include <cmath>

namespace c3to::test {

/// The closed surface of an axis-aligned box, 12 outward-facing triangles.
inline io::TriangleMesh box_mesh(const Aabb& b) {
  io::TriangleMesh m;
  for (int k = 0; k < 8; ++k) {
    m.vertices.emplace_back((k & 1) ? b.max.x() : b.min.x(), (k & 2) ? b.max.y() : b.min.y(), (k & 4) ? b.max.z() : b.min.z());
  }
  const int faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                            {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& f : faces) m.triangles.emplace_back(f[0], f[1], f[2]);
  return m;
}

/// Appends `part` to `mesh`.
inline void append(io::TriangleMesh& mesh, const io::TriangleMesh& part) {
  const int base = static_cast<int>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), part.vertices.begin(), part.vertices.end());
  for (const Eigen::Vector3i& t : part.triangles) mesh.triangles.push_back(t + Eigen::Vector3i::Constant(base));
}

/// A closed latitude-longitude sphere of `rings` x `segments` quads (2 triangles each).
inline io::TriangleMesh sphere_mesh(const Vec3& centre, double radius, int rings, int segments) {
  io::TriangleMesh m;
  const double pi = 3.14159265358979323846;
  for (int i = 0; i <= rings; ++i) {
    const double theta = pi * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * pi * j / segments;
      m.vertices.push_back(centre + radius * Vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)));
    }
  }
  const auto v = [&](int i, int j) { return i * segments + (j % segments); };
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      if (i > 0) m.triangles.emplace_back(v(i, j), v(i + 1, j), v(i, j + 1));
      if (i + 1 < rings) m.triangles.emplace_back(v(i, j + 1), v(i + 1, j), v(i + 1, j + 1));
    }
  }
  return m;
}

inline Primitive box_primitive(const Aabb& b) {
  Primitive p;
  p.type = Primitive::Type::kBox;
  p.centre = b.centre();
  p.size = b.max - b.min;
  return p;
}

}  // namespace c3to::test
