// The loop core every driver shares: it follows a plan, brakes once after a failed one, brakes
// again when a plan runs out, and measures progress as path length left (a loop's way out is
// progress though its distance to the goal grows).

#include "c3to/flight_loop.hpp"
#include "planner_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace c3to {
namespace {

/// A field in which every point is observed and touches an obstacle: no plan can start.
class Blocked final : public DistanceField {
 public:
  Aabb bounds() const override { return Aabb{Vec3::Constant(-100), Vec3::Constant(100)}; }
  std::uint64_t revision() const override { return 7; }
  std::string describe() const override { return "blocked everywhere"; }

 protected:
  void evaluate_batch(const Points& points, FieldSamples& out, bool with_gradients) const override {
    for (Eigen::Index k = 0; k < points.cols(); ++k) {
      out.distance[k] = 0.0;
      if (with_gradients) out.gradient.col(k) = Vec3::UnitZ();
      out.status[static_cast<std::size_t>(k)] = PointStatus::kObserved;
    }
  }
};

/// A wall across the corridor at x = 1.5 m (S1's path runs along x from x = 0), newly seen.
class WallAcross final : public DistanceField {
 public:
  Aabb bounds() const override { return Aabb{Vec3::Constant(-100), Vec3::Constant(100)}; }
  std::uint64_t revision() const override { return 1000; }
  std::string describe() const override { return "a wall at x = 1.5 m"; }

 protected:
  void evaluate_batch(const Points& points, FieldSamples& out, bool with_gradients) const override {
    for (Eigen::Index k = 0; k < points.cols(); ++k) {
      out.distance[k] = std::abs(points(0, k) - 1.5);
      if (with_gradients) out.gradient.col(k) = Vec3::UnitX() * (points(0, k) < 1.5 ? -1.0 : 1.0);
      out.status[static_cast<std::size_t>(k)] = PointStatus::kObserved;
    }
  }
};

/// `field` read as it is, under a newer revision (`newer` more: a newer snapshot of the same
/// map); or, with `unknown`, everywhere unknown at the distance it reads.
class Revised final : public DistanceField {
 public:
  Revised(FieldPtr field, std::uint64_t newer, bool unknown)
      : field_(std::move(field)), newer_(newer), unknown_(unknown) {}
  Aabb bounds() const override { return field_->bounds(); }
  std::uint64_t revision() const override { return field_->revision() + newer_; }
  std::string describe() const override { return "revised " + field_->describe(); }

 protected:
  void evaluate_batch(const Points& points, FieldSamples& out, bool with_gradients) const override {
    field_->evaluate(points, out, with_gradients);
    if (unknown_) std::fill(out.status.begin(), out.status.end(), PointStatus::kUnknown);
  }

