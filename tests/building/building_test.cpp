// The generated indoor building: the generator reproduces the shipped example, and the mesh is a
// usable ground truth (solid walls, open doors, a path from room to room).

#include "plugin_fixture.hpp"
#include "temp_dir.hpp"

#include <c3to/global_planner.hpp>
#include <c3to/ground_truth.hpp>
#include <c3to/io.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

namespace c3to {
namespace {

const std::string kExample = std::string(C3TO_SOURCE_DIR) + "/examples/worlds/building.obj";
const std::string kScript = std::string("/usr/bin/python3 ") + C3TO_SOURCE_DIR + "/scripts/make_building.py";

int run(const std::string& command) { return std::system((command + " 2>/dev/null").c_str()); }

TEST(Building, TheGeneratorReproducesTheShippedExample) {
  test::TempDir dir;
  const std::string out = dir.file("building.obj");
  ASSERT_EQ(run(kScript + " --out " + out), 0);
  EXPECT_EQ(io::read_file_bytes(out), io::read_file_bytes(kExample))
      << "examples/worlds/building.obj is stale: regenerate it with scripts/make_building.py --out examples/worlds/building.obj";
}

TEST(Building, TheGeneratorRejectsBadParameters) {
  test::TempDir dir;
  const std::string out = dir.file("b.obj");
  EXPECT_NE(run(kScript + " --out " + out + " --door-height 4"), 0);
  EXPECT_NE(run(kScript + " --out " + out + " --rooms-per-side 0"), 0);
  EXPECT_NE(run(kScript + " --out " + out + " --wall -1"), 0);
  // Other parameters give another, valid building.
  ASSERT_EQ(run(kScript + " --out " + out + " --rooms-per-side 5 --corridor-width 3"), 0);
  const GroundTruthPtr truth = load_ground_truth(out);
  EXPECT_GT(truth->bounds().size().x(), 25.0);
}

// The default building: corridor y in [-1, 1] along x; rooms 5 x 4 m from x = 0.2, 0.2 m walls,
// doors 1 m wide and 2.1 m high at each room's centre; 3 m floor to ceiling.
TEST(Building, IsAGroundTruthWithSolidWallsAndOpenDoors) {
  const GroundTruthPtr truth = load_ground_truth(kExample);
  // The mesh reader stores coordinates as float: compare to 1e-5 m.
  constexpr double kTol = 1e-5;
  EXPECT_LT((truth->bounds().min - Vec3(0, -5.4, -0.2)).norm(), kTol);
  EXPECT_LT((truth->bounds().max - Vec3(15.8, 5.4, 3.2)).norm(), kTol);
  const double room_x = 0.2 + 2.5;  // centre of the first room
  // Free space: the room's centre at 1.5 m is 1.5 m from floor and ceiling and 2 m from the side walls.
  EXPECT_NEAR(truth->distance(Vec3(room_x, 3.2, 1.5)), 1.5, kTol);
  EXPECT_NEAR(truth->distance(Vec3(room_x + 3.0, 0.0, 1.0)), 1.0, kTol);  // corridor: 1 m from both walls and floor
  // Inside walls and slabs: negative.
  EXPECT_LT(truth->distance(Vec3(room_x + 1.5, 1.1, 1.0)), 0.0);  // corridor wall beside the door
  EXPECT_LT(truth->distance(Vec3(5.3, 2.0, 1.0)), 0.0);           // partition
  EXPECT_GT(truth->distance(Vec3(5.3, 3.2, 1.0)), 0.4);           // the door in it
  EXPECT_LT(truth->distance(Vec3(7.0, 0.0, -0.1)), 0.0);          // floor slab
  // Through the door: a ray across the corridor flies through the room to the outer wall; a
  // metre to the side it stops at the corridor wall.
  double r = 0;
  ASSERT_TRUE(truth->cast_ray(Vec3(room_x, 0.0, 1.0), Vec3::UnitY(), 20, &r));
  EXPECT_NEAR(r, 5.2, kTol);
  ASSERT_TRUE(truth->cast_ray(Vec3(room_x + 1.0, 0.0, 1.0), Vec3::UnitY(), 20, &r));
  EXPECT_NEAR(r, 1.0, kTol);
  // Above the door (lintel from 2.1 m).
  ASSERT_TRUE(truth->cast_ray(Vec3(room_x, 0.0, 2.5), Vec3::UnitY(), 20, &r));
  EXPECT_NEAR(r, 1.0, kTol);
}

TEST(Building, AGlobalPathLeadsFromARoomThroughTheCorridorToAnother) {
  const GroundTruthPtr truth = load_ground_truth(kExample);
  // Doors are 1 m wide: a cell is traversable from robot_radius + half its diagonal, so a 0.1 m
  // grid aligned with the door centres lets a 0.2 m robot through.
  const FieldPtr field = make_ground_truth_field(truth, Aabb{Vec3(0.2, -5.2, 1.0), Vec3(15.6, 5.2, 1.4)});
  PluginRegistry& registry = test::registry_with("global_planners");
  const auto planner = registry.create<GlobalPlanner>(
      "lazy_theta_star", test::make_params(registry, "lazy_theta_star", {{"resolution", 0.1}, {"robot_radius", 0.2}}));
  GlobalPlanRequest request;
  request.start = Vec3(2.7, 3.2, 1.2);    // first north room
  request.goal = Vec3(13.1, -3.2, 1.2);   // last south room
  request.field = field.get();
  const GlobalPlanResult r = planner->plan(request);
  ASSERT_EQ(r.status, GlobalPlanStatus::kFound) << r.message;
  // Out through one door, along the corridor, in through another.
  EXPECT_GT(r.length_m, (request.goal - request.start).norm() + 0.5);
  double min_clearance = std::numeric_limits<double>::infinity();
  bool crossed_corridor = false;
  for (std::size_t k = 0; k + 1 < r.path.waypoints.size(); ++k) {
    const Vec3 a = r.path.waypoints[k], b = r.path.waypoints[k + 1];
    for (int i = 0; i <= 100; ++i) {
      const Vec3 p = a + (b - a) * (i / 100.0);
      min_clearance = std::min(min_clearance, truth->distance(p));
      crossed_corridor |= std::abs(p.y()) < 0.5;
    }
  }
  EXPECT_GE(min_clearance, 0.2);
  EXPECT_TRUE(crossed_corridor);
}

}  // namespace
}  // namespace c3to
