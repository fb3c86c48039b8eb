#include "plugin_fixture.hpp"

#include <c3to/global_planner.hpp>
#include <c3to/world.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <regex>

namespace c3to {
namespace {

using test::make_params;
using test::ParamList;
using test::registry_with;

/// The exact distance of an analytic world as a field over fixed bounds; points in `unknown`
/// report status unknown.
class WorldField final : public DistanceField {
 public:
  WorldField(World world, Aabb bounds, Aabb unknown = {}) : world_(std::move(world)), bounds_(bounds), unknown_(unknown) {}
  Aabb bounds() const override { return bounds_; }
  std::uint64_t revision() const override { return 1; }
  std::string describe() const override { return "test world"; }

 protected:
  void evaluate_batch(const Points& points, FieldSamples& out, bool) const override {
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      out.distance[i] = world_.distance(points.col(i));
      out.status[static_cast<std::size_t>(i)] =
          !bounds_.contains(points.col(i)) ? PointStatus::kOutside
          : (!unknown_.empty() && unknown_.contains(points.col(i))) ? PointStatus::kUnknown
                                                                    : PointStatus::kObserved;
    }
  }

 private:
  World world_;
  Aabb bounds_;
  Aabb unknown_;
};

Primitive box(Vec3 centre, Vec3 size) {
  Primitive p;
  p.type = Primitive::Type::kBox;
  p.centre = centre;
  p.size = size;
  return p;
}

std::unique_ptr<GlobalPlanner> make_planner(const std::string& name, const ParamList& values = {}) {
  PluginRegistry& registry = registry_with("global_planners");
  return registry.create<GlobalPlanner>(name, make_params(registry, name, values));
}

/// A serpentine maze on the plane z = 1 (one grid layer): four walls that leave gaps at
/// alternating ends, so the only way from (1, 1) to (9, 9) snakes through all five lanes.
World maze() {
  World w;
  for (int k = 0; k < 4; ++k) {
    const double x = 2.0 * (k + 1);
    const double y = k % 2 == 0 ? 4.0 : 6.0;  // walls from y = 0 to 8, or 2 to 10
    w.add(box(Vec3(x, y, 1.0), Vec3(0.2, 8.0, 4.0)));
  }
  // The outer walls.
  w.add(box(Vec3(5, -0.1, 1), Vec3(10.4, 0.2, 4)));
  w.add(box(Vec3(5, 10.1, 1), Vec3(10.4, 0.2, 4)));
  w.add(box(Vec3(-0.1, 5, 1), Vec3(0.2, 10.4, 4)));
  w.add(box(Vec3(10.1, 5, 1), Vec3(0.2, 10.4, 4)));
  return w;
}

const Aabb kMazeBounds{Vec3(0, 0, 1), Vec3(10, 10, 1)};

/// Smallest exact distance along the polyline, sampled every centimetre.
double path_clearance(const World& world, const GlobalPath& path) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < path.waypoints.size(); ++k) {
    const Vec3 a = path.waypoints[k], b = path.waypoints[k + 1];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.01)));
    for (int i = 0; i <= n; ++i) best = std::min(best, world.distance(a + (b - a) * (double(i) / n)));
  }
  return best;
}

class BothPlanners : public ::testing::TestWithParam<const char*> {};

TEST_P(BothPlanners, FindASafePathThroughAMaze) {
  const World world = maze();
  WorldField field(world, kMazeBounds);
  const auto planner = make_planner(GetParam(), {{"resolution", 0.1}, {"robot_radius", 0.3}});
  GlobalPlanRequest request;
  request.start = Vec3(1, 1, 1);
  request.goal = Vec3(9, 9, 1);
  request.field = &field;
  const GlobalPlanResult r = planner->plan(request);
  ASSERT_EQ(r.status, GlobalPlanStatus::kFound) << r.message;
  ASSERT_GE(r.path.waypoints.size(), 3u);
  EXPECT_EQ(r.path.waypoints.front(), request.start);
  EXPECT_EQ(r.path.waypoints.back(), request.goal);
  // Snaking through five lanes of 8 m is far longer than the 11.3 m diagonal.
  EXPECT_GT(r.length_m, 35.0);
  EXPECT_LT(r.length_m, 60.0);
  // The exact clearance, everywhere along the path, is at least the robot radius.
  EXPECT_GE(path_clearance(world, r.path), 0.3);
  EXPECT_GE(r.min_clearance_m, 0.3);
  EXPECT_GT(r.expansions, 0u);
  EXPECT_EQ(r.grid_cells, 101u * 101u);
  EXPECT_GT(r.total_ms, 0.0);
  EXPECT_GE(r.total_ms, r.search_ms);
}

