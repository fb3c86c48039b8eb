// Every built-in term: analytic Jacobian against central finite differences, and the value
// against the formula it implements.

#include "term_support.hpp"

#include "c3to/jacobian_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace c3to {
namespace {

using test::term;

struct Case {
  std::string label;
  std::string name;
  std::vector<std::pair<std::string, ParamValue>> params;
};

std::ostream& operator<<(std::ostream& os, const Case& c) { return os << c.label; }

class TermJacobian : public ::testing::TestWithParam<Case> {};

TEST_P(TermJacobian, MatchesFiniteDifferences) {
  const auto trajectory = test::quintic();
  test::RecordingField field(test::sphere_world());
  std::vector<WeightedTerm> terms;
  terms.push_back(WeightedTerm{GetParam().name, term(GetParam().name, GetParam().params), 2.5, false});
  StageProblem problem(std::move(terms));
  problem.setup(test::context(*trajectory), field);

  std::mt19937 rng(7);
  std::normal_distribution<double> normal(0.0, 0.6);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd x = trajectory->straight_line(Vec3(3.0, 0.1, -0.2));
    for (Eigen::Index i = 0; i < x.size(); ++i) x[i] += normal(rng);

    Eigen::VectorXd r;
    Eigen::MatrixXd J;
    ASSERT_TRUE(problem.evaluate(x, &r, &J));
    ASSERT_EQ(J.rows(), problem.num_residuals());
    ASSERT_EQ(J.cols(), 15);
    const double h = 1e-6;
    Eigen::MatrixXd fd(J.rows(), J.cols());
    for (Eigen::Index k = 0; k < x.size(); ++k) {
      Eigen::VectorXd xp = x, xm = x, rp, rm;
      xp[k] += h;
      xm[k] -= h;
      ASSERT_TRUE(problem.evaluate(xp, &rp, nullptr));
      ASSERT_TRUE(problem.evaluate(xm, &rm, nullptr));
      fd.col(k) = (rp - rm) / (2 * h);
    }
    const double scale = std::max(1.0, J.cwiseAbs().maxCoeff());
    EXPECT_LT((J - fd).cwiseAbs().maxCoeff(), 1e-6 * scale) << GetParam().label << " trial " << trial << "\nJ\n"
                                                              << J << "\nFD\n" << fd;
  }
}

// The helper plugin authors get (c3to/jacobian_check.hpp) agrees on every built-in term.
TEST_P(TermJacobian, ThePublicJacobianCheckPassesIt) {
  const auto trajectory = test::quintic();
  test::RecordingField field(test::sphere_world());
  const auto t = term(GetParam().name, GetParam().params);
  const PlanningContext context = test::context(*trajectory);
  t->setup(context);
  Eigen::VectorXd x = trajectory->straight_line(Vec3(3.0, 0.1, -0.2));
  x += Eigen::VectorXd::Constant(x.size(), 0.05);
  const JacobianCheck check = check_jacobian(*t, x, &field, context.origin_world);
  EXPECT_LT(check.max_error, 1e-6) << GetParam().label << " at (" << check.worst_row << ", " << check.worst_col << ")";
  EXPECT_EQ(check.analytic.cols(), 15);
}

// norm l1 is smooth where |c| is not: its Jacobian matches finite differences also at c = 0 and
// where c is of the order of eps, in the curved part of the approximation.
TEST(CoefficientSmoothnessL1, TheJacobianHoldsAtZeroAndNearEpsilon) {
  const auto trajectory = test::quintic();
  const auto t = term("coefficient_smoothness", {{"norm", std::string("l1")}, {"l1_epsilon", 1e-3}});
  const PlanningContext context = test::context(*trajectory);
  t->setup(context);
  Eigen::VectorXd x = trajectory->straight_line(Vec3(3.0, 0.1, -0.2));
  const std::vector<int> regularised = trajectory->regularised_parameters();
  const double values[] = {0.0, 1e-3, -1e-3, 3e-4, -2.5e-3, 1e-2};
  for (std::size_t k = 0; k < regularised.size(); ++k) x[regularised[k]] = values[k % 6];
  const JacobianCheck check = check_jacobian(*t, x, nullptr, context.origin_world, 1e-7);
  EXPECT_LT(check.max_error, 1e-6) << "at (" << check.worst_row << ", " << check.worst_col << ")";
  // At c = 0 the slope is 1 / sqrt(2 eps): finite.
  EXPECT_NEAR(check.analytic(0, regularised[0]), 1.0 / std::sqrt(2e-3), 1e-9);
}

