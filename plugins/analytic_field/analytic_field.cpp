// analytic_field: exact signed distance to spheres, boxes, cylinders and planes (c3to/world.hpp).
// The ground truth of tests and scenarios. Exact geometry is known everywhere, so by default the
// field is unbounded: every finite point reads kObserved (a start beside the obstacles, outside
// their box, is known space). Explicit bounds_min/bounds_max restore a bounded field whose points
// outside read kOutside (still with the exact distance).

#include <c3to/error.hpp>
#include <c3to/plugin.hpp>
#include <c3to/world.hpp>

#include <cmath>
#include <sstream>

namespace {

using c3to::Aabb;
using c3to::FieldSamples;
using c3to::Points;
using c3to::PointStatus;

class AnalyticField final : public c3to::DistanceField {
 public:
  /// `bounded` false: every finite point is kObserved and `bounds` (the primitives' box) is only
  /// what bounds() reports, for callers that size grids or slices from it.
  AnalyticField(c3to::World world, Aabb bounds, bool bounded)
      : world_(std::move(world)), bounds_(bounds), bounded_(bounded) {}

  Aabb bounds() const override { return bounds_; }
  std::uint64_t revision() const override { return 1; }
  std::string describe() const override {
    std::ostringstream s;
    s << "analytic_field: " << world_.primitives().size() << " primitives, "
      << (bounded_ ? "bounds [" : "unbounded (primitives' box [") << bounds_.min.transpose() << "] .. ["
      << bounds_.max.transpose() << (bounded_ ? "]" : "])");
    return s.str();
  }

 protected:
  void evaluate_batch(const Points& points, FieldSamples& out, bool with_gradients) const override {
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      const c3to::Vec3 p = points.col(i);
      if (!p.allFinite()) {
        out.distance[i] = 0.0;
        out.status[i] = PointStatus::kOutside;
        if (with_gradients) out.gradient.col(i).setZero();
        continue;
      }
      c3to::Vec3 g;
      out.distance[i] = world_.distance(p, with_gradients ? &g : nullptr);
      if (with_gradients) out.gradient.col(i) = g;
      // Exact geometry is known everywhere; outside explicit bounds the value is still exact.
      out.status[i] = !bounded_ || bounds_.contains(p) ? PointStatus::kObserved : PointStatus::kOutside;
    }
  }

 private:
  c3to::World world_;
  Aabb bounds_;
  bool bounded_;
};

class AnalyticFieldSource final : public c3to::FieldSource {
 public:
  static void declare(c3to::ParamSchema& s) {
    s.path("world_file", "",
           "YAML file with a 'world:' list of primitives (a scenario file works); use ${scenario} for the planned scenario");
    s.text("world", "", "the same list as inline YAML text, used when world_file is empty");
    s.vec3("bounds_min", c3to::Vec3::Zero(),
           "lower corner of the field's bounds, outside which points read status outside (with the exact distance); "
           "with bounds_max = bounds_min (the default) the field is unbounded: every finite point reads observed, and "
           "bounds() reports the primitives' box (planes clipped to +-50 m) for sizing grids and slices");
    s.vec3("bounds_max", c3to::Vec3::Zero(), "upper corner of the field's bounds (see bounds_min)");
  }

  explicit AnalyticFieldSource(const c3to::Params& p) {
    c3to::World world;
    if (!p.text("world_file").empty()) {
      world = c3to::load_world_file(p.text("world_file"));
    } else if (!p.text("world").empty()) {
      world = c3to::parse_world(p.text("world"), p.origin() + " parameter 'world'");
    } else {
      throw c3to::Error(p.origin() + ": analytic_field needs 'world_file' or 'world'");
    }
    if (world.primitives().empty()) {
      // Its distance would be +inf everywhere, which no cost term can use.
      throw c3to::Error(p.origin() + ": analytic_field: the world " +
                        (p.text("world_file").empty() ? std::string("parameter") : "file " + p.text("world_file")) +
                        " has no primitives (an analytic field needs at least one, e.g. the floor plane); a scenario "
                        "whose obstacles are a ground_truth_file needs a field that maps them (voxel_esdf_field, "
                        "octomap_field)");
    }
    Aabb bounds{p.vec3("bounds_min"), p.vec3("bounds_max")};
    const bool bounded = bounds.min != bounds.max;
    if (!bounded) {
      bounds = world.bounds();
    } else if (bounds.empty()) {
      throw c3to::Error(p.origin() + ": bounds_min must be <= bounds_max on every axis");
    }
    field_ = std::make_shared<AnalyticField>(std::move(world), bounds, bounded);
  }

  c3to::FieldPtr snapshot() const override { return field_; }

 private:
  std::shared_ptr<const AnalyticField> field_;
};

}  // namespace

C3TO_PLUGIN("analytic_field",
            c3to::make_class<c3to::FieldSource, AnalyticFieldSource>(
                "analytic_field", "Exact signed distance to spheres, boxes, cylinders and planes (ground truth)"))
