#include "c3to/distance_field.hpp"
#include "c3to/error.hpp"
#include "c3to/plugin_registry.hpp"
#include "c3to/world.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <random>

namespace c3to {
namespace {

const char* kWorld = R"(world:
  - {type: sphere, centre: [0, 0, 2], radius: 2}
  - {type: box, centre: [-4, 4, 2], size: [4, 4, 4]}
  - {type: cylinder, centre: [3, -3, 1], radius: 0.5, height: 2}
  - {type: plane, point: [0, 0, 0.03], normal: [0, 0, 1]}
)";

std::unique_ptr<FieldSource> make_field(PluginRegistry& registry, const std::string& key, const std::string& value) {
  registry.load_search_path();
  Params params = Params::defaults(registry.find("analytic_field")->schema);
  params.set(key, value);
  return registry.create<FieldSource>("analytic_field", params);
}

TEST(AnalyticField, BatchedQueriesEqualTheWorldsExactDistanceAndGradient) {
  PluginRegistry registry;
  auto source = make_field(registry, "world", kWorld);
  EXPECT_EQ(source->map_updater(), nullptr);
  const FieldPtr field = source->snapshot();
  ASSERT_NE(field, nullptr);
  const World world = parse_world(kWorld, "truth");

  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-6.0, 6.0);
  Points points(3, 500);
  for (int i = 0; i < points.cols(); ++i) points.col(i) = Vec3(u(rng), u(rng), 0.5 * u(rng) + 2.0);
  FieldSamples samples;
  field->evaluate(points, samples, true);
  ASSERT_EQ(samples.size(), 500u);
  ASSERT_EQ(samples.gradient.cols(), 500);
  for (int i = 0; i < points.cols(); ++i) {
    Vec3 g;
    EXPECT_DOUBLE_EQ(samples.distance[i], world.distance(points.col(i), &g));
    EXPECT_EQ(samples.gradient.col(i), g);
  }
  // Without gradients none are computed, and the distances are the same.
  FieldSamples plain;
  field->evaluate(points, plain, false);
  EXPECT_EQ(plain.gradient.cols(), 0);
  EXPECT_EQ(plain.distance, samples.distance);
}

// Exact geometry is known everywhere: without bounds every finite point is observed, however far
// from the primitives' box, with the exact distance; bounds() is that box, for grids and slices.
TEST(AnalyticField, WithoutBoundsEveryFinitePointIsObserved) {
  PluginRegistry registry;
  auto source = make_field(registry, "world", "world: [{type: sphere, centre: [0, 0, 0], radius: 1}]");
  const FieldPtr field = source->snapshot();
  Points points(3, 4);
  points.col(0) = Vec3(0.0, 0.0, 0.5);
  points.col(1) = Vec3(10.0, 0.0, 0.0);        // 9 m beyond the sphere's box
  points.col(2) = Vec3(-3000.0, 4000.0, 0.0);  // 5 km away
  points.col(3) = Vec3(std::nan(""), 0.0, 0.0);
  FieldSamples samples;
  field->evaluate(points, samples, true);
  EXPECT_EQ(samples.status[0], PointStatus::kObserved);
  EXPECT_DOUBLE_EQ(samples.distance[0], -0.5);
  EXPECT_EQ(samples.status[1], PointStatus::kObserved);
  EXPECT_DOUBLE_EQ(samples.distance[1], 9.0);
  EXPECT_EQ(samples.status[2], PointStatus::kObserved);
  EXPECT_DOUBLE_EQ(samples.distance[2], 4999.0);
  EXPECT_NEAR(samples.gradient.col(2).dot(Vec3(-0.6, 0.8, 0.0)), 1.0, 1e-12);
  EXPECT_EQ(samples.status[3], PointStatus::kOutside);
  EXPECT_TRUE(std::isfinite(samples.distance[3]));
  EXPECT_TRUE(samples.gradient.allFinite());
  EXPECT_EQ(field->bounds().min, Vec3(-1, -1, -1));
  EXPECT_EQ(field->bounds().max, Vec3(1, 1, 1));
  EXPECT_NE(field->describe().find("unbounded"), std::string::npos) << field->describe();
}

TEST(AnalyticField, StatusIsOutsideBeyondExplicitBoundsAndForNonFinitePoints) {
  PluginRegistry registry;
  registry.load_search_path();
  Params params = Params::defaults(registry.find("analytic_field")->schema);
  params.set("world", std::string("world: [{type: sphere, centre: [0, 0, 0], radius: 1}]"));
  params.set("bounds_min", std::vector<double>{-2, -2, -2});
  params.set("bounds_max", std::vector<double>{2, 2, 2});
  const FieldPtr field = registry.create<FieldSource>("analytic_field", params)->snapshot();
  Points points(3, 3);
  points.col(0) = Vec3(0.0, 0.0, 1.5);
  points.col(1) = Vec3(10.0, 0.0, 0.0);
  points.col(2) = Vec3(std::nan(""), 0.0, 0.0);
  FieldSamples samples;
  field->evaluate(points, samples, true);
  EXPECT_EQ(samples.status[0], PointStatus::kObserved);
  EXPECT_DOUBLE_EQ(samples.distance[0], 0.5);
  EXPECT_EQ(samples.status[1], PointStatus::kOutside);
  EXPECT_DOUBLE_EQ(samples.distance[1], 9.0);  // exact geometry stays exact outside its bounds
  EXPECT_EQ(samples.status[2], PointStatus::kOutside);
  EXPECT_TRUE(std::isfinite(samples.distance[2]));
  EXPECT_TRUE(samples.gradient.allFinite());
  EXPECT_EQ(field->bounds().max, Vec3(2, 2, 2));

  // Inverted bounds are bad input.
  params.set("bounds_min", std::vector<double>{3, -2, -2});
  try {
    registry.create<FieldSource>("analytic_field", params);
    FAIL() << "inverted bounds accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bounds_min must be <= bounds_max"), std::string::npos) << e.what();
  }
}

TEST(AnalyticField, ReadsAWorldFileAndNamesItInErrors) {
  const std::string path = testing::TempDir() + "/world.yaml";
  std::ofstream(path) << kWorld;
  PluginRegistry registry;
  auto source = make_field(registry, "world_file", path);
  EXPECT_NEAR(source->snapshot()->distance(Vec3(0, 0, 5)), 1.0, 1e-12);

  const std::string bad = testing::TempDir() + "/bad_world.yaml";
  std::ofstream(bad) << "world:\n  - {type: sphere, centre: [0, 0, 0]}\n";
  try {
    make_field(registry, "world_file", bad);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad_world.yaml:2:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("missing key 'radius'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make_field(registry, "world", ""), Error);
}

}  // namespace
}  // namespace c3to