TEST_P(BothPlanners, ReportNoPathWhenTheGoalIsWalledOff) {
  World world = maze();
  // Close the last lane's gap: the wall at x = 8 now spans the whole height.
  world.add(box(Vec3(8, 1, 1), Vec3(0.2, 2.2, 4)));
  WorldField field(world, kMazeBounds);
  const auto planner = make_planner(GetParam(), {{"resolution", 0.1}});
  GlobalPlanRequest request;
  request.start = Vec3(1, 1, 1);
  request.goal = Vec3(9, 9, 1);
  request.field = &field;
  const GlobalPlanResult r = planner->plan(request);
  EXPECT_EQ(r.status, GlobalPlanStatus::kNoPath) << r.message;
  EXPECT_TRUE(r.path.waypoints.empty());
  EXPECT_NE(r.message.find("no path"), std::string::npos) << r.message;
  EXPECT_GT(r.expansions, 1000u);  // the whole reachable part was searched
}

// A vehicle that stopped closer to a wall than the planning radius (but clear of it) gets a path
// that first leaves the wall, never closer to it than the vehicle is, instead of "start blocked";
// a goal as close stays blocked (it is the mission's, not the planner's to move).
TEST_P(BothPlanners, AStartCloserThanTheRadiusLeavesTheWallWithoutComingCloser) {
  const World world = maze();
  WorldField field(world, kMazeBounds);
  const auto planner = make_planner(GetParam(), {{"resolution", 0.1}, {"robot_radius", 0.3}});
  GlobalPlanRequest request;
  request.field = &field;
  request.start = Vec3(1.78, 1.0, 1.0);  // 0.12 m from the first wall (its face at x = 1.9)
  request.goal = Vec3(9, 9, 1);
  const GlobalPlanResult r = planner->plan(request);
  ASSERT_EQ(r.status, GlobalPlanStatus::kFound) << r.message;
  EXPECT_NE(r.message.find("by a straight way keeping 0.12 m"), std::string::npos) << r.message;
  ASSERT_GE(r.path.waypoints.size(), 3u);
  EXPECT_EQ(r.path.waypoints.front(), request.start);
  // The first leg leaves the wall: at every centimetre at least the start's 0.12 m, and its end
  // keeps the robot radius; the rest of the path keeps the robot radius everywhere.
  GlobalPath first_leg;
  first_leg.waypoints = {r.path.waypoints[0], r.path.waypoints[1]};
  EXPECT_GE(path_clearance(world, first_leg), 0.12 - 1e-9);
  EXPECT_GE(world.distance(r.path.waypoints[1]), 0.3 - 1e-9);
  GlobalPath rest = r.path;
  rest.waypoints.erase(rest.waypoints.begin());
  EXPECT_GE(path_clearance(world, rest), 0.3 - 1e-9);
  // In the wall, or with the goal as close, no path.
  request.start = Vec3(2.0, 1.0, 1.0);
  EXPECT_EQ(planner->plan(request).status, GlobalPlanStatus::kStartBlocked);
  request.start = Vec3(1, 1, 1);
  request.goal = Vec3(9.88, 9, 1);
  EXPECT_EQ(planner->plan(request).status, GlobalPlanStatus::kGoalBlocked);
}

