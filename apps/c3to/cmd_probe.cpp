// `c3to probe`: looks inside a field. Evaluates the field of a pipeline file (only its `field:`
// section and plugin_paths are read, so a file of a field alone will do) or of `--field PLUGIN
// --param key=value ...` at points from a CSV file, along a line or on a plane slice, and writes
// the distances, gradients and statuses as CSV; a slice also as a PNG heat map
// (scripts/plot_slice.py, matplotlib) with the zero level set and unknown space marked.

#include "commands.hpp"

#include "c3to/builtin.hpp"
#include "c3to/error.hpp"
#include "c3to/io.hpp"
#include "c3to/pipeline.hpp"
#include "c3to/plugin_registry.hpp"
#include "c3to/scenario.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

namespace c3to::app {
namespace {

struct ProbeOptions {
  std::string pipeline, field, scenario, points, slice, output = "probe.csv";
  std::vector<std::string> params;  ///< key=value for --field
  std::vector<double> line;  ///< x0 y0 z0 x1 y1 z1
  int n = 101;
  double step = 0.0;  ///< slice spacing; 0: the longer in-plane side / 200
  std::vector<double> min, max;  ///< slice extent, default framed on the scenario (default_extent)
  bool plot = true;
};

/// Coordinates beyond this (metres) are no place to probe: NaN, an overflow such as 1e400 (read
/// as infinity) or 1e300 would give rows of meaningless distances; c3to map draws the same line.
constexpr double kMaxCoordinate = 1e6;

CLI::Validator coordinate() { return number_in(-kMaxCoordinate, kMaxCoordinate, "m", true); }

/// "x,y,z" or "x y z" per line, '#' comments, an optional header line of names.
Points read_points_csv(const std::string& path) {
  std::istringstream in(io::read_file_bytes(path));
  std::vector<Vec3> points;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (const std::size_t hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    for (char& c : line)
      if (c == ',' || c == ';' || c == '\t' || c == '\r') c = ' ';
    std::istringstream fields(line);
    std::vector<std::string> words;
    for (std::string word; fields >> word;) words.push_back(word);
    if (words.empty()) continue;
    const std::string here = path + ":" + std::to_string(number);
    Vec3 p;
    bool numbers = words.size() == 3, header = false;
    for (std::size_t axis = 0; axis < words.size() && axis < 3; ++axis) {
      char* end = nullptr;
      p[axis] = std::strtod(words[axis].c_str(), &end);
      const bool number_word = end != words[axis].c_str() && *end == '\0';
      header = header || (axis == 0 && !number_word && number == 1);  // a header such as "x,y,z"
      numbers = numbers && number_word;
    }
    if (header) continue;
    if (!numbers) throw Error(here + ": expected three numbers x,y,z, got '" + line + "'");
    for (int axis = 0; axis < 3; ++axis) {
      if (!(std::abs(p[axis]) <= kMaxCoordinate)) {
        throw Error(here + ": " + char('x' + axis) + ": expected a number of m in [" + short_number(-kMaxCoordinate) +
                    ", " + short_number(kMaxCoordinate) + "], got '" + words[axis] + "'");
      }
    }
    points.push_back(p);
  }
  if (points.empty()) throw Error(path + ": no points (expected lines of x,y,z)");
  Points out(3, static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = points[i];
  return out;
}

Points line_points(const std::vector<double>& ends, int n) {
  const Vec3 a(ends[0], ends[1], ends[2]), b(ends[3], ends[4], ends[5]);
  Points out(3, n);
  for (int i = 0; i < n; ++i) out.col(i) = a + (b - a) * (n == 1 ? 0.0 : double(i) / (n - 1));
  return out;
}

struct Slice {
  int axis = 2;  ///< the fixed axis: 0 x, 1 y, 2 z
  double value = 0.0;
};

Slice parse_slice(const std::string& text) {
  Slice s;
  const std::size_t eq = text.find('=');
  const std::string name = eq == std::string::npos ? "" : text.substr(0, eq);
  if (name != "x" && name != "y" && name != "z") {
    throw Error("--slice '" + text + "': expected AXIS=VALUE with AXIS x, y or z, e.g. z=1.5");
  }
  s.axis = name[0] - 'x';
  char* end = nullptr;
  const std::string number = text.substr(eq + 1);
  s.value = std::strtod(number.c_str(), &end);
  if (number.empty() || *end != '\0' || !(std::abs(s.value) <= kMaxCoordinate)) {
    throw Error("--slice '" + text + "': expected a number of m in [" + short_number(-kMaxCoordinate) + ", " +
                short_number(kMaxCoordinate) + "] after '" + name + "='");
  }
  return s;
}

/// The slice's grid, row by row: the first in-plane axis fastest.
Points slice_points(const Slice& s, const Aabb& box, double step, int* columns, int* rows) {
  const int u = s.axis == 0 ? 1 : 0, v = s.axis == 2 ? 1 : 2;
  const Vec3 size = box.size();
  if (!(step > 0.0)) step = std::max(size[u], size[v]) / 200.0;
  if (!(step > 0.0) || !std::isfinite(step)) {
    throw Error("--slice: the extent is empty; give --min and --max (x,y,z) with min < max on the plane's axes");
  }
  constexpr double kMaxSamples = 4e6;
  const double nu = std::floor(size[u] / step) + 1, nv = std::floor(size[v] / step) + 1;
  if (nu * nv > kMaxSamples) {
    char text[256];
    std::snprintf(text, sizeof(text),
                  "--slice: %.0f x %.0f samples at %.4g m exceed %.0f; give a larger --step or a smaller --min/--max",
                  nu, nv, step, kMaxSamples);
    throw Error(text);
  }
  *columns = static_cast<int>(nu);
  *rows = static_cast<int>(nv);
  Points out(3, static_cast<Eigen::Index>(nu * nv));
  Eigen::Index k = 0;
  for (int j = 0; j < *rows; ++j) {
    for (int i = 0; i < *columns; ++i, ++k) {
      Vec3 p;
      p[s.axis] = s.value;
      p[u] = box.min[u] + i * step;
      p[v] = box.min[v] + j * step;
      out.col(k) = p;
    }
  }
  return out;
}

/// The field class `name`, or an error starting with `where` that names the known fields.
const ClassEntry& field_class(const PluginRegistry& registry, const std::string& name, const std::string& where) {
  const ClassEntry* entry = registry.find(name);
  if (entry == nullptr) throw Error(where + registry.unknown_class_message("field", name));
  if (std::string(entry->info.kind) != "field") throw Error(where + "'" + name + "' is a " + entry->info.kind + ", not a field");
  return *entry;
}

/// `--field NAME` with `--param key=value` (a list as [x,y,z]), checked against the class's
/// schema as a pipeline's params are.
PipelineConfig field_from_options(const std::string& name, const std::vector<std::string>& assignments,
                                  const PluginRegistry& registry) {
  const ClassEntry& entry = field_class(registry, name, "--field: ");
  Params params = params_from_assignments(entry.schema, name, assignments, Params::defaults(entry.schema, "--field " + name),
                                          "--param");
  PipelineConfig config;
  config.source = "--field " + name;
  config.field.plugin = name;
  config.field.where = "--field " + name;
  config.field.params = params;
  return config;
}

/// Metres around the scenario's start, goal and path in the default slice: room to see the
/// field a vehicle meets beside its path.
constexpr double kFrameMargin = 2.0;

/// The default slice extent: the scenario's start, goal and path grown by kFrameMargin (or the
/// robot radius if larger), joined with its obstacles grown by the robot radius (so that their
/// outer faces show; planes left out: clipped to +-50 m they would shrink the scene to a speck)
/// and its ground-truth file's box; without a scenario, the field's bounds.
Aabb default_extent(const Scenario* scenario, const DistanceField& field) {
  if (scenario == nullptr) return field.bounds();
  Aabb route;
  const auto add = [&](const Vec3& p) {
    if (p.allFinite()) route.extend(p);
  };
  add(scenario->start);
  if (scenario->goal_only) add(scenario->goal);  // otherwise the path ends there
  for (const Vec3& w : scenario->path.waypoints) add(w);
  Aabb box;
  const auto join = [&](const Aabb& b, double margin) {
    if (b.empty() || !b.min.allFinite() || !b.max.allFinite()) return;
    box.extend(b.min - Vec3::Constant(margin));
    box.extend(b.max + Vec3::Constant(margin));
  };
  join(route, std::max(kFrameMargin, scenario->robot_radius));
  for (const Primitive& p : scenario->world.primitives())
    if (p.type != Primitive::Type::kPlane) join(p.bounds(), scenario->robot_radius);
  if (scenario->file_truth) join(scenario->file_truth->bounds(), scenario->robot_radius);
  return box.empty() ? field.bounds() : box;
}

void write_csv(const std::string& path, const Points& points, const FieldSamples& s) {
  std::ofstream out(path);
  if (!out) throw Error("-o " + path + ": cannot open for writing");
  out << "x,y,z,distance,gx,gy,gz,status\n";
  char line[512];
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    std::snprintf(line, sizeof(line), "%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%s\n", points(0, i), points(1, i),
                  points(2, i), s.distance[i], s.gradient(0, i), s.gradient(1, i), s.gradient(2, i),
                  to_string(s.status[static_cast<std::size_t>(i)]));
    out << line;
  }
  if (!out) throw Error("-o " + path + ": writing failed");
}

int run_probe(const ProbeOptions& o, const GlobalOptions& global) {
  const int modes = !o.points.empty() + !o.line.empty() + !o.slice.empty();
  if (modes != 1) throw Error("probe: give exactly one of --points CSV, --line X0 Y0 Z0 X1 Y1 Z1, --slice AXIS=VALUE");
  if (o.pipeline.empty() == o.field.empty()) {
    throw Error("probe: give either --pipeline P.yaml (its field: section) or --field PLUGIN [--param key=value ...]");
  }
  if (!o.params.empty() && o.field.empty()) {
    throw Error("--param: only with --field; a pipeline file sets its field's params itself");
  }
  check_output_file("-o", o.output);
  // Found before probing: a c3to installed without its plot script says so before any work.
  const bool plot = !o.slice.empty() && o.plot;
  const std::filesystem::path plot_script = plot ? runtime_file("scripts/plot_slice.py") : std::filesystem::path();

  PluginRegistry registry;
  open_plugins(registry, global.plugin_paths);
  PipelineConfig config = o.pipeline.empty() ? field_from_options(o.field, o.params, registry)
                                             : load_field_section(o.pipeline, registry);
  std::optional<Scenario> scenario;
  if (!o.scenario.empty()) {
    scenario = load_scenario(o.scenario);
    config = for_scenario(config, *scenario);
  }
  std::shared_ptr<FieldSource> source;
  try {
    source = create_field(config, registry);
  } catch (const ScenarioRequired& e) {
    throw Error(std::string(e.what()) + ": pass --scenario S.yaml");
  }
  const FieldPtr field = source->snapshot();
  if (!field) throw Error(config.field.where + ": the field '" + config.field.plugin + "' has no snapshot yet");

  Points points;
  int columns = 0, rows = 0;
  Slice slice;
  if (!o.points.empty()) {
    points = read_points_csv(o.points);
  } else if (!o.line.empty()) {
    points = line_points(o.line, o.n);
  } else {
    slice = parse_slice(o.slice);
    Aabb box = default_extent(scenario ? &*scenario : nullptr, *field);
    if (!o.min.empty()) box.min = Vec3(o.min[0], o.min[1], o.min[2]);
    if (!o.max.empty()) box.max = Vec3(o.max[0], o.max[1], o.max[2]);
    points = slice_points(slice, box, o.step, &columns, &rows);
  }
  FieldSamples samples;
  field->evaluate(points, samples, true);
  write_csv(o.output, points, samples);

  std::size_t counts[3] = {0, 0, 0};
  for (const PointStatus s : samples.status) ++counts[static_cast<int>(s)];
  std::cout << field->describe() << "\n"
            << "probed " << points.cols() << " points (" << counts[0] << " observed, " << counts[1] << " unknown, "
            << counts[2] << " outside); distance " << samples.distance.minCoeff() << " .. "
            << samples.distance.maxCoeff() << " m\nwrote " << o.output << "\n";

  if (plot) {
    const std::filesystem::path png = std::filesystem::path(o.output).replace_extension(".png");
    // Plots need matplotlib, which Debian installs for /usr/bin/python3 only.
    if (!std::filesystem::exists("/usr/bin/python3")) {
      std::cerr << "warning: no heat map (/usr/bin/python3 missing)\n";
      return kOk;
    }
    const std::string title = field->describe() + ", " + o.slice;
    const std::string command = "/usr/bin/python3 '" + plot_script.string() + "' '" + o.output + "' '" + png.string() +
                                "' " + std::string(1, char('x' + slice.axis)) + " " + std::to_string(columns) + " " +
                                std::to_string(rows);
    if (std::system(command.c_str()) != 0) {
      std::cerr << "warning: the heat map failed (" << command << ")\n";
      return kJobFailed;
    }
    std::cout << "wrote " << png.string() << "\n";
  }
  return kOk;
}

}  // namespace

Command add_probe_command(CLI::App& app, const GlobalOptions& options) {
  auto* cmd = app.add_subcommand("probe", "Evaluate a field at points, along a line or on a slice; CSV (+ PNG)");
  auto o = std::make_shared<ProbeOptions>();
  cmd->add_option("--pipeline", o->pipeline,
                  "pipeline YAML whose field is probed (only its field: section and plugin_paths are read)");
  cmd->add_option("--field", o->field, "field plugin class to probe instead of a pipeline's, set with --param");
  cmd->add_option("--param", o->params,
                  "--field parameter key=value (repeatable), e.g. voxel_size=0.1 or bounds_min=[0,0,0]; a world_file "
                  "not given is the scenario's");
  cmd->add_option("--scenario", o->scenario,
                  "scenario YAML: its ground truth for a field that serves it (and ${scenario}), and it frames the default slice");
  cmd->add_option("--points", o->points, "CSV of points x,y,z (one a line; a header line is skipped)");
  cmd->add_option("--line", o->line, "a segment X0 Y0 Z0 X1 Y1 Z1 sampled at --n points")->expected(6)->check(coordinate());
  cmd->add_option("--n", o->n, "points along --line, ends included")->check(CLI::Range(1, 10000000))->capture_default_str();
  cmd->add_option("--slice", o->slice,
                  "a plane AXIS=VALUE, e.g. z=1.5, sampled over the scenario's start, path and obstacles with a 2 m "
                  "margin (without --scenario: the field's bounds)");
  cmd->add_option("--step", o->step, "slice spacing in metres (default: the longer side / 200)")->check(positive_number());
  cmd->add_option("--min", o->min, "slice extent's lower corner x y z (default: see --slice)")->expected(3)->check(coordinate());
  cmd->add_option("--max", o->max, "slice extent's upper corner x y z (default: see --slice)")->expected(3)->check(coordinate());
  cmd->add_option("-o,--output", o->output, "CSV to write (x,y,z,distance,gx,gy,gz,status); a slice's PNG beside it")
      ->capture_default_str();
  cmd->add_flag("!--no-plot", o->plot, "write no PNG for a slice");
  return [o, &options]() { return run_probe(*o, options); };
}

}  // namespace c3to::app
