// The generated indoor floor (generate_indoor, `generator: {type: indoor}`): seeded, its given
// path clear by robot_radius + 0.2 m on the exact world, doors open and at least 0.8 m wide,
// turns at doors, loop missions, unmapped obstacles across the straight line, clear errors.

#include "c3to/error.hpp"
#include "c3to/scenario.hpp"
#include "c3to/world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace c3to {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSeeds = 40;

IndoorLayout layout_of(std::uint64_t seed, IndoorOptions o = {}) {
  o.seed = seed;
  return generate_indoor_layout(o);
}

double path_length(const std::vector<Vec3>& w) {
  double length = 0.0;
  for (std::size_t i = 1; i < w.size(); ++i) length += (w[i] - w[i - 1]).norm();
  return length;
}

/// The path's unit direction at arc length `s` (clamped to the path).
Vec3 heading_at(const std::vector<Vec3>& w, double s) {
  double at = 0.0;
  for (std::size_t i = 1; i < w.size(); ++i) {
    const double step = (w[i] - w[i - 1]).norm();
    if (step > 0.0 && (at + step >= s || i + 1 == w.size())) return (w[i] - w[i - 1]) / step;
    at += step;
  }
  return Vec3::UnitX();
}

std::string error_of(const std::string& text) {
  try {
    parse_scenario(text, "s.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(IndoorScenario, TheSameSeedGivesTheSameWorldAndMission) {
  for (std::uint64_t seed : {1u, 7u, 23u}) {
    const IndoorLayout a = layout_of(seed), b = layout_of(seed);
    EXPECT_EQ(world_yaml(a.scenario.world), world_yaml(b.scenario.world)) << "seed " << seed;
    EXPECT_EQ(a.path.waypoints, b.path.waypoints) << "seed " << seed;
    EXPECT_EQ(a.path_doors, b.path_doors);
    EXPECT_EQ(a.loop, b.loop);
  }
  EXPECT_NE(world_yaml(layout_of(1).scenario.world), world_yaml(layout_of(2).scenario.world));
  // From YAML: the seed is the only source of randomness there too.
  const std::string text = "name: i\ngenerator: {type: indoor, seed: 5}\n";
  const Scenario x = parse_scenario(text, "a.yaml"), y = parse_scenario(text, "b.yaml");
  EXPECT_EQ(world_yaml(x.world), world_yaml(y.world));
  EXPECT_EQ(world_yaml(x.world), world_yaml(layout_of(5).scenario.world));
}

TEST(IndoorScenario, EveryWaypointKeepsTheClearanceOnTheExactWorld) {
  for (double radius : {0.3, 0.2}) {
    IndoorOptions o;
    o.robot_radius = radius;
    o.min_door_width = std::max(0.8, 2.0 * (radius + 0.2));
    o.furniture_density = 0.3;  // crowded rooms: the placement, not luck, keeps the path clear
    for (int seed = 1; seed <= kSeeds; ++seed) {
      const IndoorLayout l = layout_of(seed, o);
      const std::vector<Vec3>& w = l.path.waypoints;
      ASSERT_GE(w.size(), 10u);
      for (std::size_t i = 0; i < w.size(); ++i) {
        ASSERT_GE(l.scenario.world.distance(w[i]), radius + 0.2 - 1e-9) << "seed " << seed << " waypoint " << i;
        if (i > 0) ASSERT_LE((w[i] - w[i - 1]).norm(), o.path_spacing + 1e-9) << "seed " << seed << " waypoint " << i;
      }
      // Start and goal are the path's ends, free, and inside the floor's walls.
      EXPECT_EQ(l.scenario.start, w.front());
      EXPECT_EQ(l.scenario.goal, w.back());
      EXPECT_EQ(l.scenario.path.waypoints, w);
      EXPECT_GE(l.scenario.world.distance(l.scenario.start), radius + 0.2);
      EXPECT_GE(l.scenario.world.distance(l.scenario.goal), radius + 0.2);
      EXPECT_TRUE(l.scenario.world.bounds().contains(l.scenario.start));
      EXPECT_EQ(l.repaired, 0) << "seed " << seed << ": the placement should never need the repair";
    }
  }
}

TEST(IndoorScenario, TheRangesEndsStillGiveCleanPaths) {
  std::vector<IndoorOptions> variants(6);
  variants[0].rooms = 2;
  variants[1].rooms = 5;
  variants[1].loop_probability = 1.0;
  variants[2].rooms = 40;
  variants[2].furniture_density = 1.0;
  variants[2].unmapped = 20;
  variants[3].min_room_size = variants[3].max_room_size = 2.5;
  variants[3].min_door_width = 0.8, variants[3].max_door_width = 1.7;
  variants[3].robot_radius = 0.2;
  variants[4].robot_radius = 1.0;
  variants[4].min_door_width = variants[4].max_door_width = 2.4;
  variants[4].min_room_size = 3.2, variants[4].max_room_size = 6.0;
  variants[4].corridor_width = 2.4;
  variants[4].flight_height = 1.2;
  variants[4].door_height = variants[4].low_ceiling_height = 2.5;
  variants[4].ceiling_height = 3.0;
  variants[5].low_ceiling_probability = variants[5].overhang_probability = variants[5].room_door_probability = 1.0;
  variants[5].pillar_fraction = 1.0;
  for (std::size_t v = 0; v < variants.size(); ++v) {
    for (int seed = 1; seed <= 15; ++seed) {
      const IndoorLayout l = layout_of(seed, variants[v]);
      const double clear = variants[v].robot_radius + 0.2;
      for (const Vec3& w : l.path.waypoints) ASSERT_GE(l.scenario.world.distance(w), clear - 1e-9) << "variant " << v << " seed " << seed;
      EXPECT_GE(l.path_doors.size(), 1u);
      if (v == 1) EXPECT_TRUE(l.loop) << "seed " << seed;
    }
  }
}

TEST(IndoorScenario, DoorsAreOpenAtLeast08MetresWideInSolidWalls) {
  IndoorOptions o;
  o.robot_radius = 0.2;
  o.min_door_width = 0.8;
  o.max_door_width = 0.9;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const IndoorLayout l = layout_of(seed, o);
    ASSERT_FALSE(l.doors.empty());
    for (const IndoorDoor& d : l.doors) {
      EXPECT_GE(d.width, 0.8);
      EXPECT_LE(d.width, 0.9);
      // Open: the centre is half the width from the jambs; solid: 10 cm beyond a jamb is wall.
      const Vec3 along(-d.normal.y(), d.normal.x(), 0.0);
      EXPECT_NEAR(l.scenario.world.distance(d.centre), std::min(0.5 * d.width, o.door_height - o.flight_height), 1e-9);
      EXPECT_LT(l.scenario.world.distance(d.centre + along * (0.5 * d.width + 0.1)), 0.0);
      EXPECT_LT(l.scenario.world.distance(d.centre - along * (0.5 * d.width + 0.1)), 0.0);
      // The lintel closes the wall above the door.
      EXPECT_LT(l.scenario.world.distance(Vec3(d.centre.x(), d.centre.y(), o.door_height + 0.1)), 0.0);
    }
  }
}

TEST(IndoorScenario, EveryFloorHasADeadEndRoomAndEveryRoomADoor) {
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const IndoorLayout l = layout_of(seed);
    std::vector<int> doors_of(8, 0);
    for (const IndoorDoor& d : l.doors) {
      for (int room : {d.room_a, d.room_b}) {
        if (room >= 0) ++doors_of[static_cast<std::size_t>(room)];
      }
    }
    EXPECT_EQ(std::count(doors_of.begin(), doors_of.end(), 0), 0) << "seed " << seed;
    EXPECT_GE(std::count(doors_of.begin(), doors_of.end(), 1), 1) << "seed " << seed;
  }
}

