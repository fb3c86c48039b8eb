#pragma once
// Test fields for the cost-term and problem tests: exact worlds that count their queries.

#include "planner_support.hpp"

#include "planner/stage_problem.hpp"

#include <vector>

namespace c3to::test {

/// An exact world as a DistanceField that records every batched query.
class RecordingField final : public DistanceField {
 public:
  explicit RecordingField(World world) : world_(std::move(world)) {}
  Aabb bounds() const override { return Aabb{Vec3::Constant(-100), Vec3::Constant(100)}; }
  std::uint64_t revision() const override { return 1; }
  std::string describe() const override { return "recording test field"; }

  mutable int calls = 0;
  mutable Points last_points;

 protected:
  void evaluate_batch(const Points& points, FieldSamples& out, bool with_gradients) const override {
    ++calls;
    last_points = points;
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      Vec3 g;
      out.distance[i] = world_.distance(points.col(i), &g);
      if (with_gradients) out.gradient.col(i) = g;
      out.status[i] = PointStatus::kObserved;
    }
  }

 private:
  World world_;
};

inline World sphere_world() {
  Primitive a;
  a.type = Primitive::Type::kSphere;
  a.centre = Vec3(11.5, 5.3, 2.2);
  a.radius = 0.6;
  Primitive b = a;
  b.centre = Vec3(12.8, 4.1, 1.6);
  b.radius = 0.4;
  return World({a, b});
}

inline std::unique_ptr<Trajectory> quintic() {
  return registry().create<Trajectory>("quintic_polynomial", Params::defaults(registry().find("quintic_polynomial")->schema));
}

/// A term of class `name` with its defaults overridden by `overrides`.
inline std::unique_ptr<CostTerm> term(const std::string& name, const std::vector<std::pair<std::string, ParamValue>>& overrides = {}) {
  Params p = Params::defaults(registry().find(name)->schema);
  for (const auto& [key, value] : overrides) p.set(key, value);
  return registry().create<CostTerm>(name, p);
}

/// A context around origin (10, 5, 2) with three waypoints ending at the goal, the path's last.
inline PlanningContext context(const Trajectory& trajectory) {
  PlanningContext c;
  c.trajectory = &trajectory;
  c.origin_world = Vec3(10, 5, 2);
  c.waypoints = {Vec3(1.0, 0.2, 0.1), Vec3(2.0, -0.3, 0.2), Vec3(3.0, 0.1, -0.2)};
  c.waypoint_taus = {0.3, 0.65, 1.0};
  c.goal = c.waypoints.back();
  c.goal_is_final = true;  // rest_at_goal acts
  return c;
}

}  // namespace c3to::test
