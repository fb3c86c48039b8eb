// The braking manoeuvre: decelerates within its limit along the given path and ends at rest.

#include "c3to/flight_motion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace c3to::flight {
namespace {

TEST(BrakingMotion, StopsWithinTheDecelerationAlongThePath) {
  VehicleState state;
  state.position = Vec3(1, 2, 1.5);
  state.velocity = Vec3(1.2, 0, 0);
  // A path that bends: 0.1 m straight, then along +y.
  std::vector<Vec3> path{state.position, state.position + Vec3(0.1, 0, 0), state.position + Vec3(0.1, 1.0, 0)};
  const double a = 3.0;
  const BrakingMotion braking(state, path, a);
  const double stop = 1.2 / a;
  EXPECT_NEAR(braking.stop_time(), stop, 1e-12);
  double previous_speed = 1.2;
  for (double t = 0.0; t < stop + 0.5; t += 0.01) {
    const VehicleState s = braking.at(t);
    EXPECT_LE(s.acceleration.norm(), a + 1e-12);
    EXPECT_LE(s.velocity.norm(), previous_speed + 1e-12);
    previous_speed = s.velocity.norm();
  }
  const VehicleState end = braking.at(stop + 1.0);
  EXPECT_EQ(end.velocity, Vec3::Zero());
  EXPECT_EQ(end.acceleration, Vec3::Zero());
  // Braking distance v^2 / (2 a) = 0.24 m along the path: 0.1 m in x, then 0.14 m in y.
  EXPECT_LT((end.position - (state.position + Vec3(0.1, 0.14, 0))).norm(), 1e-9);
  EXPECT_LT((braking.at(0.0).velocity - state.velocity).norm(), 1e-12);
}

TEST(BrakingMotion, WithoutAPathBrakesStraightAlongTheVelocityAndAtRestHolds) {
  VehicleState state;
  state.velocity = Vec3(0, -2, 0);
  const BrakingMotion braking(state, {}, 4.0);
  EXPECT_LT((braking.at(10.0).position - Vec3(0, -0.5, 0)).norm(), 1e-12);
  VehicleState rest;
  rest.position = Vec3(3, 3, 3);
  const BrakingMotion hold(rest, {}, 4.0);
  EXPECT_EQ(hold.at(5.0).position, rest.position);
  EXPECT_EQ(hold.at(5.0).velocity, Vec3::Zero());
}


/// Samples `braking` every dt up to its stop and beyond: the largest acceleration and the largest
/// acceleration change per second between samples, and whether the speed ever grew after it
/// began to fall.
struct Profile {
  double max_acceleration = 0.0, max_jerk = 0.0;
  double min_speed_before_stop = 1e9;
};
Profile profile(const BrakingMotion& braking, double dt) {
  Profile p;
  VehicleState previous = braking.at(0.0);
  for (double t = dt; t < braking.stop_time() + 0.2; t += dt) {
    const VehicleState s = braking.at(t);
    p.max_acceleration = std::max(p.max_acceleration, s.acceleration.norm());
    p.max_jerk = std::max(p.max_jerk, (s.acceleration - previous.acceleration).norm() / dt);
    if (t < braking.stop_time() - dt) p.min_speed_before_stop = std::min(p.min_speed_before_stop, s.velocity.norm());
    previous = s;
  }
  return p;
}

TEST(BrakingMotion, AJerkLimitStartsFromTheStatesAccelerationAndEndsAtRestWithoutAStep) {
  // Flying at 1.5 m/s and still speeding up at 1 m/s^2 along the velocity.
  VehicleState state;
  state.position = Vec3(0, 0, 1.5);
  state.velocity = Vec3(1.5, 0, 0);
  state.acceleration = Vec3(1.0, 0, 0);
  const double a_max = 3.0, jerk = 30.0;
  const BrakingMotion braking(state, {}, a_max, jerk);
  const VehicleState begin = braking.at(0.0);
  EXPECT_LT((begin.velocity - state.velocity).norm(), 1e-12);
  EXPECT_LT((begin.acceleration - state.acceleration).norm(), 1e-12) << "no step when braking begins";
  const Profile p = profile(braking, 1e-3);
  EXPECT_LE(p.max_acceleration, a_max + 1e-9);
  EXPECT_GT(p.max_acceleration, a_max - 1e-6) << "long enough a stop for the full deceleration";
  EXPECT_LE(p.max_jerk, jerk * (1.0 + 1e-6));
  EXPECT_GT(p.min_speed_before_stop, 0.0);
  const VehicleState end = braking.at(braking.stop_time() + 1.0);
  EXPECT_EQ(end.velocity, Vec3::Zero());
  EXPECT_EQ(end.acceleration, Vec3::Zero());
  EXPECT_LT(braking.at(braking.stop_time() - 1e-4).acceleration.norm(), jerk * 1e-4 + 1e-9) << "no step at rest";
  // Longer than the instant step's v^2 / (2 a_max), by what the ramps cost.
  const BrakingMotion instant(state, {}, a_max);
  EXPECT_GT(end.position.x(), instant.at(10.0).position.x());
  EXPECT_LT(end.position.x(), instant.at(10.0).position.x() + 0.5);
  // A sideways acceleration (a curve) does not brake: only its part along the velocity counts.
  state.acceleration = Vec3(0, 2.0, 0);
  EXPECT_NEAR(BrakingMotion(state, {}, a_max, jerk).at(0.0).acceleration.norm(), 0.0, 1e-12);
}

TEST(BrakingMotion, AShortStopPeaksBelowTheDecelerationAndAHardBrakeEasesOff) {
  VehicleState slow;
  slow.velocity = Vec3(0.1, 0, 0);  // too slow for the full 3 m/s^2 at 30 m/s^3: peaks at sqrt(3)
  const BrakingMotion gentle(slow, {}, 3.0, 30.0);
  const Profile g = profile(gentle, 1e-4);
  EXPECT_NEAR(g.max_acceleration, std::sqrt(30.0 * 0.1), 30.0 * 1e-4);  // within one sample step
  EXPECT_LE(g.max_jerk, 30.0 * (1.0 + 1e-6));
  EXPECT_EQ(gentle.at(gentle.stop_time() + 0.1).velocity, Vec3::Zero());
  // Already decelerating at 2.5 m/s^2 with 0.05 m/s left: easing off at 30 m/s^3 would reverse
  // the vehicle, so the jerk is what stops it exactly at rest.
  VehicleState hard;
  hard.velocity = Vec3(0.05, 0, 0);
  hard.acceleration = Vec3(-2.5, 0, 0);
  const BrakingMotion easing(hard, {}, 3.0, 30.0);
  EXPECT_LT((easing.at(0.0).acceleration - hard.acceleration).norm(), 1e-12);
  const Profile e = profile(easing, 1e-4);
  EXPECT_LE(e.max_acceleration, 2.5 + 1e-9);
  EXPECT_GE(e.min_speed_before_stop, 0.0);
  EXPECT_NEAR(easing.stop_time(), 2.0 * 0.05 / 2.5, 1e-12);
  EXPECT_NEAR(easing.at(1.0).position.x(), 0.05 * 0.04 - 2.5 * 0.04 * 0.04 / 2.0 + 2.5 * 2.5 / (2.0 * 0.05) * std::pow(0.04, 3) / 6.0, 1e-12);
  // At rest but accelerating: moves along the acceleration, then stops.
  VehicleState starting;
  starting.acceleration = Vec3(0, 0, 1.0);
  const BrakingMotion from_rest(starting, {}, 3.0, 30.0);
  EXPECT_GT(from_rest.at(10.0).position.z(), 0.0);
  EXPECT_EQ(from_rest.at(10.0).velocity, Vec3::Zero());
}

}  // namespace
}  // namespace c3to::flight
