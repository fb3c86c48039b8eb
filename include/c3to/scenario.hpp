#pragma once
// Scenarios: one planning situation with its exact world, for `c3to plan`, tests and benchmarks.
//
//   name: s1_corridor_one_obstacle        # required
//   description: one line                 # optional
//   start: [x, y, z]                      # required, world frame, metres
//   global_path: [[x, y, z], ...]         # the waypoints inline, or
//   global_path_file: path.csv            #   a path file, relative to this file: .csv (x,y,z
//                                         #   per line, an optional header) or .yaml, as
//                                         #   io::read_global_path (c3to/io.hpp) reads it;
//                                         #   ${NAME} in a file name (here and in
//                                         #   ground_truth_file) is the environment variable
//   world:                                # required: primitives as in c3to/world.hpp, the
//     - {type: sphere, centre: [x, y, z], radius: r}   # ground truth; `mapped: false` leaves
//                                         #   one out of the prior map (an unmapped obstacle)
//   ground_truth_file: building.obj       # optional: a mesh (any io::read_mesh format) or an
//                                         #   OctoMap .bt/.ot (occupied leaves as boxes), relative
//                                         #   to this file: solids of the ground truth beside
//                                         #   `world`'s, and part of the prior map (a building's
//                                         #   map with `mapped: false` obstacles placed in it)
//   start_velocity: [vx, vy, vz]          # optional (default rest), m/s: the vehicle's velocity
//                                         #   at the start of a flight and of `c3to plan`
//   robot_radius: 0.3                     # optional (default 0.3 m): a flight whose ground-truth
//                                         #   clearance falls below it collided
//
// Instead of the global path, only `goal: [x, y, z]`: a flight then plans the global path with
// the pipeline's `global_planner` on the prior map and replans it when the map shows it blocked
// (Scenario::goal_only; `c3to plan` needs a path).
//
// Instead of `world` (and optionally the path), a generated world:
//
//   generator: {type: forest, seed: 1, density: 0.08, pole_radius: [0.15, 0.3],
//               area: [[x0, y0], [x1, y1]], height: 4.0, keep_clear: 1.0}
//
// makes a seeded random forest of vertical poles (see ForestOptions) with a floor; without a
// global path the path is the straight line from `start` to `goal: [x, y, z]`.
//
//   generator: {type: indoor, seed: 1, rooms: 8, room_size: [3.0, 5.0], door_width: [1.0, 1.4],
//               furniture_density: 0.1, ceiling_height: 2.8, loop_probability: 0.3, goal_only: false}
//
// makes a seeded floor of rooms along a corridor with doors, furniture, pillars, low ceilings and
// overhangs (see IndoorOptions for every key and its default). The generator places `start` and
// the goal and writes the global path through the door centres (or, with `goal_only: true`, only
// the goal), so an indoor scenario gives neither `start`, `goal` nor a global path; the
// scenario's `robot_radius` is the clearance radius the generator keeps the path clear for.
//
// The loader checks the structure (and reports file:line:column and key); it does not judge the
// geometry: a start inside an obstacle or a NaN waypoint is the planner's status to report.

#include "c3to/ground_truth.hpp"
#include "c3to/types.hpp"
#include "c3to/world.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace c3to {

struct Scenario {
  std::string name;
  std::string description;
  std::string source;      ///< the file it was read from, or the origin given to parse_scenario
  Vec3 start = Vec3::Zero();
  Vec3 start_velocity = Vec3::Zero();  ///< m/s, the vehicle's velocity at the start of a flight or plan
  double robot_radius = 0.3;           ///< metres, > 0
  GlobalPath path;         ///< empty when goal_only
  /// Only a goal was given (no global path): a flight plans the path (FlightOptions, the
  /// pipeline's global_planner). `goal` is the scenario's goal whenever one was given.
  bool goal_only = false;
  Vec3 goal = Vec3::Zero();
  /// The primitives of the ground truth (`world:` or the generator's); World::prior_map() holds
  /// those the prior map knows.
  World world;
  /// The solids of `ground_truth_file` (a mesh or an OctoMap), null when none is given: ground
  /// truth and prior map alike.
  GroundTruthPtr file_truth;

