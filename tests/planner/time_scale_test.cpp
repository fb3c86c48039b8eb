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

TEST(TimeScale, StartsFromTheChordAtTheNominalSpeedOrVmax) {
  EXPECT_DOUBLE_EQ(planner::initial_time_scale(3.0, {1.5, kInf, kInf}), 2.0);
  EXPECT_DOUBLE_EQ(planner::initial_time_scale(3.0, {1.5, 1.0, kInf}), 3.0);
  EXPECT_GT(planner::initial_time_scale(0.0, {1.0, kInf, kInf}), 0.0) << "never a zero time scale";
}

TEST(TimeScale, ASpeedProfileOfAStraightLineIsItsConstantSpeed) {
  const unit::QuadraticTrajectory line;
  const planner::SpeedProfile p = planner::speed_profile(line, unit::quadratic(Vec3(2, 0, 0)), 2.0, 2.0, kInf);
  EXPECT_DOUBLE_EQ(p.mean_speed, 1.0);
  EXPECT_DOUBLE_EQ(p.max_speed, 1.0);
  EXPECT_DOUBLE_EQ(p.max_acceleration, 0.0);
  // Speeding up: v = (2 + 2 tau) / T; the horizon (1 s of T = 2 s) sees only tau <= 0.5.
  const Eigen::VectorXd faster = unit::quadratic(Vec3(2, 0, 0), Vec3(1, 0, 0));
  EXPECT_DOUBLE_EQ(planner::speed_profile(line, faster, 3.0, 2.0, kInf).max_speed, 2.0);
  EXPECT_DOUBLE_EQ(planner::speed_profile(line, faster, 3.0, 2.0, 1.0).max_speed, 1.5);
  EXPECT_DOUBLE_EQ(planner::speed_profile(line, faster, 3.0, 2.0, kInf).max_acceleration, 0.5);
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
