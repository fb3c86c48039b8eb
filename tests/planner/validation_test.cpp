// Validation and the verdict on their own, on an analytic field: a sample inside an obstacle,
// the escape rule, unknown samples, a validation field's say, and the dynamic limits.

#include "planner/validation.hpp"
#include "planner/verdict.hpp"

#include "planner_support.hpp"
#include "unit_support.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace c3to {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const planner::ValidationRules kRules{0.05, 0.3, 0.01, kInf};
const unit::QuadraticTrajectory kLine;

/// A result from a standing start at the origin with time scale T, validated along x.
PlanResult validated(const DistanceField& field, const Eigen::VectorXd& x, double T = 2.0,
                     const planner::ValidationRules& rules = kRules, const DistanceField* judge = nullptr) {
  PlanResult r;
  r.duration_s = T;
  r.start_clearance = field.distance(Vec3::Zero());
  r.escape = r.start_clearance < rules.robot_radius;
  planner::Validator validator(rules);
  validator.validate(kLine, x, kLine.derivative(x, 1.0, 0, nullptr), field, judge, r);
  return r;
}

TEST(Validation, ASampleInsideAnObstacleFailsTheClearance) {
  const unit::SpheresField field({{Vec3(1.0, 0.0, 0.0), 0.2}});
  const PlanResult r = validated(field, unit::quadratic(Vec3(2, 0, 0)));
  EXPECT_NEAR(r.validation.samples, 41, 1) << "2 m at 5 cm, both ends";
  EXPECT_LE(r.validation.spacing_m, 0.05 + 1e-12);
  EXPECT_FALSE(r.validation.clearance_met);
  // The sample nearest the sphere's centre, at most half a spacing from it.
  EXPECT_NEAR(r.validation.min_clearance, -0.2, 0.026);
  EXPECT_NEAR(r.validation.min_clearance_tau, 0.5, 0.013);
  EXPECT_NEAR((r.validation.min_clearance_position - Vec3(1, 0, 0)).norm(), 0.0, 0.026);
  // The first sample within 0.3 m of the sphere: x > 0.5.
  EXPECT_GT(r.validation.first_short_tau, 0.25);
  EXPECT_LT(r.validation.first_short_tau, 0.3);
  EXPECT_EQ(r.min_clearance_planned, r.validation.min_clearance);
  EXPECT_NEAR(r.goal_error_m, 0.0, 1e-12);

  planner::VerdictRules rules;
  rules.robot_radius = 0.3;
  PlanResult judged = r;
  EXPECT_FALSE(planner::accept(judged, rules));
  EXPECT_EQ(judged.status, PlanStatus::kInCollision);
  EXPECT_NE(judged.message.find("enters an obstacle"), std::string::npos) << judged.message;
  EXPECT_FALSE(planner::geometry_passes(r, rules));
}

TEST(Validation, AClearLinePasses) {
  const unit::SpheresField field({{Vec3(1.0, 1.0, 0.0), 0.2}});
  PlanResult r = validated(field, unit::quadratic(Vec3(2, 0, 0)));
  EXPECT_TRUE(r.validation.clearance_met);
  EXPECT_NEAR(r.validation.min_clearance, 0.8, 1e-3);
  EXPECT_EQ(r.validation.unknown_samples, 0);
  EXPECT_EQ(r.validation.first_short_tau, -1.0);
  planner::VerdictRules rules;
  rules.robot_radius = 0.3;
  EXPECT_TRUE(planner::geometry_passes(r, rules));
  EXPECT_TRUE(planner::accept(r, rules));
  EXPECT_EQ(r.status, PlanStatus::kOk);
}

TEST(Validation, TheEscapeRule) {
  const std::vector<double> taus{0.0, 0.25, 0.5, 0.75};
  double first = -1.0;
  // From 0.1 m (robot radius 0.3) away from the obstacle and out of the radius: passes.
  EXPECT_TRUE(planner::clearance_met(Eigen::Vector4d(0.1, 0.12, 0.35, 0.4), taus, kRules, true, 0.1, first));
  EXPECT_EQ(first, -1.0);
  // Within the tolerance (0.01) of the start: passes; closer: fails there.
  EXPECT_TRUE(planner::clearance_met(Eigen::Vector4d(0.1, 0.091, 0.35, 0.4), taus, kRules, true, 0.1, first));
  EXPECT_FALSE(planner::clearance_met(Eigen::Vector4d(0.1, 0.085, 0.35, 0.4), taus, kRules, true, 0.1, first));
  EXPECT_EQ(first, 0.25);
  // Back within the radius after leaving it: fails, though never closer than the start.
  EXPECT_FALSE(planner::clearance_met(Eigen::Vector4d(0.1, 0.35, 0.2, 0.4), taus, kRules, true, 0.1, first));
  EXPECT_EQ(first, 0.5);
  // Not an escape: the first sample within the radius fails.
  EXPECT_FALSE(planner::clearance_met(Eigen::Vector4d(0.1, 0.35, 0.4, 0.4), taus, kRules, false, 0.1, first));
  EXPECT_EQ(first, 0.0);
  EXPECT_FALSE(planner::clearance_met(Eigen::VectorXd(), {}, kRules, false, 0.0, first)) << "no samples";
}

