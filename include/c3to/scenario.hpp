#pragma once
// Scenarios: one planning situation with its exact world, for `c3to plan`, tests and benchmarks.
//
//   name: s1_corridor_one_obstacle        # required
//   description: one line                 # optional
//   start: [x, y, z]                      # required, world frame, metres
//   global_path: [[x, y, z], ...]         # the waypoints inline, or
//   global_path_file: path.csv            #   a CSV file (x,y,z per line; a header line and
//                                         #   '#' comments are skipped), relative to this file
//   world:                                # required: primitives as in c3to/world.hpp
//     - {type: sphere, centre: [x, y, z], radius: r}
//
// The loader checks the structure (and reports file:line:column and key); it does not judge the
// geometry: a start inside an obstacle or a NaN waypoint is the planner's status to report.

#include "c3to/types.hpp"
#include "c3to/world.hpp"

#include <string>

namespace c3to {

struct Scenario {
  std::string name;
  std::string description;
  std::string source;      ///< the file it was read from, or the origin given to parse_scenario
  Vec3 start = Vec3::Zero();
  GlobalPath path;
  World world;             ///< the ground truth
};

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
