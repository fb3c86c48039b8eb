#include "c3to/ground_truth.hpp"

#include "c3to/error.hpp"
#include "sim/embree_scene.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace c3to {
namespace {


std::string box_text(const Aabb& b) {
  std::ostringstream s;
  const Vec3 size = b.size();
  s << size.x() << " x " << size.y() << " x " << size.z() << " m";
  return s.str();
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Mesh

MeshGroundTruth::MeshGroundTruth(const io::TriangleMesh& mesh, const std::string& origin)
    : scene_(std::make_unique<EmbreeScene>(mesh.vertices, mesh.triangles, origin)), origin_(origin) {}

MeshGroundTruth::~MeshGroundTruth() = default;

void MeshGroundTruth::distance(const Points& points, Eigen::VectorXd& distance, Eigen::Matrix3Xd* gradient) const {
  distance_per_point(points, distance, gradient, [this](const Vec3& p, Vec3* g) {
    Vec3 closest;
    const double unsigned_d = scene_->nearest(p, &closest);
    const double sign = scene_->inside(p) ? -1.0 : 1.0;
    // The gradient of the signed distance points away from the nearest surface point outside
    // and towards it inside; undefined on the surface.
    if (g) *g = unsigned_d > 0.0 ? Vec3(sign * (p - closest) / unsigned_d) : Vec3::Zero();
    return sign * unsigned_d;
  });
}

namespace {

// Rays into a scene of solids (meshes and boxes alike): a ray starting inside one hits at once.
bool cast_ray_into(const EmbreeScene& scene, const Vec3& origin, const Vec3& direction, double max_range, double* range) {
  if (scene.inside(origin)) {
    *range = 0.0;
    return true;
  }
  const double t = scene.intersect(origin, direction, max_range);
  if (!(t <= max_range)) return false;
  *range = t;
  return true;
}

void cast_rays_into(const EmbreeScene& scene, const Vec3& origin, const Points& directions, double max_range,
                    Eigen::VectorXd& ranges) {
  if (scene.inside(origin)) {
    ranges.setZero(directions.cols());
    return;
  }
  scene.intersect_many(origin, directions, max_range, ranges);
}

}  // namespace

bool MeshGroundTruth::cast_ray(const Vec3& origin, const Vec3& direction, double max_range, double* range) const {
  return cast_ray_into(*scene_, origin, direction, max_range, range);
}

void MeshGroundTruth::cast_rays(const Vec3& origin, const Points& directions, double max_range, Eigen::VectorXd& ranges) const {
  cast_rays_into(*scene_, origin, directions, max_range, ranges);
}

Aabb MeshGroundTruth::bounds() const { return scene_->bounds(); }

std::size_t MeshGroundTruth::triangle_count() const { return scene_->triangle_count(); }

std::string MeshGroundTruth::describe() const {
  return "mesh " + origin_ + ": " + std::to_string(triangle_count()) + " triangles, " + box_text(bounds());
}

// ---------------------------------------------------------------------------------------------
// Boxes

BoxesGroundTruth::BoxesGroundTruth(const std::vector<Aabb>& boxes, const std::string& origin)
    : scene_(std::make_unique<EmbreeScene>(boxes, origin)), origin_(origin) {}

BoxesGroundTruth::~BoxesGroundTruth() = default;

void BoxesGroundTruth::distance(const Points& points, Eigen::VectorXd& distance, Eigen::Matrix3Xd* gradient) const {
  distance_per_point(points, distance, gradient, [this](const Vec3& p, Vec3* g) {
    Vec3 unused;
    return scene_->nearest(p, g ? g : &unused);
  });
}

bool BoxesGroundTruth::cast_ray(const Vec3& origin, const Vec3& direction, double max_range, double* range) const {
  return cast_ray_into(*scene_, origin, direction, max_range, range);
}

void BoxesGroundTruth::cast_rays(const Vec3& origin, const Points& directions, double max_range, Eigen::VectorXd& ranges) const {
  cast_rays_into(*scene_, origin, directions, max_range, ranges);
}

Aabb BoxesGroundTruth::bounds() const { return scene_->bounds(); }

std::size_t BoxesGroundTruth::box_count() const { return scene_->box_count(); }

std::string BoxesGroundTruth::describe() const {
  return "boxes " + origin_ + ": " + std::to_string(box_count()) + " boxes, " + box_text(bounds());
}

}  // namespace c3to