TEST_P(BothPlanners, BlockedEndsAndBadRequestsAreStatuses) {
  const World world = maze();
  WorldField field(world, kMazeBounds);
  const auto planner = make_planner(GetParam(), {{"resolution", 0.1}});
  GlobalPlanRequest request;
  request.field = &field;
  request.start = Vec3(2.0, 1.0, 1.0);  // inside the first wall
  request.goal = Vec3(9, 9, 1);
  EXPECT_EQ(planner->plan(request).status, GlobalPlanStatus::kStartBlocked);
  request.start = Vec3(1, 1, 1);
  request.goal = Vec3(12, 9, 1);  // outside the grid
  GlobalPlanResult r = planner->plan(request);
  EXPECT_EQ(r.status, GlobalPlanStatus::kGoalBlocked);
  EXPECT_NE(r.message.find("outside"), std::string::npos) << r.message;
  request.goal = Vec3(9.9, 9, 1);  // 0.1 m from the outer wall: closer than the robot radius
  EXPECT_EQ(planner->plan(request).status, GlobalPlanStatus::kGoalBlocked);
  request.goal = Vec3(std::nan(""), 9, 1);
  EXPECT_EQ(planner->plan(request).status, GlobalPlanStatus::kInvalidInput);
  request.goal = Vec3(9, 9, 1);
  request.field = nullptr;
  EXPECT_EQ(planner->plan(request).status, GlobalPlanStatus::kInvalidInput);
  // A grid of another resolution than the planner's.
  const DistanceGrid coarse = sample_distance_grid(field, kMazeBounds, 0.5);
  request.grid = &coarse;
  r = planner->plan(request);
  EXPECT_EQ(r.status, GlobalPlanStatus::kInvalidInput);
  EXPECT_NE(r.message.find("resolution"), std::string::npos) << r.message;
}

TEST_P(BothPlanners, AGivenGridGivesTheSamePathWithoutSampling) {
  const World world = maze();
  WorldField field(world, kMazeBounds);
  const auto planner = make_planner(GetParam(), {{"resolution", 0.1}});
  GlobalPlanRequest request;
  request.start = Vec3(1, 1, 1);
  request.goal = Vec3(9, 9, 1);
  request.field = &field;
  const GlobalPlanResult a = planner->plan(request);
  const DistanceGrid grid = sample_distance_grid(field, kMazeBounds, planner->resolution());
  request.grid = &grid;
  const GlobalPlanResult b = planner->plan(request);
  ASSERT_EQ(b.status, GlobalPlanStatus::kFound);
  EXPECT_EQ(a.path.waypoints, b.path.waypoints);
  EXPECT_GT(a.grid_ms, 0.0);
  EXPECT_EQ(b.grid_ms, 0.0);
}

TEST_P(BothPlanners, UnknownSpaceIsBlockedUnlessDeclaredFree) {
  // An open box whose middle slab x in [4, 6] is unknown: the only way across.
  const World world({box(Vec3(5, 5, -10), Vec3(100, 100, 1))});
  const Aabb bounds{Vec3(0, 0, 1), Vec3(10, 10, 1)};
  WorldField field(world, bounds, Aabb{Vec3(4, -1, -1), Vec3(6, 11, 3)});
  GlobalPlanRequest request;
  request.start = Vec3(1, 5, 1);
  request.goal = Vec3(9, 5, 1);
  request.field = &field;
  const GlobalPlanResult blocked = make_planner(GetParam())->plan(request);
  EXPECT_EQ(blocked.status, GlobalPlanStatus::kNoPath);
  EXPECT_NE(blocked.message.find("unknown space"), std::string::npos) << blocked.message;
  EXPECT_EQ(make_planner(GetParam(), {{"unknown_is_free", true}})->plan(request).status, GlobalPlanStatus::kFound);
}

TEST_P(BothPlanners, StopAtTheExpansionLimit) {
  const World world = maze();
  WorldField field(world, kMazeBounds);
  GlobalPlanRequest request;
  request.start = Vec3(1, 1, 1);
  request.goal = Vec3(9, 9, 1);
  request.field = &field;
  const GlobalPlanResult r = make_planner(GetParam(), {{"max_expansions", std::int64_t{50}}})->plan(request);
  EXPECT_EQ(r.status, GlobalPlanStatus::kExpansionLimit);
  EXPECT_EQ(r.expansions, 50u);
}

