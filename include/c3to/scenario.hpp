#pragma once
// Scenarios: one planning situation with its exact world, for `c3to plan`, tests and benchmarks.
//
//   name: s1_corridor_one_obstacle        # required
//   description: one line                 # optional
//   start: [x, y, z]                      # required, world frame, metres
//   global_path: [[x, y, z], ...]         # the waypoints inline, or
//   global_path_file: path.csv            #   a CSV file (x,y,z per line; a header line and
//                                         #   '#' comments are skipped), relative to this file
//   world:                                # required: primitives as in c3to/world.hpp, the
//     - {type: sphere, centre: [x, y, z], radius: r}   # ground truth; `mapped: false` leaves
//                                         #   one out of the prior map (an unmapped obstacle)
//   ground_truth_file: building.obj       # optional: a mesh (any io::read_mesh format) or an
//                                         #   OctoMap .bt/.ot (occupied leaves as boxes), relative
//                                         #   to this file: a flight's ground truth (sensing and
//                                         #   clearance) instead of `world`, and its prior map
//   start_velocity: [vx, vy, vz]          # optional (default rest), m/s, for flights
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
// The loader checks the structure (and reports file:line:column and key); it does not judge the
// geometry: a start inside an obstacle or a NaN waypoint is the planner's status to report.

#include "c3to/ground_truth.hpp"
#include "c3to/types.hpp"
#include "c3to/world.hpp"

#include <cstdint>
#include <string>

namespace c3to {

struct Scenario {
  std::string name;
  std::string description;
  std::string source;      ///< the file it was read from, or the origin given to parse_scenario
  Vec3 start = Vec3::Zero();
  Vec3 start_velocity = Vec3::Zero();  ///< m/s, the vehicle's velocity at the start of a flight
  double robot_radius = 0.3;           ///< metres, > 0
  GlobalPath path;         ///< empty when goal_only
  /// Only a goal was given (no global path): a flight plans the path (FlightOptions, the
  /// pipeline's global_planner). `goal` is the scenario's goal whenever one was given.
  bool goal_only = false;
  Vec3 goal = Vec3::Zero();
  World world;             ///< the ground truth (World::prior_map() is what the prior map knows)
  /// From `ground_truth_file`: when set, a flight's ground truth instead of `world` (null: none).
  GroundTruthPtr ground_truth;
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
};

/// The forest scenario: floor + poles, the straight path start -> goal. Throws c3to::Error
/// naming the option for a value out of range.
Scenario generate_forest(const ForestOptions& options);

/// Reads a scenario file. Throws c3to::Error naming the file, line, column and key.
Scenario load_scenario(const std::string& path);
/// The same from text; `origin` names it in messages; a global_path_file resolves against
/// `base_directory` (default: the current directory).
Scenario parse_scenario(const std::string& yaml_text, const std::string& origin, const std::string& base_directory = "");
/// Reads a CSV global path: one waypoint "x,y,z" per line; blank lines, '#' comments and a
/// first line that is not numeric (a header) are skipped. Throws c3to::Error naming file and
/// line for anything else.
GlobalPath load_path_csv(const std::string& path);

}  // namespace c3to
