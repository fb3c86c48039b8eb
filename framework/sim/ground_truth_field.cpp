// A ground truth seen through the DistanceField interface.

#include "c3to/error.hpp"
#include "c3to/ground_truth.hpp"

namespace c3to {
namespace {

class GroundTruthField final : public DistanceField {
 public:
  GroundTruthField(GroundTruthPtr truth, const Aabb& bounds) : truth_(std::move(truth)), bounds_(bounds) {}
  Aabb bounds() const override { return bounds_; }
  std::uint64_t revision() const override { return 1; }
  std::string describe() const override { return "ground truth (" + truth_->describe() + ")"; }

 protected:
  void evaluate_batch(const Points& points, FieldSamples& out, bool with_gradients) const override {
    Eigen::VectorXd d;
    Eigen::Matrix3Xd g;
    truth_->distance(points, d, with_gradients ? &g : nullptr);
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      const bool finite = points.col(i).allFinite();
      out.distance[i] = finite ? d[i] : 0.0;
      out.status[static_cast<std::size_t>(i)] =
          finite && bounds_.contains(points.col(i)) ? PointStatus::kObserved : PointStatus::kOutside;
      if (with_gradients) out.gradient.col(i) = finite ? Vec3(g.col(i)) : Vec3::Zero();
    }
  }

 private:
  GroundTruthPtr truth_;
  Aabb bounds_;
};

}  // namespace

FieldPtr make_ground_truth_field(GroundTruthPtr truth, const Aabb& bounds) {
  if (!truth) throw Error("make_ground_truth_field: no ground truth");
  const Aabb b = bounds.empty() ? truth->bounds() : bounds;
  return std::make_shared<GroundTruthField>(std::move(truth), b);
}

}  // namespace c3to