TEST(IndoorScenario, ThePathTurnsNinetyDegreesOrMoreAtDoors) {
  int missions_with_a_turn = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const IndoorLayout l = layout_of(seed);
    const std::vector<Vec3>& w = l.path.waypoints;
    bool turned = false;
    for (int k : l.path_doors) {
      const Vec3 centre = l.doors[static_cast<std::size_t>(k)].centre;
      // The door centre is a waypoint; the heading 1.3 m before it and 1.3 m after it.
      double s = 0.0;
      std::size_t i = 0;
      for (; i < w.size() && (w[i] - centre).norm() > 1e-9; ++i) {
        if (i + 1 < w.size()) s += (w[i + 1] - w[i]).norm();
      }
      ASSERT_LT(i, w.size()) << "seed " << seed << ": door " << k << " is not on the path";
      s -= i + 1 < w.size() ? (w[i + 1] - w[i]).norm() : 0.0;
      const double turn = std::acos(std::clamp(heading_at(w, s - 1.3).dot(heading_at(w, s + 1.3)), -1.0, 1.0));
      if (turn >= kPi / 2 - 1e-6) turned = true;
    }
    missions_with_a_turn += turned;
  }
  // Rooms open off the corridor's side: most missions turn a right angle at a door.
  RecordProperty("missions_with_a_right_angle_turn_at_a_door", missions_with_a_turn);
  EXPECT_GE(missions_with_a_turn, kSeeds / 2);
}

