#pragma once
// The generated indoor floor (framework-internal): the plan of rooms, corridor and doors
// (indoor.cpp) and the mission on it (indoor_mission.cpp). generate_indoor_layout runs the steps
// in a fixed order on one random engine, so the whole floor is a function of the seed.

#include "c3to/scenario.hpp"

#include <random>
#include <vector>

namespace c3to::indoor {

using Rng = std::mt19937_64;

/// The corridor's index wherever a room index is expected (IndoorDoor::room_a/room_b).
constexpr int kCorridor = -1;

struct Room {
  Aabb interior;   ///< the clear space between the walls' faces, z from 0 to the ceiling
  int row = -1;    ///< -1 south of the corridor, +1 north
  int column = 0;
};

struct Floor {
  IndoorOptions options;
  std::vector<Room> rooms;      ///< south row (columns 0..C-1), then the north row
  std::vector<double> grid_x;   ///< the walls' mid-planes across x: x_0 = 0 .. x_C
  int columns = 0;
  Aabb corridor;                ///< its clear space
  double south_wall_y = 0.0;    ///< the outer walls' mid-planes
  double north_wall_y = 0.0;
  std::vector<IndoorDoor> doors;

  int room_at(int row, int column) const;  ///< -1 when that place holds no room
  int row_length(int row) const;           ///< rooms in the row
  /// The door joining a and b (either order; kCorridor for the corridor), or -1.
  int door_between(int a, int b) const;
  /// The point at the flight height on the `node` side of door `k`, where the path turns: the
  /// corridor's centre line, or a room's inside `inset` from the wall's face.
  Vec3 inner_point(int node, int k) const;
  Vec3 room_centre(int room) const;        ///< at the flight height
};

/// What the mission needs of the door set, drawn before the doors are.
struct MissionPlan {
  bool loop = false;
  int start = 0;     ///< room index
  int far = -1;      ///< loop: the room entered from the corridor
  int goal = -1;     ///< loop: the start room's neighbour in its row; otherwise chosen by plan_route
};

/// The path's corner points and, per segment, the space it crosses (a room, kCorridor, or
/// kThroughDoor for the short pieces either side of a door centre).
constexpr int kThroughDoor = -2;
struct Route {
  std::vector<Vec3> anchors;
  std::vector<int> segment_space;  ///< anchors.size() - 1 entries
  std::vector<int> doors;          ///< the doors passed, in order
  int goal = -1;
};

/// A primitive with whether the clearance repair may drop it (furniture, overhangs, low
/// ceilings, unmapped obstacles: yes; slabs and walls: no).
struct Part {
  Primitive primitive;
  bool removable = true;
};

// indoor.cpp
Floor draw_floor(const IndoorOptions& o, Rng& rng);
MissionPlan draw_mission(const Floor& floor, Rng& rng);
/// Which doors exist (forced where the mission needs them, every room reachable, one dead end),
/// then their widths and places.
void draw_doors(Floor& floor, const MissionPlan& mission, Rng& rng);
void add_structure(const Floor& floor, std::vector<Part>& parts);

// indoor_mission.cpp
Route plan_route(const Floor& floor, const MissionPlan& mission);
/// Unmapped obstacles on room segments, the route bent round each; returns how many.
int add_unmapped(const Floor& floor, Route& route, std::vector<Part>& parts, Rng& rng);
/// Points at most `spacing` apart along the polyline, its corners included.
std::vector<Vec3> densify(const std::vector<Vec3>& anchors, double spacing);
/// Low ceilings, overhangs and furniture, each kept only where it leaves the clearance along `path`.
void furnish(const Floor& floor, const std::vector<Vec3>& path, std::vector<Part>& parts, Rng& rng);
/// Drops removable parts closer than robot_radius + 0.2 m to a waypoint; returns how many.
/// Throws c3to::Error when a wall or slab is that close (a generator bug).
int repair(const Floor& floor, const std::vector<Vec3>& waypoints, std::vector<Part>& parts);

Primitive box_between(const Vec3& lo, const Vec3& hi, bool mapped = true);

}  // namespace c3to::indoor