TEST_P(BothPlanners, UnknownCostPrefersTheSeenWayOverAnUnseenShortcut) {
  // A wall across the room at x = 5 (y 0..7), open beyond its end, which the field has not seen:
  // the band x 2..8 over the wall's length is unknown and reads clear. The unseen shortcut
  // straight across is 8 m, 6 of them unseen; the seen way round the wall's end about 13 m.
  const World world({box(Vec3(5, 3.5, 1), Vec3(0.2, 7.0, 4)), box(Vec3(5, -0.1, 1), Vec3(10.4, 0.2, 4))});
  const Aabb bounds{Vec3(0, 0, 1), Vec3(10, 10, 1)};
  class Unseen final : public DistanceField {
   public:
    explicit Unseen(const World& w) : world_(w) {}
    Aabb bounds() const override { return {Vec3(0, 0, 1), Vec3(10, 10, 1)}; }
    std::uint64_t revision() const override { return 1; }
    std::string describe() const override { return "unseen wall"; }

   protected:
    void evaluate_batch(const Points& points, FieldSamples& out, bool) const override {
      const Aabb unseen{Vec3(2.0, -1.0, -1), Vec3(8.0, 7.0, 3)};
      for (Eigen::Index i = 0; i < points.cols(); ++i) {
        const bool u = unseen.contains(points.col(i));
        out.distance[i] = u ? 1.0 : world_.distance(points.col(i));
        out.status[static_cast<std::size_t>(i)] = u ? PointStatus::kUnknown : PointStatus::kObserved;
      }
    }

   private:
    const World& world_;
  } field(world);
  GlobalPlanRequest request;
  request.start = Vec3(1, 3.5, 1);
  request.goal = Vec3(9, 3.5, 1);
  request.field = &field;
  request.bounds = bounds;
  const auto highest = [](const GlobalPath& p) {
    double y = 0;
    for (const Vec3& w : p.waypoints) y = std::max(y, w.y());
    return y;
  };
  const GlobalPlanResult shortcut = make_planner(GetParam(), {{"unknown_is_free", true}})->plan(request);
  ASSERT_EQ(shortcut.status, GlobalPlanStatus::kFound) << shortcut.message;
  EXPECT_LT(highest(shortcut.path), 5.5) << "without the cost the unseen shortcut is taken";
  const GlobalPlanResult seen =
      make_planner(GetParam(), {{"unknown_is_free", true}, {"unknown_cost", 3.0}})->plan(request);
  ASSERT_EQ(seen.status, GlobalPlanStatus::kFound) << seen.message;
  EXPECT_GT(highest(seen.path), 7.0) << "round the wall's end, which the map has seen: " << seen.message;
  EXPECT_GE(path_clearance(world, seen.path), 0.3);
}

TEST_P(BothPlanners, TheClearanceCostKeepsThePathAwayFromAWall) {
  // A wall along y = 0; start and goal 0.8 m from it. Without the cost the shortest path runs
  // along the wall; with it the path bows out into the open room.
  const World world({box(Vec3(5, -1, 1), Vec3(30, 2, 10))});
  const Aabb bounds{Vec3(-1, 0, 1), Vec3(11, 6, 1)};
  WorldField field(world, bounds);
  GlobalPlanRequest request;
  request.start = Vec3(0, 0.8, 1);
  request.goal = Vec3(10, 0.8, 1);
  request.field = &field;
  const auto furthest = [](const GlobalPath& p) {
    double y = 0;
    for (const Vec3& w : p.waypoints) y = std::max(y, w.y());
    return y;
  };
  const GlobalPlanResult plain = make_planner(GetParam(), {{"cost_weight", 0.0}})->plan(request);
  const GlobalPlanResult aware = make_planner(GetParam(), {{"cost_weight", 10.0}, {"cost_decay", 1.0}})->plan(request);
  ASSERT_EQ(plain.status, GlobalPlanStatus::kFound) << plain.message;
  ASSERT_EQ(aware.status, GlobalPlanStatus::kFound) << aware.message;
  EXPECT_LT(furthest(plain.path), 1.05);
  EXPECT_GT(furthest(aware.path), 1.5);
  EXPECT_GT(aware.length_m, plain.length_m);
}