TEST(IndoorScenario, LoopMissionsEndNearTheStartAfterALongPath) {
  int loops = 0, others = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const IndoorLayout l = layout_of(seed);
    const std::vector<Vec3>& w = l.path.waypoints;
    const double gap = (w.back() - w.front()).norm(), length = path_length(w);
    if (!l.loop) {
      ++others;
      continue;
    }
    ++loops;
    EXPECT_LE(gap, 6.0) << "seed " << seed;
    EXPECT_GE(length, 3.0 * gap) << "seed " << seed;
    EXPECT_GE(length, 12.0) << "seed " << seed;
    EXPECT_GE(l.path_doors.size(), 3u) << "seed " << seed << ": out through the corridor, back through a room";
  }
  RecordProperty("loop_missions", loops);
  EXPECT_GE(loops, 3);
  EXPECT_GE(others, 3);
  // No loop when it is not asked for.
  IndoorOptions o;
  o.loop_probability = 0.0;
  for (int seed = 1; seed <= 10; ++seed) EXPECT_FALSE(layout_of(seed, o).loop);
}

TEST(IndoorScenario, UnmappedObstaclesStandAcrossTheStraightLineThePathBendsRound) {
  int total = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const IndoorLayout l = layout_of(seed);
    const World& world = l.scenario.world;
    const std::vector<Vec3>& w = l.path.waypoints;
    int unmapped = 0;
    for (const Primitive& p : world.primitives()) {
      if (p.mapped) continue;
      ++unmapped;
      // Two waypoints less than 6 m apart whose straight line runs through the obstacle.
      bool across = false;
      for (std::size_t i = 0; i < w.size() && !across; ++i) {
        for (std::size_t j = i + 2; j < w.size() && (w[j] - w[i]).norm() < 6.0 && !across; ++j) {
          for (int k = 0; k <= 50 && !across; ++k) across = p.distance(w[i] + (w[j] - w[i]) * (k / 50.0)) < 0.0;
        }
      }
      EXPECT_TRUE(across) << "seed " << seed << ": an unmapped obstacle away from the path";
    }
    EXPECT_EQ(unmapped, l.unmapped);
    EXPECT_LE(unmapped, 2);
    EXPECT_EQ(world.prior_map().primitives().size(), world.primitives().size() - static_cast<std::size_t>(unmapped));
    total += unmapped;
  }
  RecordProperty("unmapped_obstacles", total);
  EXPECT_GE(total, kSeeds);  // most missions meet one or two
}

TEST(IndoorScenario, GoalOnlyHasTheSameWorldStartAndGoal) {
  IndoorOptions o;
  o.goal_only = true;
  for (std::uint64_t seed : {3u, 4u}) {
    const IndoorLayout given = layout_of(seed), goal_only = layout_of(seed, o);
    EXPECT_TRUE(goal_only.scenario.goal_only);
    EXPECT_TRUE(goal_only.scenario.path.waypoints.empty());
    EXPECT_EQ(goal_only.scenario.start, given.scenario.start);
    EXPECT_EQ(goal_only.scenario.goal, given.scenario.goal);
    EXPECT_EQ(world_yaml(goal_only.scenario.world), world_yaml(given.scenario.world));
  }
  const Scenario s = parse_scenario("name: g\nrobot_radius: 0.25\ngenerator: {type: indoor, seed: 3, goal_only: true}\n", "g.yaml");
  EXPECT_TRUE(s.goal_only);
  EXPECT_TRUE(s.path.waypoints.empty());
  EXPECT_EQ(s.robot_radius, 0.25);
  IndoorOptions r;
  r.seed = 3;
  r.robot_radius = 0.25;
  r.goal_only = true;
  EXPECT_EQ(s.goal, generate_indoor(r).goal);
}

