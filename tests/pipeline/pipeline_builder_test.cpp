// PipelineBuilder: a pipeline assembled in code plans exactly like the same pipeline read from
// YAML, and every mistake is an error naming the call, the key and what was expected.

#include "c3to/builtin.hpp"
#include "c3to/error.hpp"
#include "c3to/pipeline_builder.hpp"
#include "c3to/planner.hpp"
#include "c3to/scenario.hpp"

#include <gtest/gtest.h>

#include <functional>

namespace {

using namespace c3to;

const std::string kExamples = std::string(C3TO_SOURCE_DIR) + "/examples/";
const std::string kS1 = kExamples + "scenarios/s1_corridor_one_obstacle.yaml";

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

/// examples/pipelines/ceres.yaml, in code.
PipelineBuilder ceres_example() {
  PipelineBuilder b(default_registry());
  b.field("analytic_field", {{"world_file", kS1}})
      .trajectory("quintic_polynomial")
      .goal_selector("furthest_safe_waypoint", {{"min_clearance", 0.2}})
      .local_window(Vec3(6.0, 6.0, 3.2))
      .robot_radius(0.3)
      .stage("initial", "ceres", {{"max_iterations", std::int64_t{50}}, {"linear_solver", std::string("dense_normal_cholesky")}})
      .cost("waypoint_fit", 10)
      .cost("coefficient_smoothness", 1)
      .stage("main", "ceres", {{"max_iterations", std::int64_t{50}}, {"linear_solver", std::string("dense_normal_cholesky")}})
      .cost("path_length", 1, {{"samples", std::int64_t{5}}})
      .cost("esdf_barrier", 3, {{"alpha", std::int64_t{4}}, {"sigma", 1.5}, {"samples", std::int64_t{5}}})
      .cost("coefficient_smoothness", 0.1)
      .cost("goal", 1e4);
  return b;
}

TEST(PipelineBuilder, PlansLikeTheSamePipelineReadFromYaml) {
  PluginRegistry& registry = default_registry();
  const Scenario scenario = load_scenario(kS1);
  const PipelineConfig from_yaml = for_scenario(load_pipeline(kExamples + "pipelines/ceres.yaml", registry), scenario);
  const PipelineConfig built = ceres_example().build();

  const auto field = create_field(built, registry)->snapshot();
  ASSERT_NE(field, nullptr);
  Planner from_code(built, registry), from_file(from_yaml, registry);
  const PlanResult a = from_code.plan(scenario.start, scenario.path, *field);
  const PlanResult b = from_file.plan(scenario.start, scenario.path, *field);
  EXPECT_TRUE(a.success) << a.message;
  EXPECT_EQ(a.status, b.status);
  ASSERT_EQ(a.coefficients.size(), b.coefficients.size());
  for (std::size_t axis = 0; axis < a.coefficients.size(); ++axis) {
    ASSERT_EQ(a.coefficients[axis].size(), b.coefficients[axis].size());
    for (std::size_t k = 0; k < a.coefficients[axis].size(); ++k) {
      EXPECT_DOUBLE_EQ(a.coefficients[axis][k], b.coefficients[axis][k]) << "axis " << axis << " coefficient " << k;
    }
  }
}

TEST(PipelineBuilder, NamesTheCallTheKeyAndWhatWasExpected) {
  PipelineBuilder b(default_registry());
  EXPECT_NE(error_of([&] { b.trajectory("quintic_polynomail"); }).find("did you mean 'quintic_polynomial'"),
            std::string::npos);
  EXPECT_NE(error_of([&] { b.trajectory("ceres"); }).find("PipelineBuilder::trajectory: 'ceres' is a solver, not a trajectory"),
            std::string::npos);
  EXPECT_NE(error_of([&] { b.goal_selector("furthest_safe_waypoint", {{"min_clearence", 0.2}}); })
                .find("has no parameter 'min_clearence'; did you mean 'min_clearance'?"),
            std::string::npos);
  EXPECT_NE(error_of([&] { b.stage("s", "ceres", {{"max_iterations", std::string("many")}}); }).find("ceres.max_iterations: expected"),
            std::string::npos);
  EXPECT_NE(error_of([&] { b.cost("goal"); }).find("call stage(...) before adding its costs"), std::string::npos);
  b.stage("s", "ceres");
  EXPECT_NE(error_of([&] { b.cost("goal", 0.0); }).find("expected a finite weight > 0, got 0"), std::string::npos);
  EXPECT_NE(error_of([&] { b.cost("esdf_barrier", 1.0, {{"samples", std::int64_t{0}}}); }).find("esdf_barrier.samples: expected"),
            std::string::npos);
  EXPECT_NE(error_of([&] { b.robot_radius(-1.0); }).find("robot_radius: expected a finite number >= 0"), std::string::npos);
  EXPECT_NE(error_of([&] { b.local_window(Vec3(6, 0, 3)); }).find("local_window: expected three finite sizes > 0"),
            std::string::npos);
  EXPECT_NE(error_of([&] { b.build(); }).find("the pipeline has no field(...) trajectory(...) goal_selector(...)"),
            std::string::npos);
  b.field("analytic_field", {{"world_file", kS1}}).trajectory("quintic_polynomial").goal_selector("furthest_safe_waypoint");
  EXPECT_NE(error_of([&] { b.build(); }).find("stage 's' has no cost term"), std::string::npos);
  b.cost("goal", 1e4);
  EXPECT_EQ(error_of([&] { b.build(); }), "(no error)");
}

}  // namespace