/// A wall 0.2 m thick along y = 0 with one door of `width` centred at x = kDoorX. The door's
/// centre line is 0.03 m from the nearest column of cell centres of the tests' 0.2 m grid
/// (bounds from x = -3), so no node sits exactly on it.
constexpr double kDoorX = 1.03;
World wall_with_door(double width) {
  const double left = kDoorX - 0.5 * width, right = kDoorX + 0.5 * width;
  return World({box(Vec3(0.5 * (-6.0 + left), 0, 1), Vec3(left + 6.0, 0.2, 4)),
                box(Vec3(0.5 * (right + 6.0), 0, 1), Vec3(6.0 - right, 0.2, 4))});
}
/// Three layers of 0.2 m cells around z = 1 (the wall spans them all).
const Aabb kDoorBounds{Vec3(-3, -3, 0.8), Vec3(3, 3, 1.2)};

TEST_P(BothPlanners, PassAOneMetreDoorWithTheFieldsOwnClearance) {
  // 0.3 m robot + 0.15 m clearance = 0.45 m; the door leaves 0.5 m at its centre line. Cells
  // inflated by half their diagonal (0.17 m at 0.2 m cells) would close it.
  const World world = wall_with_door(1.0);
  WorldField field(world, kDoorBounds);
  const auto planner =
      make_planner(GetParam(), {{"resolution", 0.2}, {"robot_radius", 0.3}, {"clearance", 0.15}});
  GlobalPlanRequest request;
  request.start = Vec3(-1.05, -2.02, 1.0);  // off the cell centres: the connections are checked too
  request.goal = Vec3(2.1, 2.05, 0.95);
  request.field = &field;
  const GlobalPlanResult r = planner->plan(request);
  ASSERT_EQ(r.status, GlobalPlanStatus::kFound) << r.message;
  EXPECT_EQ(r.path.waypoints.front(), request.start);
  EXPECT_EQ(r.path.waypoints.back(), request.goal);
  // Every point of the path, sampled every centimetre, keeps robot_radius + clearance on the
  // exact field. Tolerance 1e-6 m: the grid stores its distances as float.
  EXPECT_GE(path_clearance(world, r.path), 0.45 - 1e-6);
  EXPECT_GE(r.min_clearance_m, 0.45 - 1e-6);
  // Through the door, not around the wall.
  for (std::size_t k = 0; k + 1 < r.path.waypoints.size(); ++k) {
    const Vec3 a = r.path.waypoints[k], b = r.path.waypoints[k + 1];
    if ((a.y() < 0) == (b.y() < 0)) continue;
    const Vec3 crossing = a + (b - a) * (-a.y() / (b.y() - a.y()));
    EXPECT_LT(std::abs(crossing.x() - kDoorX), 0.05) << crossing.transpose();
  }
  EXPECT_LT(r.length_m, 6.0);
}

// A request's robot_radius replaces the planner's parameter: the 1 m door is closed to a
// 0.3 m robot with 0.25 m of clearance (0.55 > 0.5) and open when the request sizes it 0.2 m.
TEST_P(BothPlanners, ARequestsRobotRadiusReplacesTheParameter) {
  const World world = wall_with_door(1.0);
  WorldField field(world, kDoorBounds);
  const auto planner = make_planner(GetParam(), {{"resolution", 0.2}, {"robot_radius", 0.3}, {"clearance", 0.25}});
  GlobalPlanRequest request;
  request.start = Vec3(-1.05, -2.02, 1.0);
  request.goal = Vec3(2.1, 2.05, 0.95);
  request.field = &field;
  request.bounds = kDoorBounds;
  EXPECT_EQ(planner->plan(request).status, GlobalPlanStatus::kNoPath);
  request.robot_radius = 0.2;
  const GlobalPlanResult r = planner->plan(request);
  ASSERT_EQ(r.status, GlobalPlanStatus::kFound) << r.message;
  EXPECT_GE(path_clearance(world, r.path), 0.45 - 1e-6);
}

