#pragma once
// An Embree scene of triangles for the mesh and box ground truths. Embree finds candidates in
// single precision; every answer is then recomputed in double precision on the primitive Embree
// found (the triangle for a mesh, the box for boxes), so hits and distances are exact to double
// rounding wherever Embree picked the right primitive.

#include "c3to/ground_truth.hpp"
#include "c3to/types.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace c3to {

class EmbreeScene {
 public:
  /// A triangle mesh. Throws c3to::Error prefixed by `origin` for bad input or an Embree failure.
  EmbreeScene(std::vector<Vec3> vertices, std::vector<Eigen::Vector3i> triangles, const std::string& origin);
  /// A union of boxes (12 triangles each for rays; the boxes themselves for point queries).
  EmbreeScene(std::vector<Aabb> boxes, const std::string& origin);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  /// Range of the first surface hit in [0, max_range], or +infinity.
  double intersect(const Vec3& origin, const Vec3& direction, double max_range) const;
  /// The same for many directions from one origin (ranges resized to N).
  void intersect_many(const Vec3& origin, const Points& directions, double max_range, Eigen::VectorXd& ranges) const;
  /// Meshes: the distance to the nearest triangle (unsigned) and that triangle's closest point.
  /// Boxes: the smallest signed box distance and its gradient.
  double nearest(const Vec3& p, Vec3* closest_point_or_gradient) const;
  /// Meshes: whether `p` is inside the closed surface (odd crossings, majority of three rays).
  /// Boxes: whether `p` lies in some box.
  bool inside(const Vec3& p) const;

  bool is_boxes() const { return !boxes_.empty(); }
  std::size_t triangle_count() const { return triangles_.size(); }
  std::size_t box_count() const { return boxes_.size(); }
  const Aabb& bounds() const { return bounds_; }

 private:
  void build(const std::vector<Eigen::Vector3f>& vertices, const std::vector<Eigen::Vector3i>& triangles);
  /// Exact range along the ray to primitive `prim` (Embree's triangle id), or `fallback`.
  double refine(unsigned prim, const Vec3& origin, const Vec3& direction, double fallback) const;
  int crossings(const Vec3& origin, const Vec3& direction) const;

  std::string origin_;
  std::vector<Vec3> vertices_;              // meshes: double copies of the vertices
  std::vector<Eigen::Vector3i> triangles_;  // meshes: indices into vertices_
  std::vector<Aabb> boxes_;                 // boxes
  Aabb bounds_;
  void* device_ = nullptr;  // RTCDevice
  void* scene_ = nullptr;   // RTCScene of triangles, for rays
  void* query_scene_ = nullptr;  // RTCScene for point queries: scene_ for meshes, the boxes for boxes
};

}  // namespace c3to
