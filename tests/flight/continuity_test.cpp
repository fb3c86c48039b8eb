// Planning from a vehicle state: the trajectory starts with the state's velocity and
// acceleration, consecutive plans join continuously, one time scale, and dynamic limits are
// part of validation.

#include "planner_support.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace c3to {
namespace {

struct S1 {
  Scenario scenario = load_scenario(test::kS1);
  PipelineConfig config = test::pipeline("ceres.yaml", test::kS1);
  std::shared_ptr<FieldSource> source = create_field(config, test::registry());
};

double relative(const Vec3& a, const Vec3& b) { return (a - b).norm() / std::max(b.norm(), 1e-3); }

TEST(PlanFromState, HonoursVelocityAndAccelerationAndJoinsConsecutivePlans) {
  S1 s;
  Planner planner(s.config, test::registry());
  VehicleState state;
  state.position = s.scenario.start;
  state.velocity = Vec3(0.8, 0.1, 0.0);
  state.acceleration = Vec3(0.2, -0.3, 0.05);
  const PlanResult first = planner.plan(state, s.scenario.path, *s.source->snapshot());
  ASSERT_TRUE(first.success) << first.report();
  EXPECT_TRUE(first.trajectory_start.fixed);
  EXPECT_EQ(planner.trajectory().num_parameters(), 9);
  const TrajectorySample at0 = first.sample_at(0.0);
  EXPECT_LE(relative(at0.velocity, state.velocity), 1e-12);
  EXPECT_LE(relative(at0.acceleration, state.acceleration), 1e-12);
  EXPECT_LT((at0.position - state.position).norm(), 1e-12);

  // Fly 0.5 s, replan from there with a warm start: velocity and acceleration are continuous.
  const TrajectorySample flown = first.sample_at(0.5);
  const VehicleState next{flown.position, flown.velocity, flown.acceleration};
  const PlanResult second = planner.plan(next, s.scenario.path, *s.source->snapshot(), WarmStart{&first, 0.5});
  ASSERT_TRUE(second.success) << second.report();
  EXPECT_TRUE(second.warm_started);
  const TrajectorySample joined = second.sample_at(0.0);
  EXPECT_LE(relative(joined.velocity, flown.velocity), 1e-6);
  EXPECT_LE(relative(joined.acceleration, flown.acceleration), 1e-6);
  // The first plan is still evaluated with its own start constraint after the second one.
  EXPECT_LT((first.sample_at(0.5).position - flown.position).norm(), 1e-12);
}

// Velocities and accelerations of samples are the time derivatives of the positions.
TEST(PlanFromState, SampledDerivativesMatchFiniteDifferencesInTime) {
  S1 s;
  Planner planner(s.config, test::registry());
  VehicleState state;
  state.position = s.scenario.start;
  state.velocity = Vec3(1.0, 0.0, 0.0);
  const PlanResult r = planner.plan(state, s.scenario.path, *s.source->snapshot());
  ASSERT_TRUE(r.success) << r.report();
  const double h = 1e-5;
  for (double t : {0.1, 0.37 * r.duration_s, 0.8 * r.duration_s}) {
    const TrajectorySample s0 = r.sample_at(t), sp = r.sample_at(t + h), sm = r.sample_at(t - h);
    EXPECT_LT(((sp.position - sm.position) / (2 * h) - s0.velocity).norm(), 1e-6 * std::max(1.0, s0.velocity.norm()));
    EXPECT_LT(((sp.velocity - sm.velocity) / (2 * h) - s0.acceleration).norm(), 1e-5 * std::max(1.0, s0.acceleration.norm()));
  }
}

// One time scale: the plan's mean speed is the nominal speed (within 10 %), also for a short plan
// from a state that forces a detour, and the paper's free-start plan keeps its 15 parameters.
TEST(PlanFromState, ShortPlansAreNotFastOnes) {
  S1 s;
  PlannerOptions options;
  options.nominal_speed = 1.0;
  Planner planner(s.config, test::registry(), options);
  // States of a flight along S1 (beside the pole, and past it), at rest and moving.
  const std::vector<VehicleState> states = {
      {Vec3(0.06, -0.86, 1.56), Vec3(0.21, -0.7, 0.07), Vec3::Zero()},
      {Vec3(2.39, -1.81, 1.79), Vec3(0.83, 0.35, 0.08), Vec3(0.1, 0.2, 0.0)},
      {Vec3(5.0, 0.0, 1.5), Vec3::Zero(), Vec3::Zero()}};
  for (const VehicleState& state : states) {
    const PlanResult r = planner.plan(state, s.scenario.path, *s.source->snapshot());
    ASSERT_TRUE(r.success) << r.report();
    const std::vector<TrajectorySample> samples = r.sample(401);
    double length = 0.0;
    for (std::size_t k = 1; k < samples.size(); ++k) length += (samples[k].position - samples[k - 1].position).norm();
    std::printf("state [%.2f, %.2f, %.2f]: T %.3f s, mean speed %.3f m/s, max %.3f m/s, solves %d\n", state.position.x(),
                state.position.y(), state.position.z(), r.duration_s, length / r.duration_s, r.max_speed,
                r.time_scale_solves);
    EXPECT_LE(length / r.duration_s, 1.1 * options.nominal_speed) << "start " << state.position.transpose();
  }
  const PlanResult paper = planner.plan(s.scenario.start, s.scenario.path, *s.source->snapshot());
  ASSERT_TRUE(paper.success);
  EXPECT_FALSE(paper.trajectory_start.fixed);
  EXPECT_EQ(paper.parameters.size(), 15);
}

// One time scale within a_max: a short plan from rest to the S1 goal 1.1 m away (below and
// ahead) at the nominal speed would need more than a_max; with the limits in PlannerOptions the
// planner stretches T until the sampled speed and acceleration keep within them.
TEST(PlanFromState, TheTimeScaleIsStretchedToKeepWithinTheLimits) {
  S1 s;
  VehicleState state;
  state.position = Vec3(9.0, 0.0, 2.0);
  Planner unlimited(s.config, test::registry());
  const PlanResult fast = unlimited.plan(state, s.scenario.path, *s.source->snapshot());
  ASSERT_TRUE(fast.success) << fast.report();
  PlannerOptions options;
  options.v_max = 2.0;
  options.a_max = 3.0;
  ASSERT_GT(fast.max_acceleration, options.a_max) << "the case no longer needs a stretch";
  Planner limited(s.config, test::registry(), options);
  const PlanResult r = limited.plan(state, s.scenario.path, *s.source->snapshot());
  ASSERT_TRUE(r.success) << r.report();
  EXPECT_GE(r.time_scale_solves, 2);
  EXPECT_GT(r.duration_s, fast.duration_s);
  EXPECT_EQ(r.a_max, 3.0);
  double v = 0.0, a = 0.0;
  for (const TrajectorySample& x : r.sample(401)) {
    v = std::max(v, x.velocity.norm());
    a = std::max(a, x.acceleration.norm());
  }
  EXPECT_LE(v, options.v_max * (1.0 + 1e-6));
  EXPECT_LE(a, options.a_max * (1.0 + 1e-6));
  EXPECT_THROW(Planner(s.config, test::registry(), PlannerOptions{0.05, 0.05, 1.0, 0.0}), Error);
}

// With dynamic_limits in the pipeline, a plan that breaks v_max is not a success.
TEST(PlanFromState, DynamicLimitsAreValidated) {
  S1 s;
  PipelineConfig config = test::pipeline("ceres_dynamic.yaml", test::kS1);
  test::set_term_param(config, 1, "dynamic_limits", "v_max", 0.5);
  Planner planner(config, test::registry());
  VehicleState state;
  state.position = Vec3(5.0, 0.0, 1.5);  // past the pole, the corridor straight ahead
  state.velocity = Vec3(1.5, 0, 0);      // already above v_max: no trajectory from here keeps it
  const PlanResult r = planner.plan(state, s.scenario.path, *s.source->snapshot());
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.status, PlanStatus::kDynamicLimits) << r.report();
  EXPECT_GT(r.max_speed, 0.5);
  EXPECT_EQ(r.v_max, 0.5);
  // Within the limits the same pipeline succeeds and reports speeds below them.
  test::set_term_param(config, 1, "dynamic_limits", "v_max", 2.0);
  Planner relaxed(config, test::registry());
  state.velocity = Vec3(0.5, 0, 0);
  const PlanResult ok = relaxed.plan(state, s.scenario.path, *s.source->snapshot());
  ASSERT_TRUE(ok.success) << ok.report();
  EXPECT_LE(ok.max_speed, 2.0 + 1e-9);
  double sampled = 0.0;
  for (const TrajectorySample& x : ok.sample(201)) sampled = std::max(sampled, x.velocity.norm());
  EXPECT_NEAR(sampled, ok.max_speed, 0.02 * ok.max_speed);
}

}  // namespace
}  // namespace c3to