// A term whose Jacobian is wrong by a factor 2 on parameter 3: r = x_3^2, claimed dr/dx_3 = x_3.
class WrongJacobian final : public CostTerm {
 public:
  void setup(const PlanningContext&) override {}
  int num_residuals() const override { return 1; }
  void evaluate(const Eigen::VectorXd& x, const FieldView&, Eigen::Ref<Eigen::VectorXd> r,
                Eigen::MatrixXd* jacobian) const override {
    r[0] = x[3] * x[3];
    if (jacobian) {
      jacobian->setZero();
      (*jacobian)(0, 3) = x[3];
    }
  }
};

TEST(JacobianCheck, FindsTheWrongEntry) {
  const WrongJacobian t;
  const JacobianCheck check = check_jacobian(t, Eigen::VectorXd::Constant(15, 2.0));
  EXPECT_NEAR(check.max_error, 2.0 / 4.0, 1e-6);  // |2 - 4| / max(1, 4)
  EXPECT_EQ(check.worst_row, 0);
  EXPECT_EQ(check.worst_col, 3);
}

INSTANTIATE_TEST_SUITE_P(
    BuiltinTerms, TermJacobian,
    ::testing::Values(Case{"waypoint_fit", "waypoint_fit", {}},
                      Case{"coefficient_smoothness", "coefficient_smoothness", {}},
                      Case{"coefficient_smoothness_l1", "coefficient_smoothness", {{"norm", std::string("l1")}}},
                      Case{"coefficient_smoothness_l1_tight", "coefficient_smoothness",
                           {{"norm", std::string("l1")}, {"l1_epsilon", 1e-6}}},
                      Case{"path_length_chords", "path_length", {}},
                      Case{"path_length_arc", "path_length", {{"mode", std::string("arc_length")}, {"samples", std::int64_t{8}}}},
                      Case{"esdf_barrier", "esdf_barrier", {{"samples", std::int64_t{12}}}},
                      Case{"esdf_barrier_sigma", "esdf_barrier", {{"sigma", 2.5}, {"alpha", 2.0}}},
                      Case{"esdf_barrier_spacing", "esdf_barrier", {{"spacing", 0.25}}},
                      Case{"goal", "goal", {}},
                      Case{"dynamic_limits_active", "dynamic_limits", {{"v_max", 0.01}, {"a_max", 0.01}}},
                      Case{"dynamic_limits_inactive", "dynamic_limits", {{"v_max", 1e3}, {"a_max", 1e3}}},
                      Case{"jerk_smoothness", "jerk_smoothness", {}},
                      Case{"rest_at_goal", "rest_at_goal", {}}),
    [](const ::testing::TestParamInfo<Case>& info) { return info.param.label; });

/// cost of a single term with weight w at x.
double term_cost(const std::string& name, const std::vector<std::pair<std::string, ParamValue>>& params, double w,
                 const Eigen::VectorXd& x, const PlanningContext& c, const DistanceField& field) {
  std::vector<WeightedTerm> terms;
  terms.push_back(WeightedTerm{name, term(name, params), w, false});
  StageProblem problem(std::move(terms));
  problem.setup(c, field);
  return problem.cost(x, nullptr);
}

class TermValue : public ::testing::Test {
 protected:
  void SetUp() override {
    x = trajectory->straight_line(Vec3(3.0, 0.1, -0.2));
    std::mt19937 rng(3);
    std::normal_distribution<double> normal(0.0, 0.5);
    for (Eigen::Index i = 0; i < x.size(); ++i) x[i] += normal(rng);
  }
  Vec3 p(double tau, int order = 0) const { return trajectory->derivative(x, tau, order); }