 private:
  FieldPtr field_;
  std::uint64_t newer_;
  bool unknown_;
};

struct S1Loop {
  Scenario scenario = load_scenario(test::kS1);
  PipelineConfig config = for_scenario(test::pipeline("flight_analytic.yaml"), scenario);
  FieldPtr field = create_field(config, test::registry())->snapshot();
  VehicleState start{scenario.start, Vec3::Zero(), Vec3::Zero()};
};

TEST(LocalLoop, FollowsASuccessfulPlanBrakesOnceAfterFailedOnesAndWhenAPlanRunsOut) {
  S1Loop s;
  flight::LocalLoop loop(s.config, test::registry(), s.scenario, FlightOptions{});
  ASSERT_TRUE(loop.plan_on_prior_map(s.scenario));
  EXPECT_EQ(loop.motion(), nullptr);
  const FlightPlan first = loop.replan(s.start, 0.0, s.field, nullptr, 0.25);
  ASSERT_TRUE(first.result.success) << first.result.message;
  EXPECT_EQ(first.snapshot_age_s, 0.25);
  EXPECT_EQ(first.field_revision, s.field->revision());
  ASSERT_NE(loop.motion(), nullptr);
  EXPECT_FALSE(loop.motion()->braking());
  EXPECT_FALSE(first.braking);
  // The vehicle flies the plan: its state at 0.5 s is the plan's sample there.
  const VehicleState flown = loop.state_at(0.5);
  const TrajectorySample planned = first.result.sample_at(0.5);
  EXPECT_LT((flown.position - planned.position).norm(), 1e-12);
  EXPECT_GT((flown.position - s.start.position).norm(), 0.01);
  EXPECT_EQ(loop.brakes(), 0);

  const FieldPtr blocked = std::make_shared<Blocked>();
  const FlightPlan failed = loop.replan(flown, 0.5, blocked, nullptr, 0.0);
  EXPECT_FALSE(failed.result.success);
  EXPECT_TRUE(failed.braking);
  EXPECT_TRUE(loop.motion()->braking());
  EXPECT_EQ(loop.motion_begin(), 0.5);
  EXPECT_EQ(loop.brakes(), 1);
  // The braking manoeuvre starts where the vehicle is, at its speed (along the rest of the
  // planned curve), and stands: another
  // failed plan or a driver's brake() begins none.
  EXPECT_LT((loop.state_at(0.5).velocity - flown.velocity).norm(), 1e-3);
  loop.replan(loop.state_at(1.0), 1.0, blocked, nullptr, 0.0);
  loop.brake(loop.state_at(1.5), 1.5);
  EXPECT_EQ(loop.brakes(), 1);
  EXPECT_LT(loop.state_at(30.0).velocity.norm(), 1e-9);

  // A successful plan again, flown to its end and beyond: the vehicle brakes from its end state.
  const VehicleState now = loop.state_at(30.0);
  const FlightPlan again = loop.replan(now, 30.0, s.field, nullptr, 0.0);
  ASSERT_TRUE(again.result.success) << again.result.message;
  const double end = 30.0 + again.result.duration_s;
  const VehicleState at_end = loop.state_at(end - 1e-9);
  loop.state_at(end + 0.1);
  EXPECT_EQ(loop.brakes(), 2);
  EXPECT_TRUE(loop.motion()->braking());
  EXPECT_LT((loop.motion()->at(0.0).position - at_end.position).norm(), 1e-6);
}

// A scan between two plans that shows the plan flown unsafe brings the next plan forward; one
// that shows it as safe as before, the snapshot it was planned on, a braking vehicle or the
// option off do not.
TEST(LocalLoop, APlanIsInvalidatedByANewerSnapshotThatShowsItUnsafe) {
  S1Loop s;
  ASSERT_FALSE(s.config.unknown_is_free);
  const auto plan_once = [&](const FlightOptions& options) {
    auto loop = std::make_unique<flight::LocalLoop>(s.config, test::registry(), s.scenario, options);
    EXPECT_TRUE(loop->plan_on_prior_map(s.scenario));
    EXPECT_TRUE(loop->replan(s.start, 0.0, s.field, nullptr, 0.0).result.success);
    return loop;
  };
  const WallAcross wall;
  const Revised same_map(s.field, 1, false), unseen(s.field, 2, true);

  const auto loop = plan_once(FlightOptions{});
  EXPECT_FALSE(loop->plan_invalidated(*s.field, 0.2));     // the snapshot it was planned on
  EXPECT_FALSE(loop->plan_invalidated(same_map, 0.2));     // newer, and the plan as safe as before
  EXPECT_TRUE(loop->plan_invalidated(wall, 0.2));          // newer, and a wall on the way
  EXPECT_FALSE(loop->plan_invalidated(wall, 0.25));        // each snapshot is checked once
  EXPECT_TRUE(loop->plan_invalidated(unseen, 0.2));        // unknown space, read as occupied
  loop->brake(loop->state_at(0.3), 0.3);
  EXPECT_FALSE(loop->plan_invalidated(wall, 0.4));         // braking is what it does already

  FlightOptions paper;
  paper.replan_when_invalidated = false;
  EXPECT_FALSE(plan_once(paper)->plan_invalidated(wall, 0.2));
}

TEST(LocalLoop, WithoutASnapshotItHoldsAndSaysWhy) {
  S1Loop s;
  flight::LocalLoop loop(s.config, test::registry(), s.scenario.path, FlightOptions{});
  const FlightPlan plan = loop.replan(s.start, 0.0, nullptr, nullptr, 0.0);
  EXPECT_FALSE(plan.result.success);
  EXPECT_NE(plan.result.message.find("no snapshot"), std::string::npos);
  ASSERT_NE(loop.motion(), nullptr);
  EXPECT_EQ(loop.state_at(3.0).position, s.start.position);
}

// A path out along x and back along a parallel line: the goal lies 2 m from the start.
GlobalPath out_and_back() {
  GlobalPath path;
  for (double x = 0.0; x <= 10.0; x += 0.5) path.waypoints.push_back(Vec3(x, 0, 1));
  for (double x = 10.0; x >= 0.0; x -= 0.5) path.waypoints.push_back(Vec3(x, 2, 1));
  return path;
}

TEST(LocalLoop, ProgressIsPathLengthLeftSoTheWayOutOfALoopIsNoStall) {
  S1Loop s;
  FlightOptions options;
  options.stall_time_s = 4.0;
  const GlobalPath path = out_and_back();
  flight::LocalLoop loop(s.config, test::registry(), path, options);
  EXPECT_NEAR(loop.path_left(path.waypoints.front()), 22.0, 1e-9);
  // Out along the first leg at 1 m/s: the distance to the goal grows, the path left shrinks.
  double t = 0.0;
  for (; t <= 10.0; t += 0.1) {
    EXPECT_FALSE(loop.track(Vec3(t, 0, 1), t, t).has_value()) << "at t = " << t;
  }
  EXPECT_NEAR(loop.path_left(Vec3(10, 0, 1)), 12.0, 0.15);
  // Hovering: no progress for the stall time.
  std::optional<flight::Stall> stall;
  for (double hover = t; hover < t + 10.0 && !stall; hover += 0.1) stall = loop.track(Vec3(10, 0, 1), hover, 10.0);
  ASSERT_TRUE(stall.has_value());
  EXPECT_EQ(stall->status, FlightStatus::kNoProgress);
  EXPECT_NE(stall->message.find("no progress for 4.0 s"), std::string::npos) << stall->message;
}

TEST(LocalLoop, FlyingToAndFroWithoutProgressIsAnOscillationAndANewPathRestartsTheCount) {
  S1Loop s;
  FlightOptions options;
  options.stall_time_s = 4.0;
  flight::LocalLoop loop(s.config, test::registry(), out_and_back(), options);
  std::optional<flight::Stall> stall;
  double flown = 0.0;
  Vec3 previous(0, 0, 1);
  for (int i = 0; i < 100 && !stall; ++i) {
    const Vec3 p(0.0, i % 2 == 0 ? 0.3 : -0.3, 1.0);  // across the path, never along it
    flown += (p - previous).norm();
    previous = p;
    stall = loop.track(p, 0.1 * i, flown);
  }
  ASSERT_TRUE(stall.has_value());
  EXPECT_EQ(stall->status, FlightStatus::kOscillation);

  GlobalPath straight;
  straight.waypoints = {Vec3(0, 0, 1), Vec3(3, 0, 1)};
  loop.set_path(straight, Vec3(0, 0, 1));
  EXPECT_NEAR(loop.path_left(Vec3(0, 0, 1)), 3.0, 1e-9);
  EXPECT_EQ(loop.path().waypoints.size(), 2u);
}

}  // namespace
}  // namespace c3to
