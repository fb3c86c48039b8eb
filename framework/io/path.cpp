// Global paths from CSV (x,y,z per line, optional header) and YAML ([x, y, z] lists).

#include "api/yaml_read.hpp"
#include "c3to/error.hpp"
#include "c3to/io.hpp"
#include "text_scan.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace c3to::io {
namespace {

void require_waypoints(const GlobalPath& path, const std::string& origin) {
  if (path.waypoints.empty()) throw Error(origin + ": the path has no waypoints");
}

std::string lower(std::string_view s) {
  std::string out(detail::trim(s));
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

}  // namespace

GlobalPath parse_path_csv(std::string_view text, const std::string& origin) {
  GlobalPath path;
  detail::LineReader lines(text);
  std::vector<std::string_view> t;
  std::string_view line;
  std::size_t columns = 3;
  std::size_t column_of[3] = {0, 1, 2};
  bool first = true;
  while (lines.next(line)) {
    line = detail::trim(line);
    if (line.empty() || line.front() == '#') continue;
    detail::split(line, true, t);
    const std::string where = detail::at_line(origin, lines.line_number());
    double probe = 0;
    if (first && !t.empty() && !detail::parse_double(t[0], probe)) {
      // A header: use the columns named x, y and z.
      first = false;
      columns = t.size();
      const char* names[3] = {"x", "y", "z"};
      for (int k = 0; k < 3; ++k) {
        const auto it = std::find_if(t.begin(), t.end(), [&](std::string_view s) { return lower(s) == names[k]; });
        if (it == t.end()) {
          throw Error(where + ": header line has no column named '" + names[k] + "' (expected x,y,z)");
        }
        column_of[k] = static_cast<std::size_t>(it - t.begin());
      }
      continue;
    }
    first = false;
    if (t.size() != columns) {
      throw Error(where + ": expected " + std::to_string(columns) + " comma-separated values" +
                  (columns == 3 ? " (x,y,z)" : " as in the header") + ", found " + std::to_string(t.size()));
    }
    Vec3 p;
    for (int k = 0; k < 3; ++k) {
      const std::string_view token = t[column_of[k]];
      if (!detail::parse_double(token, p[k]) || !std::isfinite(p[k])) {
        throw Error(where + ": " + "xyz"[k] + std::string(" must be a finite number, found ") + detail::quoted(token));
      }
    }
    path.waypoints.push_back(p);
  }
  require_waypoints(path, origin);
  return path;
}

GlobalPath parse_path_yaml(const std::string& text, const std::string& origin) {
  GlobalPath path;
  try {
    YAML::Node root = yaml::load_text(text, origin);
    // Copy-construct, never assign: assigning yaml-cpp nodes rebinds the node they refer to.
    const YAML::Node list = root.IsMap() ? yaml::child(root, "waypoints", origin, "", true) : root;
    if (root.IsMap()) {
      for (const auto& entry : root) {
        if (!entry.first.IsScalar() || entry.first.Scalar() != "waypoints") {
          throw Error(yaml::where(origin, entry.first) + ": unknown key in a path file (expected 'waypoints')");
        }
      }
    }
    if (!list.IsSequence()) {
      throw Error(yaml::where(origin, list) + ": a path must be a list of [x, y, z] waypoints (or a map with 'waypoints:')");
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      path.waypoints.push_back(yaml::read_vec3(list[i], origin, "waypoints[" + std::to_string(i) + "]"));
    }
  } catch (const YAML::Exception& e) {
    // yaml-cpp's own exceptions (deep nesting, bad conversions) become the project's error.
    throw Error(origin + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML path: " + e.msg);
  }
  require_waypoints(path, origin);
  return path;
}

void write_path_csv(const std::string& file, const GlobalPath& path) {
  std::ofstream out(file);
  out << "x,y,z\n";
  char line[128];
  for (const Vec3& w : path.waypoints) {
    std::snprintf(line, sizeof line, "%.9f,%.9f,%.9f\n", w.x(), w.y(), w.z());
    out << line;
  }
  out.flush();
  if (!out) throw Error(file + ": cannot write the path");
}

GlobalPath read_global_path(const std::string& path) {
  const std::string ext = format_extension(path);
  if (ext == ".csv") return parse_path_csv(read_file_bytes(path), path);
  if (ext == ".yaml" || ext == ".yml") return parse_path_yaml(read_file_bytes(path), path);
  throw Error(path + ": unknown path extension '" + ext + "' (expected .csv, .yaml or .yml)");
}

}  // namespace c3to::io
