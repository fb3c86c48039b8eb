// The braking manoeuvre: decelerates within its limit along the given path and ends at rest.

#include "c3to/flight_motion.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace c3to::flight