TEST(IndoorScenario, TheExampleLoads) {
  const Scenario s = load_scenario(std::string(C3TO_SOURCE_DIR) + "/examples/scenarios/indoor.yaml");
  EXPECT_EQ(s.name, "indoor");
  EXPECT_FALSE(s.goal_only);
  EXPECT_GT(s.path.waypoints.size(), 20u);
  EXPECT_EQ(s.start, s.path.waypoints.front());
  EXPECT_GT(s.world.primitives().size(), 20u);
  // The goal-only example is the same family: per seed the same floor, start and goal.
  const Scenario g = load_scenario(std::string(C3TO_SOURCE_DIR) + "/examples/scenarios/indoor_goal_only.yaml");
  EXPECT_TRUE(g.goal_only);
  EXPECT_EQ(world_yaml(g.world), world_yaml(s.world));
  EXPECT_EQ(g.start, s.start);
  EXPECT_EQ(g.goal, s.goal);
}

TEST(IndoorScenario, BadParametersNameFileKeyAndExpectation) {
  auto gen = [](const std::string& inside) { return "name: i\ngenerator: {type: indoor, " + inside + "}\n"; };
  struct Case {
    std::string text, expected[3];
  };
  const Case cases[] = {
      {gen("rooms: 1"), {"s.yaml:2:", "'rooms'", "[2, 40]"}},
      {gen("rooms: 2.5"), {"s.yaml:2:", "generator.rooms", "whole number"}},
      {gen("door_width: [0.6, 1.0]"), {"s.yaml:2:", "'door_width'", "0.8"}},
      {gen("door_width: [1.2, 1.0]"), {"s.yaml:2:", "'door_width'", "min <= max"}},
      {gen("door_width: 1.0"), {"s.yaml:2:", "generator.door_width", "[min, max]"}},
      {gen("room_size: [2.0, 4.0]"), {"s.yaml:2:", "'room_size'", "2.5"}},
      {gen("loop_probability: 1.5"), {"s.yaml:2:", "'loop_probability'", "[0, 1]"}},
      {gen("corridor_width: 0.9"), {"s.yaml:2:", "'corridor_width'", "robot_radius"}},
      {gen("door_height: 1.2"), {"s.yaml:2:", "'door_height'", "flight_height"}},
      {gen("low_ceiling_height: 3.5"), {"s.yaml:2:", "'low_ceiling_height'", "ceiling_height"}},
      {gen("path_spacing: 1.0"), {"s.yaml:2:", "'path_spacing'", "(0, 0.5]"}},
      {gen("seed: -1"), {"s.yaml:2:", "generator.seed", "whole number"}},
      {gen("roomz: 4"), {"s.yaml:2:", "roomz", "rooms"}},
      {"name: i\nrobot_radius: 0.6\ngenerator: {type: indoor}\n", {"s.yaml:", "'door_width'", "1.6"}},
      {"name: i\nstart: [0, 0, 1]\ngenerator: {type: indoor}\n", {"s.yaml:2:", "'start'", "places the start"}},
      {"name: i\ngenerator: {type: indoors}\n", {"s.yaml:2:", "'forest' or 'indoor'", "indoors"}},
  };
  for (const Case& c : cases) {
    const std::string message = error_of(c.text);
    for (const std::string& part : c.expected) {
      EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' missing from: " << message << "\nfor:\n" << c.text;
    }
  }
  IndoorOptions o;
  o.unmapped = 21;
  EXPECT_THROW(generate_indoor(o), Error);
}

}  // namespace
}  // namespace c3to
