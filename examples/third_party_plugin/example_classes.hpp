#pragma once
// The classes of the example plugin besides the wall field (wall_field.cpp).
#include <c3to/cost_term.hpp>
#include <c3to/goal_selector.hpp>
#include <c3to/plugin.hpp>
#include <c3to/trajectory.hpp>

namespace example {

class NextWaypoint final : public c3to::GoalSelector {
 public:
  static void declare(c3to::ParamSchema& s);
  explicit NextWaypoint(const c3to::Params& p);
  c3to::LocalGoal select(const c3to::GoalQuery& q) const override;

 private:
  std::size_t lookahead_;
};

class AltitudeHold final : public c3to::CostTerm {
 public:
  static void declare(c3to::ParamSchema& s);
  explicit AltitudeHold(const c3to::Params& p);
  void setup(const c3to::PlanningContext& context) override;
  int num_residuals() const override { return samples_; }
  void evaluate(const Eigen::VectorXd& x, const c3to::FieldView& field, Eigen::Ref<Eigen::VectorXd> r,
                Eigen::MatrixXd* jacobian) const override;

 private:
  const c3to::Trajectory* trajectory_ = nullptr;
  double height_;
  int samples_;
};

}  // namespace example
