// FlightOptions' one table (c3to/flight.hpp): its ranges are fly()'s validation, and a bench
// file's `flight:` block is read through it into BenchSpec::flight.

#include "c3to/bench.hpp"
#include "c3to/error.hpp"
#include "c3to/flight.hpp"
#include "planner_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <unistd.h>

namespace c3to {
namespace {

// The message of check_flight_options for `o`, empty when it passes.
std::string problem(const FlightOptions& o) {
  try {
    check_flight_options(o, "opts");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(FlightOptions, TheDefaultsPassAndTheTableHoldsThem) {
  EXPECT_EQ(problem(FlightOptions{}), "");
  ParamSchema schema;
  flight_option_table().declare(schema);
  const FlightOptions read = flight_option_table().read(Params::defaults(schema));
  const FlightOptions defaults;
  EXPECT_EQ(read.max_time_s, defaults.max_time_s);
  EXPECT_EQ(read.replanning_period_s, defaults.replanning_period_s);
  EXPECT_EQ(read.step_s, defaults.step_s);
  EXPECT_EQ(read.prior_survey_spacing_m, defaults.prior_survey_spacing_m);
  EXPECT_EQ(read.nearer_goal_attempts, defaults.nearer_goal_attempts);
  EXPECT_EQ(read.teacher_guard, defaults.teacher_guard);
  ASSERT_NE(schema.find("prior_survey_m"), nullptr) << "the bench file's name for prior_survey_spacing_m";
  EXPECT_EQ(schema.find("max_time_s")->unit, "s");
}

TEST(FlightOptions, EachOptionsRangeIsChecked) {
  FlightOptions o;
  o.step_s = 0.0;
  EXPECT_EQ(problem(o), "opts: 'step_s' must be a finite double in (0, 1], got 0");
  o = FlightOptions{};
  o.max_time_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(problem(o).find("'max_time_s' must be a finite double in (0, 86400]"), std::string::npos) << problem(o);
  o = FlightOptions{};
  o.nearer_goal_attempts = 9;
  EXPECT_EQ(problem(o), "opts: 'nearer_goal_attempts' must be an int in [0, 8], got 9");
  o = FlightOptions{};
  o.prior_survey_spacing_m = -1.0;
  EXPECT_EQ(problem(o), "opts: 'prior_survey_m' must be a finite double >= 0, got -1");
  o = FlightOptions{};
  o.v_max = 0.0;
  EXPECT_EQ(problem(o), "opts: 'v_max' must be a finite double > 0, got 0");
}

TEST(FlightOptions, PlansAndScansHappenOnWholeSteps) {
  FlightOptions o;
  o.replanning_period_s = 0.01;
  EXPECT_EQ(problem(o),
            "opts: 'replanning_period_s' must be a finite double in [0.02, 3600] (step_s is 0.02 s, at most one "
            "plan per step), got 0.01");
  o = FlightOptions{};
  o.step_s = 0.1;
  o.lidar_rate_hz = 20.0;
  EXPECT_EQ(problem(o),
            "opts: 'lidar_rate_hz' must be a finite double in (0, 10] (step_s is 0.1 s, at most one scan per step), "
            "got 20");
  o.lidar_rate_hz = 10.0;
  EXPECT_EQ(problem(o), "");
}

TEST(FlightOptions, BrakingJerkMayBeInfiniteButNotZero) {
  FlightOptions o;
  o.braking_jerk = std::numeric_limits<double>::infinity();
  EXPECT_EQ(problem(o), "");
  o.braking_jerk = 0.0;
  EXPECT_NE(problem(o).find("'braking_jerk' must be > 0"), std::string::npos) << problem(o);
}

TEST(FlightOptions, AnExclusiveLowerBoundSaysSo) {
  ParamSpec spec;
  spec.above(0.0).max(2.0);
  EXPECT_EQ(spec.expectation(), "a finite double in (0, 2]");
  EXPECT_NE(spec.check(0.0), "");
  EXPECT_EQ(spec.check(1e-12), "");
  EXPECT_EQ(spec.check(2.0), "");
  spec.min(0.0);  // inclusive again
  EXPECT_EQ(spec.check(0.0), "");
}

// A bench file's `flight:` block: its keys land in BenchSpec::flight, the rest stay defaults;
// a bad value names the file, line and key.
class BenchFlightBlock : public ::testing::Test {
 protected:
  BenchSpec load(const std::string& flight) {
    const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                       ("c3to_flight_block_" + std::to_string(::getpid()) + ".yaml");
    std::ofstream(file) << "name: b\nmode: fly\n" << flight << "\npipelines:\n  - {file: "
                        << test::example("pipelines/ceres.yaml") << "}\nscenarios:\n  - {file: " << test::kS1 << "}\n";
    path_ = file.string();
    return load_bench(path_, test::registry());
  }
  void TearDown() override { std::filesystem::remove(path_); }
  std::string path_;
};

TEST_F(BenchFlightBlock, SetsTheGivenKeys) {
  const BenchSpec spec = load(
      "flight: {max_time_s: 30, replanning_period_s: 0.25, step_s: 0.05, lidar_rate_hz: 5, prior_survey_m: 2,\n"
      "         nearer_goal_attempts: 0, detour_to_via_when_stuck: 0, global_replan_when_stuck: 7, teacher_guard: false}");
  EXPECT_EQ(spec.flight.max_time_s, 30.0);
  EXPECT_EQ(spec.flight.replanning_period_s, 0.25);
  EXPECT_EQ(spec.flight.step_s, 0.05);
  EXPECT_EQ(spec.flight.lidar_rate_hz, 5.0);
  EXPECT_EQ(spec.flight.prior_survey_spacing_m, 2.0);
  EXPECT_EQ(spec.flight.nearer_goal_attempts, 0);
  EXPECT_EQ(spec.flight.detour_to_via_when_stuck, 0);
  EXPECT_EQ(spec.flight.global_replan_when_stuck, 7);
  EXPECT_FALSE(spec.flight.teacher_guard);
  EXPECT_EQ(spec.flight.goal_tolerance_m, FlightOptions{}.goal_tolerance_m) << "not a key: the default";
  EXPECT_EQ(load("").flight.max_time_s, FlightOptions{}.max_time_s);
}

TEST_F(BenchFlightBlock, BadValuesNameTheFileLineAndKey) {
  try {
    load("flight: {step_s: 2}");
    FAIL() << "step_s 2 was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path_ + ":3:18: parameter 'step_s' in 'flight' must be a finite double in (0, 1]"),
              std::string::npos)
        << e.what();
  }
  try {
    load("flight: {goal_tolerance_m: 1}");  // a FlightOptions member, not a key of the block
    FAIL() << "goal_tolerance_m was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown key 'goal_tolerance_m' in 'flight'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load("flight: {teacher_guard: maybe}"), Error);
  EXPECT_THROW(load("flight: {nearer_goal_attempts: 1.5}"), Error);
}

}  // namespace
}  // namespace c3to