  /// The whole ground truth: file_truth and world's primitives together. Everything measured of
  /// a plan or a flight (clearance, collisions) and every simulated sensor reads this.
  GroundTruthPtr truth() const;
  /// What the vehicle knows before it flies: file_truth and world's mapped primitives.
  GroundTruthPtr prior_map() const;
};

/// A seeded random forest: vertical poles (cylinders) on a floor plane at z = 0.
struct ForestOptions {
  std::uint64_t seed = 1;               ///< the same seed gives the same forest
  double density = 0.08;                ///< poles per square metre of `area`, > 0
  double min_radius = 0.15;             ///< pole radii drawn uniformly in [min, max] metres, > 0
  double max_radius = 0.3;
  Vec3 area_min = Vec3(1.0, -4.0, 0.0); ///< the poles' footprint (x, y used), metres
  Vec3 area_max = Vec3(11.0, 4.0, 0.0);
  double height = 4.0;                  ///< metres, > 0
  /// No pole surface closer than this to the start or the goal (default 1 m), >= 0.
  double keep_clear = 1.0;
  Vec3 start = Vec3(0.0, 0.0, 1.5);
  Vec3 goal = Vec3(12.0, 0.0, 1.5);
  double path_spacing = 0.5;            ///< the straight global path's waypoint spacing, > 0
  /// Poles no closer than this to each other, surface to surface in the xy-plane (default 0:
  /// anywhere), >= 0 metres; a pole that finds no such place in 100 draws is left out.
  double min_gap = 0.0;
  /// A floor plane at z = 0 (default true); false: poles in the open, nothing else.
  bool floor = true;
};

/// The forest scenario: floor + poles, the straight path start -> goal. Throws c3to::Error
/// naming the option for a value out of range (at most 10 000 poles).
Scenario generate_forest(const ForestOptions& options);