TEST_P(BothPlanners, NameTheNarrowestPassageWhenNoPathExists) {
  // 0.3 m robot + 0.2 m clearance = 0.5 m through a door that leaves 0.4 m.
  const World world = wall_with_door(0.8);
  WorldField field(world, kDoorBounds);
  const auto planner = make_planner(GetParam(), {{"resolution", 0.2}, {"robot_radius", 0.3}, {"clearance", 0.2}});
  GlobalPlanRequest request;
  request.start = Vec3(-1, -2, 1);
  request.goal = Vec3(2, 2, 1);
  request.field = &field;
  const GlobalPlanResult r = planner->plan(request);
  ASSERT_EQ(r.status, GlobalPlanStatus::kNoPath) << r.message;
  EXPECT_NE(r.message.find("no path"), std::string::npos) << r.message;
  std::smatch m;
  const std::regex pattern(
      R"(narrowest passage at \[(-?[0-9.]+), (-?[0-9.]+), (-?[0-9.]+)\]: (-?[0-9.]+) m of clearance, )"
      R"(([0-9.]+) m less than robot_radius \+ clearance ([0-9.]+) m)");
  ASSERT_TRUE(std::regex_search(r.message, m, pattern)) << r.message;
  const Vec3 where(std::stod(m[1]), std::stod(m[2]), std::stod(m[3]));
  const double clearance = std::stod(m[4]), lacking = std::stod(m[5]), needed = std::stod(m[6]);
  // In the door (within a cell of its centre), with the clearance the grid sees there: at most
  // the door's 0.4 m, at least what the nearest column of cells (0.03 m off centre) has.
  EXPECT_LT(std::abs(where.x() - kDoorX), 0.2) << r.message;
  EXPECT_LE(std::abs(where.y()), 0.2) << r.message;
  EXPECT_NEAR(needed, 0.5, 1e-9);
  EXPECT_GE(clearance, 0.4 - 0.03 - 0.005) << r.message;
  EXPECT_LE(clearance, 0.4 + 0.005) << r.message;
  EXPECT_NEAR(lacking, needed - clearance, 0.011) << r.message;
}

TEST_P(BothPlanners, AGridWithoutAFieldStillGivesASafePath) {
  // With only a grid nothing can be queried: unproven pieces are rejected, the path stays safe.
  const World world = maze();
  WorldField field(world, kMazeBounds);
  const auto planner = make_planner(GetParam(), {{"resolution", 0.1}, {"robot_radius", 0.3}});
  const DistanceGrid grid = sample_distance_grid(field, kMazeBounds, planner->resolution());
  GlobalPlanRequest request;
  request.start = Vec3(1, 1, 1);
  request.goal = Vec3(9, 9, 1);
  request.grid = &grid;
  const GlobalPlanResult r = planner->plan(request);
  ASSERT_EQ(r.status, GlobalPlanStatus::kFound) << r.message;
  EXPECT_GE(path_clearance(world, r.path), 0.3 - 1e-6);
  EXPECT_GE(r.min_clearance_m, 0.3);
}

