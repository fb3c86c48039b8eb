// The ground-truth interface's shared parts, the analytic and union ground truths and the ground
// truth seen as a distance field: everything of c3to/ground_truth.hpp that needs no Embree, so
// that plugins (analytic_field) use it through c3to_api.

#include "c3to/ground_truth.hpp"

#include "c3to/error.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace c3to {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

class GroundTruthField final : public DistanceField {
 public:
  GroundTruthField(GroundTruthPtr truth, const Aabb& bounds, bool bounded)
      : truth_(std::move(truth)), bounds_(bounds), bounded_(bounded) {}
  Aabb bounds() const override { return bounds_; }
  std::uint64_t revision() const override { return 1; }
  std::string describe() const override {
    std::ostringstream s;
    s << "ground truth (" << truth_->describe() << "), " << (bounded_ ? "bounds [" : "unbounded (box [")
      << bounds_.min.transpose() << "] .. [" << bounds_.max.transpose() << (bounded_ ? "]" : "])");
    return s.str();
  }

 protected:
  void evaluate_batch(const Points& points, FieldSamples& out, bool with_gradients) const override {
    Eigen::VectorXd d;
    Eigen::Matrix3Xd g;
    truth_->distance(points, d, with_gradients ? &g : nullptr);
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      const bool finite = points.col(i).allFinite();
      out.distance[i] = finite ? d[i] : 0.0;
      // Outside explicit bounds the value is still exact; only the status says "outside".
      out.status[static_cast<std::size_t>(i)] =
          finite && (!bounded_ || bounds_.contains(points.col(i))) ? PointStatus::kObserved : PointStatus::kOutside;
      if (with_gradients) out.gradient.col(i) = finite ? Vec3(g.col(i)) : Vec3::Zero();
    }
  }

 private:
  GroundTruthPtr truth_;
  Aabb bounds_;
  bool bounded_;
};

}  // namespace

double GroundTruth::distance(const Vec3& p) const {
  Eigen::VectorXd d;
  distance(Points(p), d);
  return d[0];
}

void GroundTruth::distance_per_point(const Points& points, Eigen::VectorXd& distance, Eigen::Matrix3Xd* gradient,
                                     const std::function<double(const Vec3& p, Vec3* g)>& exact) {
  distance.resize(points.cols());
  if (gradient) gradient->resize(3, points.cols());
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const Vec3 p = points.col(i);
    Vec3 g = Vec3::Zero();
    distance[i] = p.allFinite() ? exact(p, gradient ? &g : nullptr) : kNaN;
    if (gradient) gradient->col(i) = p.allFinite() ? g : Vec3::Zero();
  }
}

void GroundTruth::cast_rays(const Vec3& origin, const Points& directions, double max_range, Eigen::VectorXd& ranges) const {
  ranges.resize(directions.cols());
  for (Eigen::Index i = 0; i < directions.cols(); ++i) {
    double r = 0.0;
    ranges[i] = cast_ray(origin, directions.col(i), max_range, &r) ? r : kInf;
  }
}

// ---------------------------------------------------------------------------------------------
// Analytic

AnalyticGroundTruth::AnalyticGroundTruth(World world) : world_(std::move(world)) {}

void AnalyticGroundTruth::distance(const Points& points, Eigen::VectorXd& distance, Eigen::Matrix3Xd* gradient) const {
  distance_per_point(points, distance, gradient, [this](const Vec3& p, Vec3* g) { return world_.distance(p, g); });
}

bool AnalyticGroundTruth::cast_ray(const Vec3& origin, const Vec3& direction, double max_range, double* range) const {
  return c3to::cast_ray(world_, origin, direction, max_range, range);
}

std::string AnalyticGroundTruth::describe() const {
  std::ostringstream s;
  const Vec3 size = bounds().size();
  s << "analytic world: " << world_.primitives().size() << " primitives, " << size.x() << " x " << size.y() << " x "
    << size.z() << " m";
  return s.str();
}

// ---------------------------------------------------------------------------------------------
// Union

UnionGroundTruth::UnionGroundTruth(std::vector<GroundTruthPtr> parts) : parts_(std::move(parts)) {
  if (parts_.empty()) throw Error("a union ground truth needs at least one part");
  for (const GroundTruthPtr& part : parts_) {
    if (!part) throw Error("a union ground truth's part is null");
  }
}

void UnionGroundTruth::distance(const Points& points, Eigen::VectorXd& distance, Eigen::Matrix3Xd* gradient) const {
  parts_.front()->distance(points, distance, gradient);
  Eigen::VectorXd d;
  Eigen::Matrix3Xd g;
  for (std::size_t k = 1; k < parts_.size(); ++k) {
    parts_[k]->distance(points, d, gradient ? &g : nullptr);
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      if (!(d[i] < distance[i])) continue;  // NaN (a non-finite point) stays NaN
      distance[i] = d[i];
      if (gradient) gradient->col(i) = g.col(i);
    }
  }
}

bool UnionGroundTruth::cast_ray(const Vec3& origin, const Vec3& direction, double max_range, double* range) const {
  bool hit = false;
  for (const GroundTruthPtr& part : parts_) {
    double r = 0.0;
    if (part->cast_ray(origin, direction, max_range, &r) && (!hit || r < *range)) {
      *range = r;
      hit = true;
    }
  }
  return hit;
}

void UnionGroundTruth::cast_rays(const Vec3& origin, const Points& directions, double max_range, Eigen::VectorXd& ranges) const {
  parts_.front()->cast_rays(origin, directions, max_range, ranges);
  Eigen::VectorXd r;
  for (std::size_t k = 1; k < parts_.size(); ++k) {
    parts_[k]->cast_rays(origin, directions, max_range, r);
    ranges = ranges.cwiseMin(r);
  }
}

Aabb UnionGroundTruth::bounds() const {
  Aabb b;
  for (const GroundTruthPtr& part : parts_) {
    const Aabb p = part->bounds();
    if (p.empty()) continue;
    b.extend(p.min);
    b.extend(p.max);
  }
  return b;
}

std::string UnionGroundTruth::describe() const {
  std::string text = "union of";
  for (std::size_t k = 0; k < parts_.size(); ++k) text += (k ? "; " : " ") + parts_[k]->describe();
  return text;
}

FieldPtr make_ground_truth_field(GroundTruthPtr truth, const Aabb& bounds, bool bounded) {
  if (!truth) throw Error("make_ground_truth_field: no ground truth");
  const Aabb b = bounds.empty() ? truth->bounds() : bounds;
  return std::make_shared<GroundTruthField>(std::move(truth), b, bounded);
}

}  // namespace c3to
