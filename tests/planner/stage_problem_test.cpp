// StageProblem: one batched field query per new point, world-frame points, the cost
// convention, constraints kept apart from the objective.

#include "term_support.hpp"

#include <gtest/gtest.h>

namespace c3to {
namespace {

using test::term;

std::vector<WeightedTerm> paper_main_stage(bool goal_as_constraint) {
  std::vector<WeightedTerm> t;
  t.push_back(WeightedTerm{"path_length", term("path_length"), 1.0, false});
  t.push_back(WeightedTerm{"esdf_barrier", term("esdf_barrier"), 3.0, false});
  t.push_back(WeightedTerm{"esdf_barrier", term("esdf_barrier", {{"samples", std::int64_t{9}}}), 1.0, false});
  t.push_back(WeightedTerm{"coefficient_smoothness", term("coefficient_smoothness"), 0.1, false});
  t.push_back(WeightedTerm{"goal", term("goal"), 1e4, goal_as_constraint});
  return t;
}

class StageProblemTest : public ::testing::Test {
 protected:
  std::unique_ptr<Trajectory> trajectory = test::quintic();
  test::RecordingField field{test::sphere_world()};
  PlanningContext context = test::context(*trajectory);
  Eigen::VectorXd x = trajectory->straight_line(Vec3(3.0, 0.1, -0.2));
};

TEST_F(StageProblemTest, OneBatchedQueryForAllTermsInTheWorldFrame) {
  StageProblem problem(paper_main_stage(false));
  problem.setup(context, field);
  EXPECT_EQ(problem.num_blocks(), 5);
  EXPECT_EQ(problem.num_residuals(), 15 + 4 + 8 + 12 + 3);
  ASSERT_TRUE(problem.prepare(x, true));
  EXPECT_EQ(field.calls, 1);
  ASSERT_EQ(field.last_points.cols(), 4 + 8);
  // First barrier's first point: tau = 1/5 on the straight line, plus the origin.
  EXPECT_LT((field.last_points.col(0) - (context.origin_world + 0.2 * Vec3(3.0, 0.1, -0.2))).norm(), 1e-12);
  // Second barrier's points follow: tau = 1/9.
  EXPECT_LT((field.last_points.col(4) - (context.origin_world + Vec3(3.0, 0.1, -0.2) / 9.0)).norm(), 1e-12);

  Eigen::VectorXd r(problem.block_size(1));
  Eigen::MatrixXd J;
  for (int b = 0; b < problem.num_blocks(); ++b) {
    r.resize(problem.block_size(b));
    problem.evaluate_block(b, x, r, &J);
  }
  EXPECT_EQ(field.calls, 1) << "blocks at the prepared point reuse the batch";
  EXPECT_EQ(problem.field_stats().calls, 1);
  EXPECT_EQ(problem.field_stats().points, 12);

  Eigen::VectorXd y = x;
  y[0] += 0.1;
  problem.cost(y, nullptr);
  problem.cost(y, nullptr);
  EXPECT_EQ(field.calls, 2) << "a new point queries once; the same point again is cached";
  Eigen::VectorXd gradient;
  problem.cost(y, &gradient);
  EXPECT_EQ(field.calls, 3) << "gradients were not queried at y yet";
}

TEST_F(StageProblemTest, CostIsTheWeightedSumOfSquaresAndGradientMatches) {
  StageProblem problem(paper_main_stage(false));
  problem.setup(context, field);
  x[2] += 0.4;
  x[7] -= 0.3;
  Eigen::VectorXd r, gradient;
  Eigen::MatrixXd J;
  ASSERT_TRUE(problem.evaluate(x, &r, &J));
  const double cost = problem.cost(x, &gradient);
  EXPECT_NEAR(cost, r.squaredNorm(), 1e-12 * cost);
  // Per block: weight * ||unweighted r||^2.
  Eigen::VectorXd goal_r(3);
  problem.evaluate_block(4, x, goal_r, nullptr);
  EXPECT_NEAR(goal_r.squaredNorm(), 1e4 * (trajectory->derivative(x, 1.0, 0) - context.goal).squaredNorm(), 1e-9);
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    Eigen::VectorXd xp = x, xm = x;
    xp[k] += 1e-6;
    xm[k] -= 1e-6;
    const double fd = (problem.cost(xp, nullptr) - problem.cost(xm, nullptr)) / 2e-6;
    EXPECT_NEAR(gradient[k], fd, 1e-5 * std::max(1.0, std::abs(fd))) << "parameter " << k;
  }
}

TEST_F(StageProblemTest, ConstraintTermsAreNotObjectiveBlocks) {
  StageProblem problem(paper_main_stage(true));
  problem.setup(context, field);
  EXPECT_EQ(problem.num_blocks(), 4);
  EXPECT_EQ(problem.num_constraints(), 3);
  EXPECT_EQ(problem.num_residuals(), 15 + 4 + 8 + 12);
  Eigen::VectorXd h;
  Eigen::MatrixXd H;
  Eigen::VectorXd off = x;
  off[4] += 0.5;  // x(tau) gains 0.5 tau: the end moves 0.5 m in x
  ASSERT_TRUE(problem.evaluate_constraints(off, &h, &H));
  EXPECT_NEAR(h[0], 0.5, 1e-12) << "constraints are unweighted";
  EXPECT_EQ(H.rows(), 3);
  EXPECT_NEAR(H(0, 4), 1.0, 1e-12);
}

TEST_F(StageProblemTest, NonFiniteFieldFailsThePrepare) {
  StageProblem problem(paper_main_stage(false));
  problem.setup(context, field);
  Eigen::VectorXd bad = x;
  bad[0] = std::numeric_limits<double>::quiet_NaN();
  // The analytic test field returns NaN distances for NaN points.
  EXPECT_FALSE(problem.prepare(bad, false));
  EXPECT_TRUE(std::isnan(problem.cost(bad, nullptr)));
  // Recorded with the first term that reads the field, until the next setup().
  EXPECT_TRUE(problem.non_finite());
  EXPECT_NE(problem.non_finite_reason().find("term 'esdf_barrier': the field returned a non-finite distance"),
            std::string::npos)
      << problem.non_finite_reason();
  EXPECT_FALSE(std::isnan(problem.cost(x, nullptr)));
  EXPECT_TRUE(problem.non_finite()) << "sticky for the stage";
  problem.setup(context, field);
  EXPECT_FALSE(problem.non_finite());
}

TEST_F(StageProblemTest, NonFiniteResidualsNameTheirTerm) {
  std::vector<WeightedTerm> t;
  t.push_back(WeightedTerm{"path_length", term("path_length"), 1.0, false});
  t.push_back(WeightedTerm{"esdf_barrier", term("esdf_barrier", {{"alpha", 10000.0}}), 3.0, false});
  StageProblem problem(std::move(t));
  problem.setup(context, field);
  EXPECT_TRUE(problem.prepare(x, true)) << "the field itself is finite";
  EXPECT_TRUE(std::isnan(problem.cost(x, nullptr)));
  EXPECT_EQ(problem.non_finite_reason(), "term 'esdf_barrier': non-finite residual");

  // Finite residuals whose weighted squares overflow.
  std::vector<WeightedTerm> huge;
  huge.push_back(WeightedTerm{"goal", term("goal"), 1e300, false});
  StageProblem overflow(std::move(huge));
  overflow.setup(context, field);
  Eigen::VectorXd r, far = x;
  far[4] += 1e10;  // the end 1e10 m from the goal: r = 1e160
  EXPECT_FALSE(overflow.evaluate(far, &r, nullptr));
  EXPECT_EQ(overflow.non_finite_reason(), "term 'goal': the weighted sum of squares overflows");
}

TEST_F(StageProblemTest, RejectsBadWeightsAndSizes) {
  std::vector<WeightedTerm> t;
  t.push_back(WeightedTerm{"goal", term("goal"), 0.0, false});
  EXPECT_THROW(StageProblem{std::move(t)}, Error);
  StageProblem problem(paper_main_stage(false));
  problem.setup(context, field);
  EXPECT_THROW(problem.prepare(Eigen::VectorXd::Zero(3), false), Error);
}

}  // namespace
}  // namespace c3to