TEST_P(BothPlanners, AnEdgeTheFieldRejectsIsNotUsedEvenIntoTheGoal) {
  // A dead-end corridor one node wide (0.35 m from each wall at its centre line, 0.3 m needed),
  // the goal at its end. The field reports unknown space between the last two centre nodes
  // (never at a node), so the only edge into the goal is rejected on the field's samples: no
  // path (the narrowest passage beside the goal: squeezing past a wall or through the unknown
  // space), unless unknown_is_free.
  const World world({box(Vec3(2, 0.85, 1), Vec3(8, 1, 4)), box(Vec3(2, -0.85, 1), Vec3(8, 1, 4)),
                     box(Vec3(4.85, 0, 1), Vec3(1, 2, 4))});
  const Aabb bounds{Vec3(0, -0.4, 1), Vec3(4.4, 0.4, 1)};
  WorldField field(world, bounds, Aabb{Vec3(3.84, -0.1, 0), Vec3(3.96, 0.1, 2)});
  GlobalPlanRequest request;
  request.start = Vec3(0.4, 0, 1);
  request.goal = Vec3(4.0, 0, 1);
  request.field = &field;
  const GlobalPlanResult r = make_planner(GetParam(), {{"resolution", 0.2}, {"robot_radius", 0.3}})->plan(request);
  EXPECT_EQ(r.status, GlobalPlanStatus::kNoPath) << r.message;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.message, m, std::regex(R"(narrowest passage at \[(-?[0-9.]+), )"))) << r.message;
  EXPECT_NEAR(std::stod(m[1]), 3.9, 0.15) << r.message;
  const GlobalPlanResult free =
      make_planner(GetParam(), {{"resolution", 0.2}, {"robot_radius", 0.3}, {"unknown_is_free", true}})->plan(request);
  ASSERT_EQ(free.status, GlobalPlanStatus::kFound) << free.message;
  EXPECT_GE(path_clearance(world, free.path), 0.3 - 1e-6);
}

INSTANTIATE_TEST_SUITE_P(GlobalPlanners, BothPlanners, ::testing::Values("astar", "lazy_theta_star"));

TEST(GlobalPlanners, LazyThetaStarIsShorterThanAStarOnOpenGround) {
  // Only a floor far below: every cell is free. The goal is off every lattice direction.
  const World world({box(Vec3(0, 0, -50), Vec3(100, 100, 1))});
  const Aabb bounds{Vec3(-1, -1, 0), Vec3(9, 5, 4)};
  WorldField field(world, bounds);
  GlobalPlanRequest request;
  request.start = Vec3(0, 0, 1);
  request.goal = Vec3(7, 3, 2);
  request.field = &field;
  const GlobalPlanResult astar = make_planner("astar")->plan(request);
  const GlobalPlanResult theta = make_planner("lazy_theta_star")->plan(request);
  ASSERT_EQ(astar.status, GlobalPlanStatus::kFound) << astar.message;
  ASSERT_EQ(theta.status, GlobalPlanStatus::kFound) << theta.message;
  const double straight = (request.goal - request.start).norm();
  EXPECT_LT(theta.length_m, astar.length_m - 0.1);
  EXPECT_LT(theta.length_m, straight * 1.01);
  EXPECT_GT(astar.length_m, straight * 1.03);  // lattice moves cannot follow the diagonal
  EXPECT_LE(theta.path.waypoints.size(), 4u);  // start, one cell centre or two, goal
}

TEST(GlobalPlanners, AreRegisteredAsTheirOwnKind) {
  PluginRegistry& registry = registry_with("global_planners");
  const std::vector<std::string> names = registry.names_of_kind("global_planner");
  EXPECT_EQ(names, (std::vector<std::string>{"astar", "lazy_theta_star"}));
  EXPECT_THROW(registry.create<FieldSource>("astar", make_params(registry, "astar", {})), Error);
}

TEST(DistanceGrid, SamplesTheFieldAtCellCentresAndRejectsBadInput) {
  const World world = maze();
  WorldField field(world, kMazeBounds);
  const DistanceGrid g = sample_distance_grid(field, Aabb{Vec3(0, 0, 0), Vec3(2, 1, 0.5)}, 0.25);
  EXPECT_EQ(g.size, Eigen::Vector3i(9, 5, 3));
  for (std::size_t i = 0; i < g.cell_count(); ++i) {
    EXPECT_EQ(g.index(g.cell(i)), i);
    EXPECT_NEAR(g.distance[i], world.distance(g.centre(g.cell(i))), 1e-6);
  }
  EXPECT_THROW(sample_distance_grid(field, kMazeBounds, 0.0), Error);
  EXPECT_THROW(sample_distance_grid(field, Aabb{}, 0.1), Error);
  try {
    sample_distance_grid(field, Aabb{Vec3(0, 0, 0), Vec3(100, 100, 100)}, 0.01);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("coarser"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace c3to
