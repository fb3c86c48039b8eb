#pragma once
// Exact closest-point queries on a triangle mesh: a bounding-volume hierarchy of axis-aligned
// boxes in double precision, with the closest feature (vertex, edge or face) of each answer so
// that the sign can come from angle-weighted pseudonormals (Baerentzen and Aanaes, 2005), which
// is exact for closed, consistently oriented meshes.

#include <c3to/types.hpp>

#include <Eigen/Core>

#include <vector>

namespace c3to::mesh_field {

/// The part of a triangle a closest point lies on.
enum class Feature : std::uint8_t { kVertex0, kVertex1, kVertex2, kEdge01, kEdge12, kEdge20, kFace };

struct ClosestPoint {
  Vec3 point = Vec3::Zero();
  double squared_distance = 0.0;
  int triangle = -1;
  Feature feature = Feature::kFace;
};

/// The closest point of triangle (a, b, c) to p (Ericson, Real-Time Collision Detection, 5.1.5).
ClosestPoint closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

class TriangleBvh {
 public:
  TriangleBvh(std::vector<Vec3> vertices, std::vector<Eigen::Vector3i> triangles);

  /// The closest point of the whole mesh to p.
  ClosestPoint closest(const Vec3& p) const;

  const std::vector<Vec3>& vertices() const { return vertices_; }
  const std::vector<Eigen::Vector3i>& triangles() const { return triangles_; }
  std::size_t memory_bytes() const;

 private:
  struct Node {
    Vec3 lo, hi;
    int first = 0;  ///< leaf: first index into order_; inner: index of the left child
    int count = 0;  ///< leaf: number of triangles; inner: 0 (the right child follows the left subtree)
    int right = 0;  ///< inner: index of the right child
  };
  int build(int first, int count, std::vector<Vec3>& centroids);

  std::vector<Vec3> vertices_;
  std::vector<Eigen::Vector3i> triangles_;
  std::vector<int> order_;  ///< triangle indices, grouped by leaf
  std::vector<Node> nodes_;
};

}  // namespace c3to::mesh_field
