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

// Boxes: the scene's own signed box distance and its gradient. Meshes: the distance to the
// nearest triangle, negative inside the closed surface.
double signed_distance(const EmbreeScene& scene, const Vec3& p, Vec3* g) {
  if (scene.is_boxes()) {
    Vec3 unused;
    return scene.nearest(p, g ? g : &unused);
  }
  Vec3 closest;
  const double unsigned_d = scene.nearest(p, &closest);
  const double sign = scene.inside(p) ? -1.0 : 1.0;
  // The gradient of the signed distance points away from the nearest surface point outside
  // and towards it inside; undefined on the surface.
  if (g) *g = unsigned_d > 0.0 ? Vec3(sign * (p - closest) / unsigned_d) : Vec3::Zero();
  return sign * unsigned_d;
}

}  // namespace

EmbreeGroundTruth::EmbreeGroundTruth(std::unique_ptr<EmbreeScene> scene, std::string origin)
    : scene_(std::move(scene)), origin_(std::move(origin)) {}

EmbreeGroundTruth::~EmbreeGroundTruth() = default;

MeshGroundTruth::MeshGroundTruth(const io::TriangleMesh& mesh, const std::string& origin)
    : EmbreeGroundTruth(std::make_unique<EmbreeScene>(mesh.vertices, mesh.triangles, origin), origin) {}

BoxesGroundTruth::BoxesGroundTruth(const std::vector<Aabb>& boxes, const std::string& origin)
    : EmbreeGroundTruth(std::make_unique<EmbreeScene>(boxes, origin), origin) {}

void EmbreeGroundTruth::distance(const Points& points, Eigen::VectorXd& distance, Eigen::Matrix3Xd* gradient) const {
  distance_per_point(points, distance, gradient, [this](const Vec3& p, Vec3* g) { return signed_distance(*scene_, p, g); });
}

bool EmbreeGroundTruth::cast_ray(const Vec3& origin, const Vec3& direction, double max_range, double* range) const {
  if (scene_->inside(origin)) {
    *range = 0.0;
    return true;
  }
  const double t = scene_->intersect(origin, direction, max_range);
  if (!(t <= max_range)) return false;
  *range = t;
  return true;
}

void EmbreeGroundTruth::cast_rays(const Vec3& origin, const Points& directions, double max_range,
                                  Eigen::VectorXd& ranges) const {
  if (scene_->inside(origin)) {
    ranges.setZero(directions.cols());
    return;
  }
  scene_->intersect_many(origin, directions, max_range, ranges);
}

Aabb EmbreeGroundTruth::bounds() const { return scene_->bounds(); }

std::size_t EmbreeGroundTruth::triangle_count() const { return scene_->triangle_count(); }

std::size_t EmbreeGroundTruth::box_count() const { return scene_->box_count(); }

std::string EmbreeGroundTruth::describe() const {
  if (scene_->is_boxes()) {
    return "boxes " + origin_ + ": " + std::to_string(box_count()) + " boxes, " + box_text(bounds());
  }
  return "mesh " + origin_ + ": " + std::to_string(triangle_count()) + " triangles, " + box_text(bounds());
}

}  // namespace c3to
