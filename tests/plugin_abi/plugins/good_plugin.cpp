// A minimal well-formed plugin: one goal selector that always answers the last waypoint.
#include <c3to/goal_selector.hpp>
#include <c3to/plugin.hpp>

namespace {
class LastWaypoint final : public c3to::GoalSelector {
 public:
  static void declare(c3to::ParamSchema& s) { s.real("offset", 0.0, "added to z").range(-1.0, 1.0); }
  explicit LastWaypoint(const c3to::Params& p) : offset_(p.real("offset")) {}
  c3to::LocalGoal select(const c3to::GoalQuery& q) const override {
    c3to::LocalGoal goal;
    goal.found = !q.path->waypoints.empty();
    if (goal.found) goal.goal = q.path->waypoints.back() + c3to::Vec3(0, 0, offset_);
    return goal;
  }

 private:
  double offset_;
};
}  // namespace

C3TO_PLUGIN("good_plugin", c3to::make_class<c3to::GoalSelector, LastWaypoint>("test_last_waypoint", "test class"))