  std::unique_ptr<Trajectory> trajectory = test::quintic();
  test::RecordingField field{test::sphere_world()};
  World world = test::sphere_world();
  PlanningContext c = test::context(*trajectory);
  Eigen::VectorXd x;
};

TEST_F(TermValue, EsdfBarrierIsThePapersF12OverTheWholeOpenInterval) {
  for (int n : {2, 5, 7}) {
    double expected = 0.0;
    for (int j = 1; j <= n - 1; ++j) {
      const double o = world.distance(c.origin_world + p(static_cast<double>(j) / n));
      expected += std::exp(-4.0 * (o - 1.5));
    }
    expected *= 3.0 / (n - 1);
    EXPECT_NEAR(term_cost("esdf_barrier", {{"samples", std::int64_t{n}}}, 3.0, x, c, field), expected, 1e-9 * expected);
    // The last sample is tau = (n-1)/n: nothing before the goal is skipped.
    EXPECT_EQ(field.last_points.cols(), n - 1);
    EXPECT_LT((field.last_points.col(n - 2) - (c.origin_world + p((n - 1.0) / n))).norm(), 1e-12);
  }
}

TEST_F(TermValue, EsdfBarrierSpacingSamplesEveryFewCentimetresOfTheInitialArc) {
  // The solve starts from the curved x: its samples lie 0.2 m apart along that arc, and the
  // count follows the arc's length.
  c.initial_parameters = &x;
  auto barrier = term("esdf_barrier", {{"spacing", 0.2}});
  barrier->setup(c);
  double length = 0.0;
  for (int k = 1; k <= 4000; ++k) length += (p(k / 4000.0) - p((k - 1) / 4000.0)).norm();
  const int intervals = static_cast<int>(std::ceil(length / 0.2));
  ASSERT_EQ(barrier->num_field_points(), intervals - 1) << "interior samples of " << length << " m";
  ASSERT_EQ(barrier->num_residuals(), intervals - 1);
  Points points(3, barrier->num_field_points());
  barrier->field_points(x, points);
  Vec3 previous = p(0.0);
  for (Eigen::Index k = 0; k < points.cols(); ++k) {
    EXPECT_NEAR((points.col(k) - previous).norm(), length / intervals, 0.01) << "sample " << k;
    previous = points.col(k);
  }
  EXPECT_NEAR((p(1.0) - previous).norm(), length / intervals, 0.01);

  // The value is f12 at those samples, normalised by their count.
  double expected = 0.0;
  for (Eigen::Index k = 0; k < points.cols(); ++k) {
    expected += std::exp(-4.0 * (world.distance(c.origin_world + points.col(k)) - 1.5));
  }
  expected *= 3.0 / static_cast<double>(points.cols());
  EXPECT_NEAR(term_cost("esdf_barrier", {{"spacing", 0.2}}, 3.0, x, c, field), expected, 1e-9 * expected);

  // Without initial parameters: the straight line to the goal (3.0083 m here).
  c.initial_parameters = nullptr;
  barrier->setup(c);
  EXPECT_EQ(barrier->num_field_points(), 15);  // ceil(3.0083 / 0.2) - 1
}

TEST_F(TermValue, PathLengthSquaredChordsAndArcLength) {
  double chords = 0.0;
  for (int j = 1; j <= 5; ++j) chords += (p(j / 5.0) - p((j - 1) / 5.0)).squaredNorm();
  EXPECT_NEAR(term_cost("path_length", {}, 1.0, x, c, field), chords, 1e-12);

  // Arc length of a straight line at uneven speed is its length.
  Eigen::VectorXd line = trajectory->straight_line(Vec3(3, 4, 0));
  line[3] = 0.7;  // c3 tau^2 on x: x(tau) = 0.7 tau^2 + 3 tau stays monotone
  line[8] = 0.7 * 4.0 / 3.0;
  const double length = (trajectory->derivative(line, 1.0, 0)).norm();
  EXPECT_NEAR(term_cost("path_length", {{"mode", std::string("arc_length")}, {"samples", std::int64_t{10}}}, 1.0,
                        line, c, field),
              length, 1e-6);
}

