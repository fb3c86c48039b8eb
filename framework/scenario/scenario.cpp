#include "c3to/scenario.hpp"

#include "api/yaml_read.hpp"
#include "c3to/error.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace c3to {

namespace {

Scenario read_scenario(const YAML::Node& root, const std::string& file, const std::filesystem::path& base) {
  yaml::require_map(root, file, "");
  yaml::reject_unknown_keys(root, {"name", "description", "start", "global_path", "global_path_file", "world"}, file, "");
  Scenario s;
  s.source = file;
  s.name = yaml::read_string(yaml::child(root, "name", file, "", true), file, "name");
  if (const YAML::Node d = root["description"]) s.description = yaml::read_string(d, file, "description");
  s.start = yaml::read_vec3(yaml::child(root, "start", file, "", true), file, "start");

  const YAML::Node inline_path = root["global_path"];
  const YAML::Node path_file = root["global_path_file"];
  if (inline_path && path_file) {
    throw Error(yaml::where(file, path_file) + ": give either 'global_path' or 'global_path_file', not both");
  }
  if (inline_path) {
    if (!inline_path.IsSequence()) {
      throw Error(yaml::where(file, inline_path) + ": 'global_path' must be a list of [x, y, z] waypoints");
    }
    for (std::size_t i = 0; i < inline_path.size(); ++i) {
      s.path.waypoints.push_back(yaml::read_vec3(inline_path[i], file, "global_path[" + std::to_string(i) + "]"));
    }
  } else if (path_file) {
    const std::filesystem::path p = yaml::read_string(path_file, file, "global_path_file");
    s.path = load_path_csv((p.is_absolute() ? p : base / p).lexically_normal().string());
  } else {
    throw Error(file + ": missing key 'global_path' (or 'global_path_file'): the scenario needs a global path");
  }

  // The world list itself is read by the world reader (load_world_file / parse_world).
  yaml::child(root, "world", file, "", true);
  return s;
}

}  // namespace

Scenario load_scenario(const std::string& path) {
  Scenario s = read_scenario(yaml::load_file(path), path, std::filesystem::absolute(path).parent_path());
  s.world = load_world_file(path);
  return s;
}

Scenario parse_scenario(const std::string& yaml_text, const std::string& origin, const std::string& base_directory) {
  const std::filesystem::path base = base_directory.empty() ? std::filesystem::current_path() : std::filesystem::path(base_directory);
  Scenario s = read_scenario(yaml::load_text(yaml_text, origin), origin, base);
  s.world = parse_world(yaml_text, origin);
  return s;
}

GlobalPath load_path_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open the global path CSV file");
  GlobalPath result;
  std::string line;
  int number = 0;
  bool first_content = true;
  while (std::getline(in, line)) {
    ++number;
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    for (char& c : line) {
      if (c == ',' || c == ';' || c == '\t') c = ' ';
    }
    std::istringstream fields(line);
    Vec3 v;
    std::string extra;
    const bool numeric = static_cast<bool>(fields >> v.x() >> v.y() >> v.z());
    if (!numeric && first_content) {  // a header line such as "x,y,z"
      first_content = false;
      continue;
    }
    first_content = false;
    if (!numeric || (fields >> extra)) {
      throw Error(path + ":" + std::to_string(number) + ": expected three numbers 'x,y,z', got '" + line + "'");
    }
    result.waypoints.push_back(v);
  }
  return result;
}

}  // namespace c3to
