// The DistanceField conformance tests on wall_field, with the installed checks: the plugin is
// loaded from its build and checked against the exact half-space x > 5.
#include <c3to/plugin_registry.hpp>
#include <c3to/testing/field_conformance_gtest.hpp>

namespace {

constexpr double kPosition = 5.0;

std::shared_ptr<c3to::FieldSource> make_wall(const c3to::testing::FieldRequest&) {
  static c3to::PluginRegistry registry;
  if (registry.find("wall_field") == nullptr) registry.load_file(WALL_FIELD_PLUGIN);
  c3to::Params params = c3to::Params::defaults(registry.find("wall_field")->schema, "wall_field conformance");
  params.set("position", kPosition);
  return registry.create<c3to::FieldSource>("wall_field", params);
}

/// The solid x > 5 (a plane whose normal points into free space, -x), probed around its face.
const c3to::testing::ConformanceWorld& wall_world() {
  static const c3to::testing::ConformanceWorld world = [] {
    c3to::Primitive plane;
    plane.type = c3to::Primitive::Type::kPlane;
    plane.centre = c3to::Vec3(kPosition, 0.0, 0.0);
    plane.normal = -c3to::Vec3::UnitX();
    c3to::testing::ConformanceWorld w;
    w.truth = c3to::World({plane});
    w.region = c3to::Aabb{c3to::Vec3(3.0, -2.0, -1.0), c3to::Vec3(7.0, 2.0, 2.0)};
    return w;
  }();
  return world;
}

c3to::testing::FieldContract exact() {
  c3to::testing::FieldContract c;
  c.exact_outside = true;
  return c;
}

C3TO_FIELD_CONFORMANCE_TESTS(WallFieldConformance, make_wall, exact(), wall_world())

}  // namespace
