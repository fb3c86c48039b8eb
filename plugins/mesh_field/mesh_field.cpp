// mesh_field: the exact distance to a triangle mesh, the ground truth of the simulator and of
// every clearance metric ("precalculated perfect ESDF"). Unsigned everywhere; signed (negative
// inside) when the mesh is closed and consistently oriented.

#include "mesh_load.hpp"
#include "mesh_options.hpp"
#include "triangle_bvh.hpp"

#include <c3to/distance_field.hpp>
#include <c3to/error.hpp>
#include <c3to/plugin.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <array>
#include <map>
#include <sstream>

namespace c3to::mesh_field {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Angle-weighted pseudonormals of every vertex and edge, and the normal of every face.
struct PseudoNormals {
  std::vector<Vec3> face, vertex;
  std::vector<std::array<Vec3, 3>> edge;  ///< per triangle: edges 01, 12, 20

  PseudoNormals(const std::vector<Vec3>& v, const std::vector<Eigen::Vector3i>& t) {
    face.resize(t.size());
    vertex.assign(v.size(), Vec3::Zero());
    edge.resize(t.size());
    std::map<std::pair<int, int>, Vec3> edge_sum;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const Vec3 n = (v[t[i][1]] - v[t[i][0]]).cross(v[t[i][2]] - v[t[i][0]]).normalized();
      face[i] = n;
      for (int k = 0; k < 3; ++k) {
        const Vec3 e1 = (v[t[i][(k + 1) % 3]] - v[t[i][k]]).normalized();
        const Vec3 e2 = (v[t[i][(k + 2) % 3]] - v[t[i][k]]).normalized();
        vertex[t[i][k]] += std::acos(std::clamp(e1.dot(e2), -1.0, 1.0)) * n;
        const int a = t[i][k], b = t[i][(k + 1) % 3];
        // emplace with zero: a default-constructed Eigen vector is uninitialised.
        edge_sum.emplace(std::make_pair(std::min(a, b), std::max(a, b)), Vec3::Zero()).first->second += n;
      }
    }
    for (std::size_t i = 0; i < t.size(); ++i) {
      for (int k = 0; k < 3; ++k) {
        const int a = t[i][k], b = t[i][(k + 1) % 3];
        edge[i][k] = edge_sum.at({std::min(a, b), std::max(a, b)});
      }
    }
  }

  const Vec3& of(const Eigen::Vector3i& tri, int triangle, Feature f) const {
    switch (f) {
      case Feature::kVertex0: return vertex[tri[0]];
      case Feature::kVertex1: return vertex[tri[1]];
      case Feature::kVertex2: return vertex[tri[2]];
      case Feature::kEdge01: return edge[triangle][0];
      case Feature::kEdge12: return edge[triangle][1];
      case Feature::kEdge20: return edge[triangle][2];
      case Feature::kFace: break;
    }
    return face[triangle];
  }
};

class MeshField final : public DistanceField {
 public:
  MeshField(TriangleBvh bvh, bool is_signed, Aabb bounds, std::string description)
      : bvh_(std::move(bvh)), signed_(is_signed), bounds_(bounds), description_(std::move(description)) {
    if (signed_) normals_ = std::make_unique<PseudoNormals>(bvh_.vertices(), bvh_.triangles());
  }

  Aabb bounds() const override { return bounds_; }
  std::uint64_t revision() const override { return 1; }
  std::string describe() const override { return description_; }
  std::size_t memory_bytes() const {
    return bvh_.memory_bytes() + (normals_ ? bvh_.triangles().size() * 4 * sizeof(Vec3) + bvh_.vertices().size() * sizeof(Vec3) : 0);
  }