TEST_F(TermValue, WaypointGoalAndSmoothness) {
  double waypoints = 0.0;
  for (std::size_t i = 0; i < c.waypoints.size(); ++i) waypoints += (p(c.waypoint_taus[i]) - c.waypoints[i]).squaredNorm();
  EXPECT_NEAR(term_cost("waypoint_fit", {}, 10.0, x, c, field), 10.0 * waypoints, 1e-9);
  EXPECT_NEAR(term_cost("goal", {}, 1e4, x, c, field), 1e4 * (p(1.0) - c.goal).squaredNorm(), 1e-6);
  double smooth = 0.0;
  for (int i : trajectory->regularised_parameters()) smooth += x[i] * x[i];
  EXPECT_NEAR(term_cost("coefficient_smoothness", {}, 0.1, x, c, field), 0.1 * smooth, 1e-12);
  EXPECT_EQ(trajectory->regularised_parameters().size(), 12u);  // orders >= 2 of 3 quintics

  // norm l1: the paper's sum of absolute values, smoothed: sum (sqrt(c^2 + eps^2) - eps).
  for (const double eps : {1e-3, 1e-6}) {
    double l1 = 0.0, smoothed = 0.0;
    for (int i : trajectory->regularised_parameters()) {
      l1 += std::abs(x[i]);
      smoothed += std::sqrt(x[i] * x[i] + eps * eps) - eps;
    }
    const double cost = term_cost("coefficient_smoothness", {{"norm", std::string("l1")}, {"l1_epsilon", eps}}, 0.1, x, c, field);
    EXPECT_NEAR(cost, 0.1 * smoothed, 1e-12 * std::max(1.0, smoothed));
    EXPECT_NEAR(cost, 0.1 * l1, 0.1 * 12 * eps);  // within eps per coefficient of the paper's sum
  }
}

TEST_F(TermValue, JerkIntegralIsExactForAQuintic) {
  // Simpson on a fine grid as the reference for the integral of |p'''|^2.
  const int n = 2000;
  double integral = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double weight = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
    integral += weight * p(static_cast<double>(k) / n, 3).squaredNorm();
  }
  integral /= 3.0 * n;
  EXPECT_NEAR(term_cost("jerk_smoothness", {}, 1.0, x, c, field), integral, 1e-8 * integral);
}

TEST_F(TermValue, RestAtGoalIsTheEndVelocityAndAccelerationOnlyAtTheFinalGoal) {
  const double T = 2.5;
  c.duration = T;
  const double expected = p(1.0, 1).squaredNorm() / (T * T) + p(1.0, 2).squaredNorm() / std::pow(T, 4);
  ASSERT_GT(expected, 1e-3);
  EXPECT_NEAR(term_cost("rest_at_goal", {}, 2.0, x, c, field), 2.0 * expected, 1e-12 * expected);
  c.goal_is_final = false;  // a local goal on the way: the vehicle flies on through it
  auto t = term("rest_at_goal");
  t->setup(c);
  EXPECT_EQ(t->num_residuals(), 0);
  EXPECT_EQ(term_cost("rest_at_goal", {}, 2.0, x, c, field), 0.0);
}

TEST_F(TermValue, DynamicLimitsHinge) {
  // The time scale is the context's (the planner's one T); limits far above: no cost. Tight: positive.
  EXPECT_EQ(term_cost("dynamic_limits", {{"v_max", 1e3}, {"a_max", 1e3}}, 1.0, x, c, field), 0.0);
  const double T = 2.0;
  c.duration = T;
  const double v_max = 0.5;
  double expected = 0.0;
  for (int k = 0; k < 11; ++k) {
    const double tau = k / 10.0;
    expected += std::pow(std::max(0.0, p(tau, 1).norm() / T - v_max), 2);
    expected += std::pow(std::max(0.0, p(tau, 2).norm() / (T * T) - 1e3), 2);
  }
  EXPECT_NEAR(term_cost("dynamic_limits", {{"v_max", v_max}, {"a_max", 1e3}}, 1.0, x, c, field), expected,
              1e-9 * std::max(1.0, expected));
  EXPECT_GT(expected, 0.0);
}

}  // namespace
}  // namespace c3to
