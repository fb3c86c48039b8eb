// Stand-in solver, cost term and goal selector classes, so that the pipeline reader is tested on
// its own, independent of the real planner plugins.
#include <c3to/cost_term.hpp>
#include <c3to/goal_selector.hpp>
#include <c3to/optimizer.hpp>
#include <c3to/plugin.hpp>

namespace {

class TestSolver final : public c3to::Optimizer {
 public:
  static void declare(c3to::ParamSchema& s) {
    s.integer("max_iterations", 50, "iteration limit").range(1, 1000);
    s.text("strategy", "dogleg", "trust region strategy").one_of({"dogleg", "levenberg_marquardt"});
  }
  explicit TestSolver(const c3to::Params&) {}
  c3to::SolveSummary solve(c3to::Problem&, Eigen::VectorXd&) override { return {}; }
};

class TestTerm final : public c3to::CostTerm {
 public:
  static void declare(c3to::ParamSchema& s) {
    s.real("alpha", 4.0, "steepness").min(0.0);
    s.real("sigma", 1.5, "threshold distance").min(0.0);
    s.integer("samples", 5, "samples").range(2, 1000);
    s.flag("arc_length", false, "true arc length");
  }
  explicit TestTerm(const c3to::Params&) {}
  void setup(const c3to::PlanningContext&) override {}
  int num_residuals() const override { return 0; }
  void evaluate(const Eigen::VectorXd&, const c3to::FieldView&, Eigen::Ref<Eigen::VectorXd>,
                Eigen::MatrixXd*) const override {}
};

class TestSelector final : public c3to::GoalSelector {
 public:
  static void declare(c3to::ParamSchema& s) { s.real("min_clearance", 0.5, "metres").min(0.0); }
  explicit TestSelector(const c3to::Params&) {}
  c3to::LocalGoal select(const c3to::GoalQuery&) const override { return {}; }
};

}  // namespace

C3TO_PLUGIN("pipeline_test_classes",
            c3to::make_class<c3to::Optimizer, TestSolver>("test_solver", "stand-in solver"),
            c3to::make_class<c3to::CostTerm, TestTerm>("test_term", "stand-in cost term"),
            c3to::make_class<c3to::GoalSelector, TestSelector>("test_selector", "stand-in goal selector"))
