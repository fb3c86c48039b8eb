#include "c3to/error.hpp"
#include "c3to/params.hpp"
#include "c3to/world.hpp"

#include <gtest/gtest.h>

#include <random>

namespace c3to {
namespace {

TEST(Params, DefaultsAndTypedAccess) {
  ParamSchema schema;
  schema.real("alpha", 4.0, "a").min(0.0);
  schema.integer("n", 5, "b").range(2, 10);
  schema.flag("on", true, "c");
  schema.text("mode", "x", "d").one_of({"x", "y"});
  schema.vec3("size", Vec3(1, 2, 3), "e");
  const Params p = Params::defaults(schema, "test");
  EXPECT_DOUBLE_EQ(p.real("alpha"), 4.0);
  EXPECT_EQ(p.integer("n"), 5);
  EXPECT_DOUBLE_EQ(p.real("n"), 5.0);  // ints widen to double
  EXPECT_TRUE(p.flag("on"));
  EXPECT_EQ(p.text("mode"), "x");
  EXPECT_EQ(p.vec3("size"), Vec3(1, 2, 3));
  EXPECT_THROW(p.real("undeclared"), Error);
  EXPECT_THROW(p.text("alpha"), Error);
}

TEST(Params, ChecksRangesAndChoices) {
  ParamSchema schema;
  ParamSpec& spec = schema.real("sigma", 1.5, "s").range(0.0, 10.0);
  EXPECT_TRUE(spec.check(2.0).empty());
  EXPECT_EQ(spec.check(11.0), "a finite double in [0, 10]");
  EXPECT_FALSE(spec.check(std::nan("")).empty());
  EXPECT_FALSE(spec.check(std::string("x")).empty());
  ParamSpec& mode = schema.text("mode", "a", "m").one_of({"a", "b"});
  EXPECT_TRUE(mode.check(std::string("b")).empty());
  EXPECT_EQ(mode.check(std::string("c")), "one of: a, b");
  EXPECT_THROW(schema.real("sigma", 1.0, "again"), Error);
}

TEST(Params, SuggestsCloseNamesOnly) {
  EXPECT_EQ(closest_name("sigmaa", {"alpha", "sigma", "samples"}), "sigma");
  EXPECT_EQ(closest_name("max_iteration", {"max_iterations", "tolerance"}), "max_iterations");
  EXPECT_EQ(closest_name("zzzzzz", {"alpha", "sigma"}), "");
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
}

// Brute force: the distance to a solid is the distance to the nearest point of a dense sampling
// of its surface (outside), which bounds the analytic value within the sampling step.
TEST(World, PrimitiveDistancesMatchBruteForceSurfaceSampling) {
  const World world = parse_world(R"(world:
  - {type: sphere, centre: [0, 0, 0], radius: 1.0}
  - {type: box, centre: [4, 0, 0], size: [1, 2, 3]}
  - {type: cylinder, centre: [0, 4, 0], radius: 0.5, height: 2}
)",
                                  "w.yaml");
  std::vector<Vec3> surface;
  const int n = 120;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const double u = double(i) / n, v = double(j) / n;
      const double theta = M_PI * u, phi = 2 * M_PI * v;
      surface.emplace_back(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      // box faces
      const double a = -1 + 2 * u, b = -1 + 2 * v;
      for (int s : {-1, 1}) {
        surface.emplace_back(4 + 0.5 * s, 1.0 * a, 1.5 * b);
        surface.emplace_back(4 + 0.5 * a, 1.0 * s, 1.5 * b);
        surface.emplace_back(4 + 0.5 * a, 1.0 * b, 1.5 * s);
        // cylinder caps and side
        const double r = 0.5 * u;
        surface.emplace_back(r * std::cos(phi), 4 + r * std::sin(phi), 1.0 * s);
      }
      surface.emplace_back(0.5 * std::cos(phi), 4 + 0.5 * std::sin(phi), -1 + 2 * u);
    }
  }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coordinate(-3.0, 7.0);
  int checked = 0;
  while (checked < 200) {
    const Vec3 p(coordinate(rng), coordinate(rng), coordinate(rng) * 0.5);
    Vec3 gradient;
    const double d = world.distance(p, &gradient);
    if (d <= 0.05) continue;  // outside points only: brute force on the surface is exact there
    double brute = 1e9;
    for (const auto& s : surface) brute = std::min(brute, (p - s).norm());
    EXPECT_NEAR(d, brute, 0.03) << p.transpose();
    // The gradient points away from the closest surface point and has unit length.
    EXPECT_NEAR(gradient.norm(), 1.0, 1e-12);
    const double step = 1e-6;
    for (int axis = 0; axis < 3; ++axis) {
      Vec3 q = p;
      q[axis] += step;
      EXPECT_NEAR((world.distance(q) - d) / step, gradient[axis], 1e-4);
    }
    ++checked;
  }
}

TEST(World, InsideDistancesAreNegativeWithOutwardGradients) {
  const World world = parse_world("world: [{type: box, centre: [0, 0, 0], size: [2, 4, 6]}]", "w");
  Vec3 g;
  EXPECT_DOUBLE_EQ(world.distance(Vec3(0.8, 0, 0), &g), -0.2);
  EXPECT_EQ(g, Vec3(1, 0, 0));
  const World plane = parse_world("world: [{type: plane, point: [0, 0, 1], normal: [0, 0, 2]}]", "w");
  EXPECT_DOUBLE_EQ(plane.distance(Vec3(5, 5, 0.25), &g), -0.75);
  EXPECT_EQ(g, Vec3(0, 0, 1));
}

TEST(World, MalformedWorldsNameFileLineAndKey) {
  auto message = [](const std::string& text) {
    try {
      parse_world(text, "w.yaml");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("world: [{type: sphre, centre: [0, 0, 0], radius: 1}]").find("did you mean 'sphere'?"),
            std::string::npos);
  EXPECT_NE(message("world:\n  - {type: sphere, centre: [0, 0], radius: 1}").find("w.yaml:2:"), std::string::npos);
  EXPECT_NE(message("world: [{type: sphere, centre: [0, 0, 0], radius: -1}]").find("radius' must be > 0"),
            std::string::npos);
  EXPECT_NE(message("world: [{type: sphere, centre: [0, 0, 0], radius: 1, colour: red}]").find("unknown key 'colour'"),
            std::string::npos);
  EXPECT_NE(message("nothing: here").find("missing key 'world'"), std::string::npos);
}

}  // namespace
}  // namespace c3to