/// A seeded generated indoor floor, all boxes and cylinders (c3to/world.hpp). The plan, x east, y
/// north, z up, metres: a corridor along +x (its centre line y = 0) between a south and a north row
/// of rooms, ceil(rooms / 2) columns (an odd count leaves the last north place empty); floor and
/// ceiling slabs, walls `wall_thickness` thick from floor to ceiling with door openings
/// (`door_height` high, a lintel above). Every room has a door to the corridor or to a neighbouring
/// room in its row (a corridor door with probability 0.7, the others with `room_door_probability`,
/// a corridor door added wherever nothing else reaches a room), at least one room has a single door
/// (a dead end), and the corridor's two ends are dead ends. The mission runs from a corner of the
/// start room (robot_radius + 0.7 m from its walls, far from its door) through door centres to a
/// corner of the goal room, straight through each door and turning inside the rooms and on the
/// corridor's centre line (90 degrees or more at the corridor's doors). A loop mission (drawn with
/// `loop_probability`) leaves the start room for the corridor, enters a room two or more columns
/// along and comes back through a chain of rooms to the start room's neighbour (its corner nearest
/// the start; the two legs share no space); the other missions go to the room farthest along the
/// doors. `unmapped` obstacles (pillars and cabinets with `mapped: false`) stand on the straight
/// line between a room's two path points; the given path bends round them, the straight line (what
/// a planner on the prior map takes) crosses them. Furniture (boxes on the floor and floor-to-
/// ceiling pillars), low ceilings and overhangs (boxes hanging from the ceiling, their undersides
/// above the flight height plus the clearance) are placed where they keep the clearance from the
/// path. The generator checks every waypoint keeps robot_radius + 0.2 m of exact distance to the
/// world and removes furniture or overhangs that would not (a repair; the structure never needs
/// one). The same seed gives the same world and mission.
struct IndoorOptions {
  std::uint64_t seed = 1;          ///< the same seed gives the same floor and mission
  int rooms = 8;                   ///< rooms, in [2, 40] (a loop mission needs >= 5)
  double min_room_size = 3.0;      ///< clear room width (x, per column) and depth (y, per row)
  double max_room_size = 5.0;      ///<   drawn in [min, max] m; min >= 2.5 and >= max_door_width + 0.8
  double corridor_width = 2.0;     ///< clear width, m, in [2 (robot_radius + 0.2), 10]
  double min_door_width = 1.0;     ///< door widths drawn in [min, max] m; min >= 0.8 and
  double max_door_width = 1.4;     ///<   >= 2 (robot_radius + 0.2), so the door centre keeps the clearance
  double door_height = 2.0;        ///< m, in (flight_height + robot_radius + 0.2, ceiling_height]
  double ceiling_height = 2.8;     ///< floor to ceiling, m, in [door_height, 10]
  double low_ceiling_height = 2.2; ///< a low stretch's ceiling, m, in [door_height, ceiling_height]
  double low_ceiling_probability = 0.25;  ///< per room and for each corridor column, in [0, 1]
  double overhang_probability = 0.4;      ///< one hanging box per room and corridor column, in [0, 1]
  double furniture_density = 0.1;  ///< furniture items per square metre of room floor, in [0, 1]
  double pillar_fraction = 0.3;    ///< the share of furniture items that are pillars, in [0, 1]
  int unmapped = 2;                ///< unmapped obstacles on the path's rooms (fewer when too few fit), in [0, 20]
  double loop_probability = 0.3;   ///< the chance of a loop mission, in [0, 1]
  double room_door_probability = 0.4;  ///< the chance of a door between neighbouring rooms, in [0, 1]
  bool goal_only = false;          ///< true: the scenario holds only the goal (Scenario::goal_only)
  double robot_radius = 0.3;       ///< m, in (0, 1]: the path keeps robot_radius + 0.2 m of clearance
  double flight_height = 1.0;      ///< the path's height, m, >= robot_radius + 0.2
  double wall_thickness = 0.2;     ///< walls and slabs, m, in (0, 1]
  double path_spacing = 0.5;       ///< waypoint spacing, m, in (0, 0.5]
};

/// A door of a generated indoor floor.
struct IndoorDoor {
  Vec3 centre = Vec3::Zero();   ///< the opening's centre at the flight height, on the wall's mid-plane
  Vec3 normal = Vec3::UnitY();  ///< unit, across the wall (+x or +y)
  double width = 0.0;           ///< m
  int room_a = -1, room_b = -1; ///< the two spaces it joins: room indices, -1 for the corridor
};

/// What generate_indoor_layout knows beside the scenario, for tests and plots.
struct IndoorLayout {
  Scenario scenario;               ///< as generate_indoor returns it
  GlobalPath path;                 ///< the given path, also when scenario.goal_only
  std::vector<IndoorDoor> doors;   ///< every door of the floor
  std::vector<int> path_doors;     ///< the doors the path passes, in order (indices into doors)
  bool loop = false;               ///< a loop mission
  int unmapped = 0;                ///< unmapped obstacles placed
  int repaired = 0;                ///< furniture or overhangs removed by the clearance repair
};

/// The indoor scenario (see IndoorOptions). Throws c3to::Error naming the option for a value out
/// of range.
Scenario generate_indoor(const IndoorOptions& options);
/// The same with the floor's doors and the mission's facts.
IndoorLayout generate_indoor_layout(const IndoorOptions& options);

/// Reads a scenario file. Throws c3to::Error naming the file, line, column and key. In c3to::sim
/// (a ground_truth_file is loaded as it is read); the rest of this header is c3to::core.
Scenario load_scenario(const std::string& path);
/// The same from text; `origin` names it in messages; a global_path_file resolves against
/// `base_directory` (default: the current directory).
Scenario parse_scenario(const std::string& yaml_text, const std::string& origin, const std::string& base_directory = "");

}  // namespace c3to
