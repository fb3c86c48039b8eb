// References a function that no library defines.
#include <c3to/goal_selector.hpp>
#include <c3to/plugin.hpp>

extern "C" double c3to_test_function_that_does_not_exist(double);

namespace {
class Broken final : public c3to::GoalSelector {
 public:
  static void declare(c3to::ParamSchema&) {}
  explicit Broken(const c3to::Params&) {}
  c3to::LocalGoal select(const c3to::GoalQuery&) const override {
    c3to::LocalGoal goal;
    goal.clearance = c3to_test_function_that_does_not_exist(1.0);
    return goal;
  }
};
}  // namespace

C3TO_PLUGIN("missing_symbol", c3to::make_class<c3to::GoalSelector, Broken>("test_broken", "never loads"))
