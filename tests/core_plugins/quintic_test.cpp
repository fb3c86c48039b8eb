#include "c3to/error.hpp"
#include "c3to/plugin_registry.hpp"
#include "c3to/trajectory.hpp"

#include <gtest/gtest.h>

#include <random>

namespace c3to {
namespace {

std::unique_ptr<Trajectory> make_quintic(PluginRegistry& registry, int degree = 5) {
  registry.load_search_path();
  Params params = Params::defaults(registry.find("quintic_polynomial")->schema);
  params.set("degree", std::int64_t{degree});
  return registry.create<Trajectory>("quintic_polynomial", params);
}

TEST(Quintic, HasThePapersFifteenParametersAndLayout) {
  PluginRegistry registry;
  auto trajectory = make_quintic(registry);
  ASSERT_EQ(trajectory->num_parameters(), 15);
  // c0..c4 are x's tau^5..tau^1, c5..c9 y's, c10..c14 z's.
  Eigen::VectorXd c = Eigen::VectorXd::Zero(15);
  c[0] = 1.0;   // x = tau^5
  c[8] = 2.0;   // y = 2 tau^2
  c[14] = 3.0;  // z = 3 tau
  const Vec3 p = trajectory->derivative(c, 0.5, 0);
  EXPECT_DOUBLE_EQ(p.x(), std::pow(0.5, 5));
  EXPECT_DOUBLE_EQ(p.y(), 2.0 * 0.25);
  EXPECT_DOUBLE_EQ(p.z(), 1.5);
  EXPECT_EQ(trajectory->derivative(c, 0.0, 0), Vec3::Zero());  // the start is fixed at the origin
  const std::vector<int> expected_regularised = {0, 1, 2, 3, 5, 6, 7, 8, 10, 11, 12, 13};
  EXPECT_EQ(trajectory->regularised_parameters(), expected_regularised);
  const auto coefficients = trajectory->coefficients(c);
  ASSERT_EQ(coefficients.size(), 3u);
  EXPECT_EQ(coefficients[0], (std::vector<double>{1, 0, 0, 0, 0, 0}));
  EXPECT_EQ(coefficients[1], (std::vector<double>{0, 0, 0, 2, 0, 0}));
}

TEST(Quintic, StraightLineReachesTheGoal) {
  PluginRegistry registry;
  auto trajectory = make_quintic(registry);
  const Vec3 goal(2.0, -1.0, 0.5);
  const Eigen::VectorXd c = trajectory->straight_line(goal, 0.8);
  EXPECT_TRUE(trajectory->derivative(c, 0.8, 0).isApprox(goal, 1e-14));
  for (int k : trajectory->regularised_parameters()) EXPECT_EQ(c[k], 0.0);
  EXPECT_THROW(trajectory->straight_line(goal, 0.0), Error);
}

// Derivatives in tau and Jacobians in the parameters, both against central differences.
TEST(Quintic, DerivativesAndJacobiansMatchFiniteDifferences) {
  PluginRegistry registry;
  for (int degree : {5, 3, 7}) {
    auto trajectory = make_quintic(registry, degree);
    std::mt19937 rng(degree);
    std::normal_distribution<double> normal(0.0, 2.0);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::VectorXd c(trajectory->num_parameters());
      for (int i = 0; i < c.size(); ++i) c[i] = normal(rng);
      const double tau = uniform(rng);
      for (int order = 0; order <= 3; ++order) {
        Eigen::Matrix3Xd jacobian;
        const Vec3 value = trajectory->derivative(c, tau, order, &jacobian);
        ASSERT_EQ(jacobian.cols(), c.size());
        const double h = 1e-6;
        for (int i = 0; i < c.size(); ++i) {
          Eigen::VectorXd plus = c, minus = c;
          plus[i] += h;
          minus[i] -= h;
          const Vec3 numeric =
              (trajectory->derivative(plus, tau, order) - trajectory->derivative(minus, tau, order)) / (2 * h);
          EXPECT_LT((numeric - jacobian.col(i)).norm(), 1e-6 * std::max(1.0, numeric.norm()));
        }
        const Vec3 by_tau = (trajectory->derivative(c, tau + h, order) - trajectory->derivative(c, tau - h, order)) / (2 * h);
        const Vec3 next = trajectory->derivative(c, tau, order + 1);
        EXPECT_LT((by_tau - next).norm(), 1e-6 * std::max(1.0, next.norm())) << "order " << order;
        (void)value;
      }
    }
  }
}

// With a fixed start the curve honours p'(0) and p''(0) for any free parameters, and the
// derivatives and Jacobians of the 9 remaining parameters still match finite differences.
TEST(Quintic, FixedStartHonoursVelocityAndAccelerationAndKeepsExactDerivatives) {
  PluginRegistry registry;
  for (int degree : {5, 3, 7}) {
    auto trajectory = make_quintic(registry, degree);
    TrajectoryStart start;
    start.fixed = true;
    start.velocity = Vec3(1.5, -0.25, 0.1);
    start.acceleration = Vec3(-0.3, 2.0, 0.0);
    trajectory->set_start(start);
    ASSERT_EQ(trajectory->num_parameters(), 3 * (degree - 2));
    EXPECT_EQ(trajectory->regularised_parameters().size(), static_cast<std::size_t>(3 * (degree - 3)));
    std::mt19937 rng(10 + degree);
    std::normal_distribution<double> normal(0.0, 2.0);
    std::uniform_real_distribution<double> uniform(0.05, 0.95);
    for (int trial = 0; trial < 10; ++trial) {
      Eigen::VectorXd c(trajectory->num_parameters());
      for (int i = 0; i < c.size(); ++i) c[i] = normal(rng);
      EXPECT_EQ(trajectory->derivative(c, 0.0, 0), Vec3::Zero());
      EXPECT_LT((trajectory->derivative(c, 0.0, 1) - start.velocity).norm(), 1e-15);
      EXPECT_LT((trajectory->derivative(c, 0.0, 2) - start.acceleration).norm(), 1e-15);
      const double tau = uniform(rng);
      const double h = 1e-6;
      for (int order = 0; order <= 3; ++order) {
        Eigen::Matrix3Xd jacobian;
        trajectory->derivative(c, tau, order, &jacobian);
        ASSERT_EQ(jacobian.cols(), c.size());
        for (int i = 0; i < c.size(); ++i) {
          Eigen::VectorXd plus = c, minus = c;
          plus[i] += h;
          minus[i] -= h;
          const Vec3 numeric =
              (trajectory->derivative(plus, tau, order) - trajectory->derivative(minus, tau, order)) / (2 * h);
          EXPECT_LT((numeric - jacobian.col(i)).norm(), 1e-6 * std::max(1.0, numeric.norm()));
        }
        const Vec3 by_tau = (trajectory->derivative(c, tau + h, order) - trajectory->derivative(c, tau - h, order)) / (2 * h);
        const Vec3 next = trajectory->derivative(c, tau, order + 1);
        EXPECT_LT((by_tau - next).norm(), 1e-6 * std::max(1.0, next.norm())) << "order " << order;
      }
      // The written coefficients reproduce the curve (fixed terms included).
      const auto axes = trajectory->coefficients(c);
      ASSERT_EQ(axes[0].size(), static_cast<std::size_t>(degree + 1));
      double x = 0.0;
      for (double coefficient : axes[0]) x = x * tau + coefficient;
      EXPECT_NEAR(x, trajectory->derivative(c, tau, 0).x(), 1e-12);
    }
    const Vec3 goal(2.0, -1.0, 0.5);
    EXPECT_TRUE(trajectory->derivative(trajectory->straight_line(goal, 1.0), 1.0, 0).isApprox(goal, 1e-12));
    start.fixed = false;
    trajectory->set_start(start);
    EXPECT_EQ(trajectory->num_parameters(), 3 * degree);
  }
  auto linear = make_quintic(registry, 2);
  TrajectoryStart fixed;
  fixed.fixed = true;
  EXPECT_THROW(linear->set_start(fixed), Error);
}

TEST(Quintic, RejectsAParameterVectorOfTheWrongSize) {
  PluginRegistry registry;
  auto trajectory = make_quintic(registry);
  EXPECT_THROW(trajectory->derivative(Eigen::VectorXd::Zero(14), 0.5, 0), Error);
}

}  // namespace
}  // namespace c3to
