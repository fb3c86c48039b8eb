// Claims the class name of good_plugin: the loader must refuse the second one.
#include <c3to/goal_selector.hpp>
#include <c3to/plugin.hpp>

namespace {
class Another final : public c3to::GoalSelector {
 public:
  static void declare(c3to::ParamSchema&) {}
  explicit Another(const c3to::Params&) {}
  c3to::LocalGoal select(const c3to::GoalQuery&) const override { return {}; }
};
}  // namespace

C3TO_PLUGIN("duplicate_class", c3to::make_class<c3to::GoalSelector, Another>("test_last_waypoint", "clash"))