TEST(Validation, AnEscapeIsValidatedByTheEscapeRule) {
  // The start 0.1 m from a sphere at -x: flying away passes, flying at it fails.
  const unit::SpheresField field({{Vec3(-0.3, 0.0, 0.0), 0.2}});
  PlanResult away = validated(field, unit::quadratic(Vec3(2, 0, 0)));
  ASSERT_TRUE(away.escape);
  EXPECT_TRUE(away.validation.clearance_met);
  EXPECT_LT(away.validation.min_clearance, 0.3);
  PlanResult towards = validated(field, unit::quadratic(Vec3(-0.05, 0, 0)));
  EXPECT_FALSE(towards.validation.clearance_met);
  planner::VerdictRules rules;
  rules.robot_radius = 0.3;
  EXPECT_FALSE(planner::accept(towards, rules));
  EXPECT_NE(towards.message.find("the escape from a start"), std::string::npos) << towards.message;
}

TEST(Validation, UnknownSamplesAreCountedAndFailUnlessUnknownIsFree) {
  const unit::SpheresField field({}, 1.01);
  PlanResult r = validated(field, unit::quadratic(Vec3(2, 0, 0)));
  const int n = r.validation.samples;
  EXPECT_NEAR(r.validation.unknown_samples, n / 2, 1) << "x > 1.01: the samples of the second half";
  EXPECT_EQ(r.validation.unknown_share, static_cast<double>(r.validation.unknown_samples) / n);
  EXPECT_GT(r.validation.first_unknown_tau, 0.505);
  EXPECT_LT(r.validation.first_unknown_tau, 0.535);
  planner::VerdictRules rules;
  EXPECT_FALSE(planner::geometry_passes(r, rules));
  PlanResult refused = r;
  EXPECT_FALSE(planner::accept(refused, rules));
  EXPECT_EQ(refused.status, PlanStatus::kEntersUnknown);
  rules.unknown_is_free = true;
  EXPECT_TRUE(planner::accept(r, rules));
}

TEST(Validation, AValidationFieldDecidesWhereItObserved) {
  // The planning field reads an obstacle on the line; the validation field observed it clear.
  const unit::SpheresField planning({{Vec3(1.0, 0.0, 0.0), 0.2}});
  const unit::SpheresField judge({});
  const PlanResult r = validated(planning, unit::quadratic(Vec3(2, 0, 0)), 2.0, kRules, &judge);
  EXPECT_EQ(r.validation.judged_samples, r.validation.samples);
  EXPECT_TRUE(r.validation.clearance_met);
  EXPECT_FALSE(r.validation.planning_field_clearance_met);
  // Where it has not observed (unknown beyond x = 1), the planning field's reading stands.
  const unit::SpheresField partial({}, 0.5);
  const PlanResult half = validated(planning, unit::quadratic(Vec3(2, 0, 0)), 2.0, kRules, &partial);
  EXPECT_NEAR(half.validation.judged_samples, 11, 1) << "x <= 0.5";
  EXPECT_FALSE(half.validation.clearance_met);
}

TEST(Validation, TheDynamicLimitsOverTheLimitsHorizon) {
  const unit::SpheresField field({});
  // v = (2 + 2 tau) / T, a = 2 / T^2 for T = 2: at most 2 m/s and 0.5 m/s^2.
  const Eigen::VectorXd faster = unit::quadratic(Vec3(2, 0, 0), Vec3(1, 0, 0));
  PlanResult r = validated(field, faster);
  EXPECT_NEAR(r.max_speed, 2.0, 1e-12);
  EXPECT_NEAR(r.max_acceleration, 0.5, 1e-12);
  planner::VerdictRules rules;
  rules.v_max = 1.5;
  PlanResult refused = r;
  EXPECT_FALSE(planner::accept(refused, rules));
  EXPECT_EQ(refused.status, PlanStatus::kDynamicLimits);
  EXPECT_TRUE(planner::geometry_passes(refused, rules)) << "the geometry is not the limits";
  rules.v_max = 2.0;  // met with equality
  rules.a_max = 0.5;
  EXPECT_TRUE(planner::accept(r, rules)) << r.message;
  // Only the first second of the plan is flown before the next: there v <= 1.5 m/s.
  planner::ValidationRules horizon = kRules;
  horizon.limits_horizon_s = 1.0;
  EXPECT_NEAR(validated(field, faster, 2.0, horizon).max_speed, 1.5, 0.05);
  EXPECT_LE(validated(field, faster, 2.0, horizon).max_speed, 1.5);
}

TEST(Verdict, AMissedGoalIsReportedAfterTheClearanceAndKnownSpace) {
  const unit::SpheresField field({});
  PlanResult r = validated(field, unit::quadratic(Vec3(2, 0, 0)));
  r.goal_error_m = 0.2;
  planner::VerdictRules rules;
  EXPECT_FALSE(planner::geometry_passes(r, rules));
  EXPECT_FALSE(planner::accept(r, rules));
  EXPECT_EQ(r.status, PlanStatus::kGoalNotReached);
}

}  // namespace
}  // namespace c3to