 protected:
  void evaluate_batch(const Points& points, FieldSamples& out, bool with_gradients) const override {
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      const Vec3 p = points.col(i);
      if (!p.allFinite()) {
        out.distance[i] = 0.0;
        out.status[i] = PointStatus::kOutside;
        if (with_gradients) out.gradient.col(i).setZero();
        continue;
      }
      const ClosestPoint c = bvh_.closest(p);
      const double d = std::sqrt(c.squared_distance);
      const Vec3 away = p - c.point;
      double sign = 1.0;
      if (signed_) {
        const auto& tri = bvh_.triangles()[static_cast<std::size_t>(c.triangle)];
        sign = away.dot(normals_->of(tri, c.triangle, c.feature)) < 0.0 ? -1.0 : 1.0;
      }
      out.distance[i] = sign * d;
      if (with_gradients) {
        if (d > 0.0) {
          out.gradient.col(i) = (sign / d) * away;
        } else if (signed_) {
          out.gradient.col(i) = normals_->face[static_cast<std::size_t>(c.triangle)];  // on the surface: outward normal
        } else {
          out.gradient.col(i).setZero();  // the unsigned distance has no derivative on the surface
        }
      }
      // The geometry is known everywhere, so the value is exact outside the bounds too.
      out.status[i] = bounds_.contains(p) ? PointStatus::kObserved : PointStatus::kOutside;
    }
  }

 private:
  TriangleBvh bvh_;
  bool signed_;
  Aabb bounds_;
  std::string description_;
  std::unique_ptr<PseudoNormals> normals_;
};

class MeshFieldSource final : public FieldSource {
 public:
  static void declare(ParamSchema& s) { mesh_options().declare(s); }

  explicit MeshFieldSource(const Params& p) {
    const MeshOptions o = mesh_options().read(p);
    const std::string& file = o.mesh_file;
    if (file.empty()) throw Error(p.origin() + ": mesh_field needs 'mesh_file'");
    MeshLoadOptions options;
    options.scale = o.scale;
    const Vec3 rpy = o.rotation_rpy_deg * (kPi / 180.0);
    options.rotation = (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
                        Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
                           .toRotationMatrix();
    options.translation = o.translation;
    options.drop_degenerate = o.drop_degenerate;
    LoadedMesh mesh = load_mesh(file, options);

    if (o.sign == Sign::kSigned && !mesh.closed) {
      throw Error(file + ": sign: signed needs a closed, consistently oriented mesh (every edge shared by exactly two "
                  "triangles in opposite directions); use sign: unsigned or auto");
    }
    const bool is_signed = o.sign == Sign::kSigned || (o.sign == Sign::kAuto && mesh.closed);
    if (is_signed && signed_volume(mesh) < 0.0) {
      for (auto& t : mesh.triangles) std::swap(t[1], t[2]);  // inward-facing: make the normals point out
    }
    Aabb bounds;
    for (const Vec3& v : mesh.vertices) bounds.extend(v);
    bounds.min.array() -= o.bounds_margin;
    bounds.max.array() += o.bounds_margin;
    std::ostringstream s;
    s << "mesh_field: " << file << ", " << mesh.vertices.size() << " vertices, " << mesh.triangles.size() << " triangles"
      << (mesh.dropped_degenerate ? " (" + std::to_string(mesh.dropped_degenerate) + " degenerate dropped)" : "") << ", "
      << (mesh.closed ? "closed" : "open") << ", " << (is_signed ? "signed" : "unsigned") << ", bounds ["
      << bounds.min.transpose() << "] .. [" << bounds.max.transpose() << "]";
    field_ = std::make_shared<MeshField>(TriangleBvh(std::move(mesh.vertices), std::move(mesh.triangles)), is_signed, bounds,
                                         s.str());
  }

  FieldPtr snapshot() const override { return field_; }
  std::size_t memory_bytes() const override { return field_->memory_bytes(); }

 private:
  static double signed_volume(const LoadedMesh& m) {
    double v = 0.0;
    for (const auto& t : m.triangles) v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]]));
    return v / 6.0;
  }

  std::shared_ptr<const MeshField> field_;
};

}  // namespace
}  // namespace c3to::mesh_field

C3TO_PLUGIN("mesh_field", c3to::make_class<c3to::FieldSource, c3to::mesh_field::MeshFieldSource>(
                              "mesh_field", "Exact (signed when closed) distance to a triangle mesh: the ground truth"))
