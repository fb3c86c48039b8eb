#include "triangle_bvh.hpp"

#include <algorithm>
#include <limits>

namespace c3to::mesh_field {

ClosestPoint closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  ClosestPoint r;
  const auto done = [&](const Vec3& q, Feature f) {
    r.point = q;
    r.squared_distance = (p - q).squaredNorm();
    r.feature = f;
    return r;
  };
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return done(a, Feature::kVertex0);
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return done(b, Feature::kVertex1);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return done(a + (d1 / (d1 - d3)) * ab, Feature::kEdge01);
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return done(c, Feature::kVertex2);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return done(a + (d2 / (d2 - d6)) * ac, Feature::kEdge20);
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    return done(b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b), Feature::kEdge12);
  }
  const double denom = 1.0 / (va + vb + vc);
  return done(a + ab * (vb * denom) + ac * (vc * denom), Feature::kFace);
}

TriangleBvh::TriangleBvh(std::vector<Vec3> vertices, std::vector<Eigen::Vector3i> triangles)
    : vertices_(std::move(vertices)), triangles_(std::move(triangles)) {
  const int n = static_cast<int>(triangles_.size());
  order_.resize(static_cast<std::size_t>(n));
  std::vector<Vec3> centroids(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    order_[static_cast<std::size_t>(i)] = i;
    const auto& t = triangles_[static_cast<std::size_t>(i)];
    centroids[static_cast<std::size_t>(i)] = (vertices_[t[0]] + vertices_[t[1]] + vertices_[t[2]]) / 3.0;
  }
  nodes_.reserve(static_cast<std::size_t>(2 * n));
  build(0, n, centroids);
}

int TriangleBvh::build(int first, int count, std::vector<Vec3>& centroids) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  Vec3 clo = lo, chi = hi;
  for (int i = first; i < first + count; ++i) {
    const int t = order_[static_cast<std::size_t>(i)];
    for (int k = 0; k < 3; ++k) {
      lo = lo.cwiseMin(vertices_[triangles_[static_cast<std::size_t>(t)][k]]);
      hi = hi.cwiseMax(vertices_[triangles_[static_cast<std::size_t>(t)][k]]);
    }
    clo = clo.cwiseMin(centroids[static_cast<std::size_t>(t)]);
    chi = chi.cwiseMax(centroids[static_cast<std::size_t>(t)]);
  }
  nodes_[static_cast<std::size_t>(index)].lo = lo;
  nodes_[static_cast<std::size_t>(index)].hi = hi;
  constexpr int kLeafSize = 4;
  if (count <= kLeafSize) {
    nodes_[static_cast<std::size_t>(index)].first = first;
    nodes_[static_cast<std::size_t>(index)].count = count;
    return index;
  }
  // Split at the median centroid along the longest axis of the centroids' box.
  int axis = 0;
  (chi - clo).maxCoeff(&axis);
  const auto begin = order_.begin() + first, middle = begin + count / 2, end = begin + count;
  std::nth_element(begin, middle, end, [&](int a, int b) {
    return centroids[static_cast<std::size_t>(a)][axis] < centroids[static_cast<std::size_t>(b)][axis];
  });
  const int left = build(first, count / 2, centroids);
  const int right = build(first + count / 2, count - count / 2, centroids);
  nodes_[static_cast<std::size_t>(index)].first = left;
  nodes_[static_cast<std::size_t>(index)].right = right;
  return index;
}

ClosestPoint TriangleBvh::closest(const Vec3& p) const {
  const auto box_distance2 = [&](const Node& n) {
    return (n.lo - p).cwiseMax(p - n.hi).cwiseMax(0.0).squaredNorm();
  };
  ClosestPoint best;
  best.squared_distance = std::numeric_limits<double>::infinity();
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
    if (box_distance2(node) >= best.squared_distance) continue;
    if (node.count > 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const int t = order_[static_cast<std::size_t>(i)];
        const auto& tri = triangles_[static_cast<std::size_t>(t)];
        ClosestPoint c = closest_on_triangle(p, vertices_[tri[0]], vertices_[tri[1]], vertices_[tri[2]]);
        if (c.squared_distance < best.squared_distance) {
          c.triangle = t;
          best = c;
        }
      }
      continue;
    }
    // Visit the nearer child first: push it last.
    const Node& l = nodes_[static_cast<std::size_t>(node.first)];
    const Node& r = nodes_[static_cast<std::size_t>(node.right)];
    const bool left_first = box_distance2(l) <= box_distance2(r);
    stack[top++] = left_first ? node.right : node.first;
    stack[top++] = left_first ? node.first : node.right;
  }
  return best;
}

std::size_t TriangleBvh::memory_bytes() const {
  return vertices_.size() * sizeof(Vec3) + triangles_.size() * sizeof(Eigen::Vector3i) + order_.size() * sizeof(int) +
         nodes_.size() * sizeof(Node);
}

}  // namespace c3to::mesh_field
