// Reading scenario files. In c3to_sim: a scenario's ground_truth_file is loaded as it is read
// (load_ground_truth: meshes through Assimp and Embree, OctoMaps), so reading needs the simulation.

#include "c3to/scenario.hpp"

#include "api/yaml_read.hpp"
#include "c3to/error.hpp"
#include "c3to/ground_truth.hpp"
#include "c3to/io.hpp"
#include "c3to/pipeline.hpp"

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace c3to {

namespace {

double read_positive(const YAML::Node& node, const std::string& file, const std::string& key, double min = 0.0,
                     bool inclusive = false) {
  const double v = yaml::read_double(node, file, key);
  if (!(inclusive ? v >= min : v > min)) {
    throw Error(yaml::where(file, node) + ": '" + key + "' must be " + (inclusive ? ">= " : "> ") +
                std::to_string(min) + ", got " + node.Scalar());
  }
  return v;
}

/// A whole number >= `min` (a seed, a count).
std::uint64_t read_whole(const YAML::Node& n, const std::string& file, const std::string& key, double min = 0.0) {
  const double v = yaml::read_double(n, file, key);
  if (!(v >= min) || v != std::floor(v) || v > 1e18) {
    throw Error(yaml::where(file, n) + ": '" + key + "' must be a whole number >= " + std::to_string(static_cast<long long>(min)) +
                ", got " + n.Scalar());
  }
  return static_cast<std::uint64_t>(v);
}

/// `[min, max]` of two numbers.
void read_pair(const YAML::Node& n, const std::string& file, const std::string& key, double& lo, double& hi) {
  if (!n.IsSequence() || n.size() != 2) throw Error(yaml::where(file, n) + ": '" + key + "' must be [min, max] in metres");
  lo = yaml::read_double(n[0], file, key + "[0]");
  hi = yaml::read_double(n[1], file, key + "[1]");
}

/// `generator: {type: indoor, ...}`: the IndoorOptions from YAML, robot_radius from the root.
Scenario read_indoor(const YAML::Node& root, const YAML::Node& g, const std::string& file) {
  yaml::reject_unknown_keys(g, {"type", "seed", "rooms", "room_size", "corridor_width", "door_width", "door_height",
                                "ceiling_height", "low_ceiling_height", "low_ceiling_probability", "overhang_probability",
                                "furniture_density", "pillar_fraction", "unmapped", "loop_probability",
                                "room_door_probability", "goal_only", "flight_height", "wall_thickness", "path_spacing"},
                            file, "generator");
  for (const char* key : {"start", "goal", "global_path", "global_path_file"}) {
    if (root[key]) {
      throw Error(yaml::where(file, root[key]) + ": '" + key + "': the indoor generator places the start and the goal and " +
                  "writes the global path (goal_only: true for a goal alone); remove '" + key + "'");
    }
  }
  IndoorOptions o;
  auto number = [&](const char* key, double& value) {
    if (const YAML::Node n = g[key]) value = yaml::read_double(n, file, std::string("generator.") + key);
  };
  auto count = [&](const char* key, int& value) {
    if (const YAML::Node n = g[key]) value = static_cast<int>(std::min<std::uint64_t>(read_whole(n, file, std::string("generator.") + key), 1000000));
  };
  if (const YAML::Node n = g["seed"]) o.seed = read_whole(n, file, "generator.seed");
  count("rooms", o.rooms);
  count("unmapped", o.unmapped);
  if (const YAML::Node n = g["room_size"]) read_pair(n, file, "generator.room_size", o.min_room_size, o.max_room_size);
  if (const YAML::Node n = g["door_width"]) read_pair(n, file, "generator.door_width", o.min_door_width, o.max_door_width);
  number("corridor_width", o.corridor_width);
  number("door_height", o.door_height);
  number("ceiling_height", o.ceiling_height);
  number("low_ceiling_height", o.low_ceiling_height);
  number("low_ceiling_probability", o.low_ceiling_probability);
  number("overhang_probability", o.overhang_probability);
  number("furniture_density", o.furniture_density);
  number("pillar_fraction", o.pillar_fraction);
  number("loop_probability", o.loop_probability);
  number("room_door_probability", o.room_door_probability);
  number("flight_height", o.flight_height);
  number("wall_thickness", o.wall_thickness);
  number("path_spacing", o.path_spacing);
  if (const YAML::Node n = g["goal_only"]) o.goal_only = yaml::read_bool(n, file, "generator.goal_only");
  if (const YAML::Node n = root["robot_radius"]) o.robot_radius = yaml::read_double(n, file, "robot_radius");
  try {
    return generate_indoor(o);
  } catch (const Error& e) {
    // The message names its key ("indoor: 'door_width' ..."): point at that key when it was given.
    const std::string what = e.what();
    const std::size_t open = what.find('\''), close = what.find('\'', open + 1);
    const std::string key = open == std::string::npos || close == std::string::npos ? "" : what.substr(open + 1, close - open - 1);
    const YAML::Node at = key == "robot_radius" ? root[key] : !key.empty() && g[key] ? g[key] : g;
    throw Error(yaml::where(file, at ? at : g) + ": generator: " + what);
  }
}

/// `generator: {type: forest | indoor, ...}`. Forest: the ForestOptions from YAML; start and
/// goal from the root.
Scenario read_generator(const YAML::Node& root, const YAML::Node& g, const std::string& file) {
  yaml::require_map(g, file, "generator");
  const std::string type = yaml::read_string(yaml::child(g, "type", file, "generator", true), file, "generator.type");
  if (type == "indoor") return read_indoor(root, g, file);
  if (type != "forest") {
    throw Error(yaml::where(file, g["type"]) + ": 'generator.type' must be 'forest' or 'indoor', got '" + type + "'");
  }
  yaml::reject_unknown_keys(g, {"type", "seed", "density", "pole_radius", "area", "height", "keep_clear", "path_spacing",
                                "min_gap", "floor"},
                            file, "generator");
  ForestOptions o;
  o.start = yaml::read_vec3(yaml::child(root, "start", file, "", true), file, "start");
  o.goal = yaml::read_vec3(yaml::child(root, "goal", file, "", true), file, "goal");
  if (const YAML::Node n = g["seed"]) o.seed = read_whole(n, file, "generator.seed");
  if (const YAML::Node n = g["density"]) o.density = read_positive(n, file, "generator.density");
  if (const YAML::Node n = g["height"]) o.height = read_positive(n, file, "generator.height");
  if (const YAML::Node n = g["keep_clear"]) o.keep_clear = read_positive(n, file, "generator.keep_clear", 0.0, true);
  if (const YAML::Node n = g["path_spacing"]) o.path_spacing = read_positive(n, file, "generator.path_spacing");
  if (const YAML::Node n = g["min_gap"]) o.min_gap = read_positive(n, file, "generator.min_gap", 0.0, true);
  if (const YAML::Node n = g["floor"]) o.floor = yaml::read_bool(n, file, "generator.floor");
  if (const YAML::Node n = g["pole_radius"]) {
    if (!n.IsSequence() || n.size() != 2) {
      throw Error(yaml::where(file, n) + ": 'generator.pole_radius' must be [min, max] in metres");
    }
    o.min_radius = read_positive(n[0], file, "generator.pole_radius[0]");
    o.max_radius = read_positive(n[1], file, "generator.pole_radius[1]");
  }
  if (const YAML::Node n = g["area"]) {
    if (!n.IsSequence() || n.size() != 2 || !n[0].IsSequence() || n[0].size() != 2 || !n[1].IsSequence() ||
        n[1].size() != 2) {
      throw Error(yaml::where(file, n) + ": 'generator.area' must be [[x0, y0], [x1, y1]] in metres");
    }
    o.area_min = Vec3(yaml::read_double(n[0][0], file, "generator.area"), yaml::read_double(n[0][1], file, "generator.area"), 0.0);
    o.area_max = Vec3(yaml::read_double(n[1][0], file, "generator.area"), yaml::read_double(n[1][1], file, "generator.area"), 0.0);
  }
  try {
    return generate_forest(o);
  } catch (const Error& e) {
    throw Error(yaml::where(file, g) + ": generator: " + e.what());
  }
}

/// A file named by a scenario: ${NAME} is the environment variable NAME (a data folder that is
/// not the same on every machine, e.g. ${C3TO_DATA}/maze.bt); a relative path resolves against
/// the scenario's folder.
std::string scenario_file_path(const YAML::Node& node, const std::string& file, const std::filesystem::path& base,
                               const std::string& key) {
  std::string text = yaml::read_string(node, file, key);
  for (std::size_t open = text.find("${"); open != std::string::npos; open = text.find("${", open)) {
    const std::size_t close = text.find('}', open);
    if (close == std::string::npos) {
      throw Error(yaml::where(file, node) + ": '" + key + "' has '${' without '}': " + text);
    }
    const std::string name = text.substr(open + 2, close - open - 2);
    const char* value = name.empty() ? nullptr : std::getenv(name.c_str());
    if (value == nullptr || *value == '\0') {
      throw Error(yaml::where(file, node) + ": '" + key + "' names the environment variable ${" + name +
                  "}, which is not set (set it to the folder that holds the file, e.g. " + name + "=/path/to/data)");
    }
    text.replace(open, close - open + 1, value);
    open += std::string(value).size();
  }
  const std::filesystem::path p(text);
  return (p.is_absolute() ? p : base / p).lexically_normal().string();
}

Scenario read_scenario(const YAML::Node& root, const std::string& file, const std::filesystem::path& base) {
  yaml::require_map(root, file, "");
  yaml::reject_unknown_keys(root, {"name", "description", "start", "start_velocity", "robot_radius", "goal",
                                   "global_path", "global_path_file", "world", "generator", "ground_truth_file"},
                            file, "");
  Scenario s;
  const YAML::Node generator = root["generator"];
  if (generator) {
    if (root["world"]) throw Error(yaml::where(file, root["world"]) + ": give either 'world' or 'generator', not both");
    s = read_generator(root, generator, file);
  } else if (root["goal"] && (root["global_path"] || root["global_path_file"])) {
    throw Error(yaml::where(file, root["goal"]) +
                ": give either 'goal' (the flight plans the global path) or a global path, not both");
  }
  s.source = file;
  s.name = yaml::read_string(yaml::child(root, "name", file, "", true), file, "name");
  if (const YAML::Node d = root["description"]) s.description = yaml::read_string(d, file, "description");
  // An indoor generator placed the start (and refused a `start` key).
  const bool indoor = generator && generator["type"] && generator["type"].IsScalar() && generator["type"].Scalar() == "indoor";
  if (!indoor) s.start = yaml::read_vec3(yaml::child(root, "start", file, "", true), file, "start");
  if (const YAML::Node v = root["start_velocity"]) s.start_velocity = yaml::read_vec3(v, file, "start_velocity");
  if (const YAML::Node r = root["robot_radius"]) {
    s.robot_radius = read_positive(r, file, "robot_radius");
    if (s.robot_radius > kMaxRobotRadius) {
      throw Error(yaml::where(file, r) + ": 'robot_radius' must be a length in metres in (0, " +
                  std::to_string(static_cast<int>(kMaxRobotRadius)) + "], got " + r.Scalar());
    }
  }

  const YAML::Node inline_path = root["global_path"];
  const YAML::Node path_file = root["global_path_file"];
  if (inline_path && path_file) {
    throw Error(yaml::where(file, path_file) + ": give either 'global_path' or 'global_path_file', not both");
  }
  if (inline_path) {
    if (!inline_path.IsSequence()) {
      throw Error(yaml::where(file, inline_path) + ": 'global_path' must be a list of [x, y, z] waypoints");
    }
    s.path.waypoints.clear();  // it replaces a generator's path, as a global_path_file does
    for (std::size_t i = 0; i < inline_path.size(); ++i) {
      s.path.waypoints.push_back(yaml::read_vec3(inline_path[i], file, "global_path[" + std::to_string(i) + "]"));
    }
  } else if (path_file) {
    s.path = io::read_global_path(scenario_file_path(path_file, file, base, "global_path_file"));
  } else if (!generator && root["goal"]) {
    s.goal_only = true;
  } else if (!generator) {
    throw Error(file + ": missing key 'global_path' (or 'global_path_file', or 'goal' for a flight that plans the "
                "global path): the scenario needs a global path");
  }
  if (const YAML::Node g = root["goal"]) {
    s.goal = yaml::read_vec3(g, file, "goal");
  } else if (!s.path.waypoints.empty()) {
    s.goal = s.path.waypoints.back();
  }

  if (const YAML::Node g = root["ground_truth_file"]) {
    const std::string path = scenario_file_path(g, file, base, "ground_truth_file");
    try {
      s.file_truth = load_ground_truth(path);
    } catch (const Error& e) {
      throw Error(yaml::where(file, g) + ": ground_truth_file: " + e.what());
    }
  }

  // The world list itself is read by the world reader (load_world_file / parse_world).
  if (!generator) yaml::child(root, "world", file, "", true);
  return s;
}

}  // namespace

Scenario load_scenario(const std::string& path) {
  const YAML::Node root = yaml::load_file(path);
  Scenario s = read_scenario(root, path, std::filesystem::absolute(path).parent_path());
  if (!root["generator"]) s.world = load_world_file(path);
  return s;
}

Scenario parse_scenario(const std::string& yaml_text, const std::string& origin, const std::string& base_directory) {
  const std::filesystem::path base = base_directory.empty() ? std::filesystem::current_path() : std::filesystem::path(base_directory);
  const YAML::Node root = yaml::load_text(yaml_text, origin);
  Scenario s = read_scenario(root, origin, base);
  if (!root["generator"]) s.world = parse_world(yaml_text, origin);
  return s;
}

}  // namespace c3to
