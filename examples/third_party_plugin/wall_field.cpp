// A complete third-party plugin: a field (an infinite vertical wall x = position, solid for
// x > position), a goal selector (next_waypoint.cpp) and a cost term (altitude_hold.cpp).
// The field keeps the DistanceField contract (docs/fields.md): signed (negative inside the solid),
// exact gradient, status outside beyond its bounds and for non-finite points;
// wall_field_conformance_test.cpp checks that.
#include <c3to/cost_term.hpp>
#include <c3to/distance_field.hpp>
#include <c3to/goal_selector.hpp>
#include <c3to/plugin.hpp>

#include "example_classes.hpp"

#include <sstream>

namespace {

class Wall final : public c3to::DistanceField {
 public:
  explicit Wall(double position) : position_(position) {}
  c3to::Aabb bounds() const override { return {c3to::Vec3::Constant(-1e3), c3to::Vec3::Constant(1e3)}; }
  std::uint64_t revision() const override { return 1; }
  std::string describe() const override {
    std::ostringstream s;
    s << "wall_field at x = " << position_;
    return s.str();
  }

 protected:
  void evaluate_batch(const c3to::Points& points, c3to::FieldSamples& out, bool with_gradients) const override {
    const c3to::Aabb box = bounds();
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      const c3to::Vec3 p = points.col(i);
      const bool finite = p.allFinite();
      // The geometry is exact everywhere, so outside the bounds the value is still exact.
      out.distance[i] = finite ? position_ - p.x() : 0.0;
      out.status[i] = finite && box.contains(p) ? c3to::PointStatus::kObserved : c3to::PointStatus::kOutside;
      if (with_gradients) out.gradient.col(i) = finite ? c3to::Vec3(-1.0, 0.0, 0.0) : c3to::Vec3::Zero();
    }
  }

 private:
  double position_;
};

class WallSource final : public c3to::FieldSource {
 public:
  static void declare(c3to::ParamSchema& s) { s.real("position", 5.0, "x of the wall's face, metres"); }
  explicit WallSource(const c3to::Params& p) : wall_(std::make_shared<Wall>(p.real("position"))) {}
  c3to::FieldPtr snapshot() const override { return wall_; }

 private:
  std::shared_ptr<const Wall> wall_;
};

}  // namespace

C3TO_PLUGIN("wall_field",
            c3to::make_class<c3to::FieldSource, WallSource>("wall_field", "A vertical wall (example plugin)"),
            c3to::make_class<c3to::GoalSelector, example::NextWaypoint>(
                "next_waypoint", "The waypoint `lookahead` places past the nearest (example plugin)"),
            c3to::make_class<c3to::CostTerm, example::AltitudeHold>(
                "altitude_hold", "Hold a height above the start (example plugin)"))
