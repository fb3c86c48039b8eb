// A plan result samples itself: with the parameterisation it owns, the right start constraint
// for its own and its attempted parameters, after the planner is gone and from several threads.

#include "planner_support.hpp"
#include "unit_support.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <thread>
#include <vector>

namespace c3to {
namespace {

TEST(PlanSampling, SamplesItsParametersOnItsTimeScale) {
  PlanResult r;
  r.start = Vec3(1, 2, 3);
  r.duration_s = 2.0;
  r.trajectory = std::make_shared<unit::QuadraticTrajectory>();
  r.attempted_trajectory = r.trajectory;
  r.parameters = unit::quadratic(Vec3(2, 0, 0), Vec3(1, 0, 0));
  const std::vector<TrajectorySample> s = r.sample(3);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[1].tau, 0.5);
  EXPECT_EQ(s[1].t, 1.0);
  EXPECT_EQ(s[2].position, Vec3(4, 2, 3));
  EXPECT_EQ(s[2].velocity, Vec3(2, 0, 0)) << "(2 + 2 tau) / T";
  EXPECT_EQ(s[0].acceleration, Vec3(0.5, 0, 0));
  const TrajectorySample at = r.sample_at(5.0);
  EXPECT_EQ(at.t, 2.0) << "clamped to the plan";
  EXPECT_EQ(at.position, s[2].position);
  EXPECT_EQ(r.sample_at(1.0).position, s[1].position);
  EXPECT_THROW(r.sample(1), Error);
}

TEST(PlanSampling, AttemptedParametersUseTheAttemptedTrajectory) {
  /// A parameterisation with `n` parameters whose position is the first three.
  class Sized final : public Trajectory {
   public:
    explicit Sized(int n) : n_(n) {}
    int num_parameters() const override { return n_; }
    Vec3 derivative(const Eigen::VectorXd& x, double tau, int order, Eigen::Matrix3Xd*) const override {
      return order == 0 ? Vec3(tau * x.head<3>()) : order == 1 ? Vec3(x.head<3>()) : Vec3::Zero();
    }
    Eigen::VectorXd straight_line(const Vec3&, double) const override { return Eigen::VectorXd::Zero(n_); }
    std::vector<int> regularised_parameters() const override { return {}; }
    std::vector<std::vector<double>> coefficients(const Eigen::VectorXd& x) const override {
      return {std::vector<double>(static_cast<std::size_t>(n_), x[0])};
    }
    std::unique_ptr<Trajectory> clone() const override { return std::make_unique<Sized>(*this); }

   private:
    int n_;
  };
  PlanResult r;
  r.duration_s = 1.0;
  r.trajectory = std::make_shared<Sized>(15);
  r.attempted_trajectory = std::make_shared<Sized>(9);
  r.parameters = Eigen::VectorXd::Zero(15);
  r.attempted_parameters = Eigen::VectorXd::Constant(9, 1.0);
  EXPECT_EQ(r.sample(r.attempted_parameters, 2).back().position, Vec3(1, 1, 1));
  EXPECT_EQ(r.coefficients_of(r.attempted_parameters).front().size(), 9u);
  EXPECT_EQ(r.coefficients_of(r.parameters).front().size(), 15u);
  EXPECT_THROW(r.sample(Eigen::VectorXd::Zero(4), 2), Error);
  EXPECT_THROW(PlanResult().sample(2), Error) << "no planner made it";
}

TEST(PlanSampling, AResultSamplesItselfAfterThePlannerIsGoneAndFromSeveralThreads) {
  const PipelineConfig config = test::pipeline("ceres.yaml", test::kS1);
  const Scenario scenario = load_scenario(test::kS1);
  const auto field = create_field(config, test::registry());
  PlanResult r, next;
  std::vector<TrajectorySample> expected;
  {
    Planner planner(config, test::registry());
    VehicleState state;
    state.position = scenario.start;
    r = planner.plan(state, scenario.path, *field->snapshot());
    expected = r.sample(201);
    // A free-start plan after it changes the planner's trajectory, never r's.
    next = planner.plan(scenario.start, scenario.path, *field->snapshot());
  }
  ASSERT_TRUE(r.success) << r.report();
  ASSERT_NE(r.parameters.size(), next.parameters.size()) << "fixed and free starts differ in parameters";
  EXPECT_EQ(r.coefficients_of(r.parameters), r.coefficients);
  std::vector<std::vector<TrajectorySample>> seen(4);
  std::vector<std::thread> threads;
  for (auto& samples : seen) threads.emplace_back([&r, &samples] { samples = r.sample(201); });
  for (std::thread& t : threads) t.join();
  for (const auto& samples : seen) {
    ASSERT_EQ(samples.size(), expected.size());
    for (std::size_t k = 0; k < samples.size(); ++k) {
      EXPECT_EQ(samples[k].position, expected[k].position);
      EXPECT_EQ(samples[k].velocity, expected[k].velocity);
    }
  }
  EXPECT_EQ(r.sample_at(0.0).velocity, Vec3::Zero()) << "the start state at rest";
}

}  // namespace
}  // namespace c3to
