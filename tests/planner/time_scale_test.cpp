// The plan's time scale on its own: the first T, the stretch factor of a speed profile and the
// series of solves while T is stretched.

#include "planner/time_scale.hpp"

#include "unit_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace c3to {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const planner::TimeScaleLimits kNoLimits{1.0, kInf, kInf};

TEST(TimeScale, StartsFromTheChordAtTheNominalSpeedOrVmax) {
  EXPECT_DOUBLE_EQ(planner::initial_time_scale(3.0, {1.5, kInf, kInf}), 2.0);
  EXPECT_DOUBLE_EQ(planner::initial_time_scale(3.0, {1.5, 1.0, kInf}), 3.0);
  EXPECT_GT(planner::initial_time_scale(0.0, {1.0, kInf, kInf}), 0.0) << "never a zero time scale";
}

TEST(TimeScale, ASpeedProfileOfAStraightLineIsItsConstantSpeed) {
  const unit::QuadraticTrajectory line;
  const planner::SpeedProfile p = planner::speed_profile(line, unit::quadratic(Vec3(2, 0, 0)), 2.0, 2.0, kInf, kNoLimits);
  EXPECT_DOUBLE_EQ(p.mean_speed, 1.0);
  EXPECT_DOUBLE_EQ(p.max_speed, 1.0);
  EXPECT_DOUBLE_EQ(p.max_acceleration, 0.0);
  // Speeding up: v = (2 + 2 tau) / T; the horizon (1 s of T = 2 s) sees only tau <= 0.5.
  const Eigen::VectorXd faster = unit::quadratic(Vec3(2, 0, 0), Vec3(1, 0, 0));
  EXPECT_DOUBLE_EQ(planner::speed_profile(line, faster, 3.0, 2.0, kInf, kNoLimits).max_speed, 2.0);
  EXPECT_DOUBLE_EQ(planner::speed_profile(line, faster, 3.0, 2.0, 1.0, kNoLimits).max_speed, 1.5);
  EXPECT_DOUBLE_EQ(planner::speed_profile(line, faster, 3.0, 2.0, kInf, kNoLimits).max_acceleration, 0.5);
}

/// p(tau) = (x0 sin(pi tau), 0, 0): its acceleration peaks at tau = 0.5, |a| = x0 pi^2.
class SineTrajectory final : public Trajectory {
 public:
  int num_parameters() const override { return 1; }
  Vec3 derivative(const Eigen::VectorXd& x, double tau, int order, Eigen::Matrix3Xd* jacobian) const override {
    const double c = std::pow(M_PI, order) * (order % 4 == 0   ? std::sin(M_PI * tau)
                                              : order % 4 == 1 ? std::cos(M_PI * tau)
                                              : order % 4 == 2 ? -std::sin(M_PI * tau)
                                                               : -std::cos(M_PI * tau));
    if (jacobian) {
      jacobian->setZero(3, 1);
      (*jacobian)(0, 0) = c;
    }
    return Vec3(c * x[0], 0.0, 0.0);
  }
  Eigen::VectorXd straight_line(const Vec3& goal, double) const override { return Eigen::VectorXd::Constant(1, goal.x()); }
  std::vector<int> regularised_parameters() const override { return {}; }
  std::vector<std::vector<double>> coefficients(const Eigen::VectorXd&) const override { return {}; }
  std::unique_ptr<Trajectory> clone() const override { return std::make_unique<SineTrajectory>(*this); }
};

TEST(TimeScale, APeakBetweenTwoSamplesIsFoundNearALimit) {
  // Samples at 0.4 and 0.6 see 95 % of the acceleration's peak at 0.5; the vehicle flies all of
  // it. Near a limit the peak between them is found; far from every limit the samples' own
  // largest is kept (the search would cost evaluations and decide nothing).
  const SineTrajectory sine;
  const Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 1.0);
  const auto acceleration = [&](double tau) { return sine.derivative(x, tau, 2, nullptr).norm(); };
  const std::vector<double> taus{0.0, 0.4, 0.6, 1.0};
  std::vector<double> values;
  for (double tau : taus) values.push_back(acceleration(tau));
  const double peak = M_PI * M_PI, sampled = peak * std::sin(0.4 * M_PI);
  EXPECT_NEAR(planner::refined_peak(taus, values, 0.9 * peak, acceleration), peak, 1e-6 * peak);
  EXPECT_DOUBLE_EQ(planner::refined_peak(taus, values, kInf, acceleration), sampled);
  EXPECT_DOUBLE_EQ(planner::refined_peak(taus, values, 1.1 * peak, acceleration), sampled);
  // Through the time scale's profile: 4 samples at 0, 1/3, 2/3, 1 (T = 1 s).
  const planner::TimeScaleLimits near{1.0, kInf, 0.95 * peak};  // the samples read 87 % of the peak: within 90 % of it
  EXPECT_NEAR(planner::speed_profile(sine, x, 2.0, 1.0, kInf, near, 4).max_acceleration, peak, 1e-6 * peak);
  EXPECT_NEAR(planner::speed_profile(sine, x, 2.0, 1.0, kInf, kNoLimits, 4).max_acceleration,
              peak * std::sin(M_PI / 3.0), 1e-9);
}

TEST(TimeScale, TheStretchFixesTheWorstOfMeanSpeedSpeedAndAcceleration) {
  const planner::SpeedProfile p{2.2, 3.0, 8.0};
  EXPECT_DOUBLE_EQ(planner::stretch_factor(p, {1.0, kInf, kInf}), 2.0) << "mean 2.2 against 1.1";
  EXPECT_DOUBLE_EQ(planner::stretch_factor(p, {1.0, 1.0, kInf}), 3.0);
  EXPECT_DOUBLE_EQ(planner::stretch_factor(p, {1.0, kInf, 0.5}), 4.0) << "accelerations scale with 1 / T^2";
  EXPECT_DOUBLE_EQ(planner::stretch_factor({0.5, 0.5, 0.1}, {1.0, 1.0, 1.0}), 1.0);
}

TEST(TimeScale, TheSearchStretchesUntilASolvePassesAtMostFourTimes) {
  std::vector<double> Ts;
  std::vector<int> ns;
  const std::vector<double> stretches{2.0, 1.5, 1.0, 3.0};
  EXPECT_TRUE(planner::search_time_scale(1.0, [&](double T, int n, double& stretch) {
    Ts.push_back(T);
    ns.push_back(n);
    stretch = stretches[Ts.size() - 1];
    return true;
  }));
  ASSERT_EQ(Ts.size(), 3u) << "the third solve needed no stretch";
  EXPECT_DOUBLE_EQ(Ts[1], 2.04);
  EXPECT_DOUBLE_EQ(Ts[2], 2.04 * 1.53);
  EXPECT_EQ(ns, (std::vector<int>{1, 2, 3}));

  int solves = 0;
  EXPECT_TRUE(planner::search_time_scale(1.0, [&](double, int, double& stretch) {
    ++solves;
    stretch = 2.0;
    return true;
  }));
  EXPECT_EQ(solves, planner::kMaxTimeScaleSolves);
}

TEST(TimeScale, AFailedSolveEndsTheSearch) {
  int solves = 0;
  EXPECT_FALSE(planner::search_time_scale(1.0, [&](double, int n, double& stretch) {
    ++solves;
    stretch = 2.0;
    return n < 2;
  }));
  EXPECT_EQ(solves, 2);
}

}  // namespace
}  // namespace c3to
