// load_bench: the bench file reader (format at the top of c3to/bench.hpp).

#include "api/yaml_read.hpp"
#include "bench/bench_pipelines.hpp"
#include "bench/bench_read.hpp"
#include "bench/field_accuracy.hpp"
#include "c3to/bench.hpp"
#include "c3to/builtin.hpp"
#include "c3to/error.hpp"
#include "c3to/flight.hpp"
#include "c3to/world.hpp"

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

namespace c3to {

namespace {

namespace fs = std::filesystem;
using bench::read_text;
using bench::resolve;
using bench::value_text;

int read_int(const YAML::Node& node, const std::string& file, const std::string& key, int lo, int hi) {
  long long v = 0;
  if (!node.IsScalar() || !YAML::convert<long long>::decode(node, v) || v < lo || v > hi) {
    throw Error(yaml::where(file, node) + ": '" + key + "' must be an integer in [" + std::to_string(lo) + ", " +
                std::to_string(hi) + "]");
  }
  return static_cast<int>(v);
}

// map[key] into `value` when the key is given; it must be > 0 and finite.
void read_positive(const YAML::Node& map, const char* key, const std::string& file, const std::string& context,
                   double& value) {
  if (!map[key]) return;
  const std::string name = context + "." + key;
  value = yaml::read_double(map[key], file, name);
  if (!(value > 0.0 && std::isfinite(value))) throw Error(yaml::where(file, map[key]) + ": '" + name + "' must be > 0, got " + map[key].Scalar());
}

// The `flight:` block (fly mode): the keys c3to/flight.hpp lists, each read and checked against
// FlightOptions' table, then the checks between them (check_flight_options).
void read_flight(const YAML::Node& node, const std::string& file, FlightOptions& flight) {
  if (!node) return;
  yaml::require_map(node, file, "flight");
  const std::vector<std::string> keys = {"max_time_s", "replanning_period_s", "step_s", "lidar_rate_hz",
                                         "prior_survey_m", "nearer_goal_attempts", "detour_to_via_when_stuck",
                                         "global_replan_when_stuck", "replan_when_invalidated", "teacher_guard"};
  yaml::reject_unknown_keys(node, keys, file, "flight");
  ParamSchema schema;
  flight_option_table().declare(schema);
  Params params = Params::defaults(schema, yaml::where(file, node) + " (flight)");
  for (const std::string& key : keys) {
    if (node[key]) params.set(key, yaml::read_param(node[key], *schema.find(key), file, "flight"));
  }
  flight = flight_option_table().read(params);
  check_flight_options(flight, yaml::where(file, node) + ": flight");
}

/// Plan mode's mapping LiDAR; fly mode starts from the flight's own (FlightOptions::lidar).
LidarOptions plan_mode_lidar() {
  LidarOptions o;
  o.channels = 32;
  o.horizontal_samples = 720;
  o.vertical_fov_min_deg = -45.0;
  o.vertical_fov_max_deg = 30.0;
  o.max_range = 20.0;
  return o;
}

LidarOptions read_lidar(const YAML::Node& node, const std::string& file, const std::string& context, LidarOptions o) {
  if (!node) return o;
  yaml::require_map(node, file, context);
  yaml::reject_unknown_keys(node, {"channels", "horizontal_samples", "vertical_fov_min_deg", "vertical_fov_max_deg",
                                   "min_range", "max_range", "range_noise_stddev"},
                            file, context);
  if (node["channels"]) o.channels = read_int(node["channels"], file, context + ".channels", 1, 1024);
  if (node["horizontal_samples"]) o.horizontal_samples = read_int(node["horizontal_samples"], file, context + ".horizontal_samples", 1, 100000);
  if (node["vertical_fov_min_deg"]) o.vertical_fov_min_deg = yaml::read_double(node["vertical_fov_min_deg"], file, context + ".vertical_fov_min_deg");
  if (node["vertical_fov_max_deg"]) o.vertical_fov_max_deg = yaml::read_double(node["vertical_fov_max_deg"], file, context + ".vertical_fov_max_deg");
  if (node["min_range"]) o.min_range = yaml::read_double(node["min_range"], file, context + ".min_range");
  if (node["max_range"]) o.max_range = yaml::read_double(node["max_range"], file, context + ".max_range");
  if (node["range_noise_stddev"]) {
    o.range_noise_stddev = yaml::read_double(node["range_noise_stddev"], file, context + ".range_noise_stddev");
    if (!(o.range_noise_stddev >= 0.0 && o.range_noise_stddev <= kMaxRangeNoise)) {
      throw Error(yaml::where(file, node["range_noise_stddev"]) + ": '" + context + ".range_noise_stddev' must be in [0, " +
                  std::to_string(static_cast<int>(kMaxRangeNoise)) + "] m, got " + node["range_noise_stddev"].Scalar());
    }
  }
  try {
    Lidar check(o);  // the sensor's own range checks, reported at the bench file's entry
  } catch (const Error& e) {
    throw Error(yaml::where(file, node) + ": '" + context + "': " + e.what());
  }
  return o;
}

// A generated scenario (`generator:`) with its seed replaced.
BenchScenario generated_scenario(const YAML::Node& root, std::uint64_t seed, const std::string& file,
                                 const std::string& label) {
  YAML::Node copy = YAML::Clone(root);
  copy["generator"]["seed"] = seed;
  YAML::Emitter out;
  out << copy;
  BenchScenario s;
  s.scenario = parse_scenario(out.c_str(), file + " (generator seed " + std::to_string(seed) + ")",
                              fs::path(file).parent_path().string());
  s.label = label + " seed=" + std::to_string(seed);
  s.family = label;
  s.file = file;
  return s;
}

// `scans: {path_spacing: s, path_length: L}`: the global path's waypoints within L metres of
// path from its first, the first and then each one at least s metres of path after the last taken
// (as the prior survey picks them, except that the survey also takes the path's last waypoint),
// so that a generated scenario is scanned along its own path.
std::vector<Vec3> scans_along_path(const YAML::Node& node, const std::string& file, const std::string& context,
                                   const BenchScenario& s) {
  yaml::reject_unknown_keys(node, {"path_spacing", "path_length"}, file, context);
  double spacing = 0.0, length = 0.0;
  for (const auto& [key, value] : {std::pair<const char*, double*>{"path_spacing", &spacing}, {"path_length", &length}}) {
    const YAML::Node v = yaml::child(node, key, file, context, true);
    *value = yaml::read_double(v, file, context + "." + key);
    if (!(*value > 0.0)) throw Error(yaml::where(file, v) + ": '" + context + "." + key + "' must be > 0 (metres)");
  }
  const std::vector<Vec3>& path = s.scenario.path.waypoints;
  if (path.empty()) {
    throw Error(yaml::where(file, node) + ": '" + context + "' scans along the global path, and scenario '" + s.label +
                "' has none (goal only)");
  }
  std::vector<Vec3> scans = {path.front()};
  double along = 0.0, since = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double step = (path[i] - path[i - 1]).norm();
    along += step;
    since += step;
    if (along > length) break;
    if (since < spacing) continue;
    scans.push_back(path[i]);
    since = 0.0;
  }
  return scans;
}

void read_scenarios(const YAML::Node& list, const std::string& file, const fs::path& dir, BenchSpec& spec) {
  if (!list.IsSequence() || list.size() == 0) {
    throw Error(yaml::where(file, list) + ": 'scenarios' must be a non-empty list of scenario entries");
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node entry = list[i];
    const std::string context = "scenarios[" + std::to_string(i) + "]";
    yaml::require_map(entry, file, context);
    yaml::reject_unknown_keys(entry, {"file", "label", "scans", "lidar", "seeds"}, file, context);
    const YAML::Node file_node = yaml::child(entry, "file", file, context, true);
    const std::string scenario_file = resolve(dir, yaml::read_string(file_node, file, context + ".file"));
    std::vector<BenchScenario> family;
    try {
      if (const YAML::Node seeds = entry["seeds"]) {
        const YAML::Node root = yaml::load_file(scenario_file);
        if (!root.IsMap() || !root["generator"]) {
          throw Error(yaml::where(file, seeds) + ": '" + context + ".seeds' needs a generated scenario (a 'generator:' entry), and " +
                      scenario_file + " has none");
        }
        if (!seeds.IsSequence() || seeds.size() == 0) throw Error(yaml::where(file, seeds) + ": '" + context + ".seeds' must be a non-empty list of integers >= 0");
        const std::string label = entry["label"] ? yaml::read_string(entry["label"], file, context + ".label")
                                                 : root["name"] ? root["name"].Scalar() : fs::path(scenario_file).stem().string();
        for (std::size_t k = 0; k < seeds.size(); ++k) {
          unsigned long long seed = 0;
          if (!seeds[k].IsScalar() || !YAML::convert<unsigned long long>::decode(seeds[k], seed)) {
            throw Error(yaml::where(file, seeds[k]) + ": '" + context + ".seeds[" + std::to_string(k) + "]' must be an integer >= 0");
          }
          family.push_back(generated_scenario(root, seed, scenario_file, label));
        }
      } else {
        BenchScenario s;
        s.file = scenario_file;
        s.scenario = load_scenario(s.file);
        s.label = entry["label"] ? yaml::read_string(entry["label"], file, context + ".label") : s.scenario.name;
        s.family = s.label;
        family.push_back(std::move(s));
      }
    } catch (const Error& e) {
      const std::string what = e.what();
      if (what.rfind(file, 0) == 0) throw;
      throw Error(yaml::where(file, file_node) + ": " + context + ": " + what);
    }
    for (BenchScenario& s : family) {
      if (const YAML::Node scans = entry["scans"]; scans && scans.IsMap()) {
        s.scans = scans_along_path(scans, file, context + ".scans", s);
      } else if (scans) {
        if (!scans.IsSequence()) {
          throw Error(yaml::where(file, scans) + ": '" + context +
                      ".scans' must be a list of positions [x, y, z] or {path_spacing: m, path_length: m}");
        }
        for (std::size_t k = 0; k < scans.size(); ++k) {
          s.scans.push_back(yaml::read_vec3(scans[k], file, context + ".scans[" + std::to_string(k) + "]"));
        }
      } else {
        s.scans.push_back(s.scenario.start);
      }
      s.lidar = read_lidar(entry["lidar"], file, context + ".lidar",
                           spec.mode == "fly" ? default_flight_lidar() : plan_mode_lidar());
      s.lidar_given = static_cast<bool>(entry["lidar"]);
      for (const BenchScenario& other : spec.scenarios) {
        if (other.label == s.label) throw Error(yaml::where(file, entry) + ": scenario label '" + s.label + "' is used twice");
      }
      spec.scenarios.push_back(std::move(s));
    }
  }
}

std::vector<double> read_numbers(const YAML::Node& node, const std::string& file, const std::string& context,
                                 std::size_t count) {
  if (!node.IsSequence() || node.size() != count) {
    throw Error(yaml::where(file, node) + ": '" + context + "' must be a list of " + std::to_string(count) + " numbers");
  }
  std::vector<double> v;
  for (std::size_t i = 0; i < count; ++i) v.push_back(yaml::read_double(node[i], file, context + "[" + std::to_string(i) + "]"));
  return v;
}

void read_accuracy(const YAML::Node& node, const std::string& file, BenchSpec& spec) {
  if (!node) return;
  if (spec.mode != "accuracy") {
    throw Error(yaml::where(file, node) + ": 'accuracy' configures mode: accuracy, and this bench's mode is '" +
                spec.mode + "'");
  }
  yaml::require_map(node, file, "accuracy");
  yaml::reject_unknown_keys(node, {"resolution", "range", "box_min", "box_max", "window"}, file, "accuracy");
  read_positive(node, "resolution", file, "accuracy", spec.accuracy_resolution);
  read_positive(node, "range", file, "accuracy", spec.accuracy_range);
  if (const YAML::Node window = node["window"]) {
    if (node["box_min"] || node["box_max"]) {
      throw Error(yaml::where(file, window) + ": 'accuracy' takes a 'window' round the start or a box ('box_min', 'box_max'), not both");
    }
    spec.accuracy_window = yaml::read_vec3(window, file, "accuracy.window");
    if (!(spec.accuracy_window.array() > 0.0).all()) {
      throw Error(yaml::where(file, window) + ": 'accuracy.window' must be positive on every axis (metres)");
    }
    return;
  }
  if (!node["box_min"] != !node["box_max"]) {
    throw Error(yaml::where(file, node) + ": 'accuracy' needs both 'box_min' and 'box_max', or neither (the ground truth's bounds)");
  }
  if (!node["box_min"]) return;
  spec.accuracy_box.min = yaml::read_vec3(node["box_min"], file, "accuracy.box_min");
  spec.accuracy_box.max = yaml::read_vec3(node["box_max"], file, "accuracy.box_max");
  if (!(spec.accuracy_box.min.array() < spec.accuracy_box.max.array()).all()) {
    throw Error(yaml::where(file, node["box_max"]) + ": 'accuracy.box_max' must exceed 'accuracy.box_min' on every axis");
  }
}

// A grid too large to measure in reasonable time is an error now rather than hours later, and
// one without a box an error now rather than a row without points.
void check_accuracy_grids(const YAML::Node& where, const std::string& file, const BenchSpec& spec) {
  for (const BenchScenario& scenario : spec.scenarios) {
    const Aabb box = bench::evaluation_box(spec, scenario.scenario);
    if (box.empty()) {
      throw Error(yaml::where(file, where) + ": scenario '" + scenario.label +
                  "': its ground truth is empty (no bounds to measure in); give 'accuracy.box_min' and 'accuracy.box_max'");
    }
    const bench::EvaluationGrid grid = bench::evaluation_grid(box, spec.accuracy_resolution);
    const double points = static_cast<double>(grid.nx) * static_cast<double>(grid.ny) * static_cast<double>(grid.nz);
    if (points <= bench::kMaxAccuracyGridPoints) continue;
    std::ostringstream message;
    message << yaml::where(file, where) << ": scenario '" << scenario.label << "': the accuracy grid of the box ["
            << box.min.transpose() << "] .. [" << box.max.transpose() << "] at " << spec.accuracy_resolution << " m has "
            << points << " points, more than " << bench::kMaxAccuracyGridPoints
            << "; give 'accuracy.box_min' and 'accuracy.box_max' or a coarser 'accuracy.resolution'";
    throw Error(message.str());
  }
}

void read_paper(const YAML::Node& node, const std::string& file, BenchSpec& spec) {
  if (!node) return;
  yaml::require_map(node, file, "paper");
  yaml::reject_unknown_keys(node, {"source", "hardware", "rows"}, file, "paper");
  spec.paper.source = yaml::read_string(yaml::child(node, "source", file, "paper", true), file, "paper.source");
  spec.paper.hardware = yaml::read_string(yaml::child(node, "hardware", file, "paper", true), file, "paper.hardware");
  const YAML::Node rows = yaml::child(node, "rows", file, "paper", true);
  if (!rows.IsSequence()) throw Error(yaml::where(file, rows) + ": 'paper.rows' must be a list");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string context = "paper.rows[" + std::to_string(i) + "]";
    const YAML::Node r = rows[i];
    yaml::require_map(r, file, context);
    yaml::reject_unknown_keys(r, {"match", "scenario", "loop_ms", "clearance_m", "length_m"}, file, context);
    PaperRow row;
    const YAML::Node match = yaml::child(r, "match", file, context, true);
    yaml::require_map(match, file, context + ".match");
    for (const auto& m : match) {
      const std::string key = m.first.as<std::string>();
      std::vector<std::string> known = spec.axis_names;
      known.push_back("label");
      if (std::find(known.begin(), known.end(), key) == known.end()) {
        std::string message = yaml::where(file, m.first) + ": unknown key '" + key + "' in '" + context + ".match' (known: label";
        for (const auto& a : spec.axis_names) message += ", " + a;
        const std::string suggestion = closest_name(key, known);
        throw Error(message + ")" + (suggestion.empty() ? "" : "; did you mean '" + suggestion + "'?"));
      }
      row.match[key] = value_text(m.second);
    }
    if (r["scenario"]) row.scenario = yaml::read_string(r["scenario"], file, context + ".scenario");
    row.loop_ms = read_numbers(yaml::child(r, "loop_ms", file, context, true), file, context + ".loop_ms", 3);
    row.clearance_m = read_numbers(yaml::child(r, "clearance_m", file, context, true), file, context + ".clearance_m", 2);
    row.length_m = yaml::read_double(yaml::child(r, "length_m", file, context, true), file, context + ".length_m");
    spec.paper.rows.push_back(row);
  }
}

}  // namespace

BenchSpec load_bench(const std::string& path, PluginRegistry& registry) {
  BenchSpec spec;
  register_builtin_classes(registry);
  spec.source = path;
  spec.text = read_text(path);
  const YAML::Node root = yaml::load_text(spec.text, path);
  // Relative to the working directory when the bench file is named so: the outputs then name the
  // pipelines and scenarios as the user would (examples/pipelines/ceres.yaml), not by machine path.
  const fs::path dir = fs::path(path).parent_path();
  yaml::require_map(root, path, "");
  yaml::reject_unknown_keys(root, {"name", "description", "mode", "repetitions", "warmup", "seeds", "samples",
                                   "nominal_speed", "start", "dynamic_limits", "flight", "accuracy", "pipelines",
                                   "scenarios", "paper"},
                            path, "");
  spec.name = yaml::read_string(yaml::child(root, "name", path, "", true), path, "name");
  if (root["description"]) spec.description = yaml::read_string(root["description"], path, "description");
  if (const YAML::Node mode = root["mode"]) {
    spec.mode = yaml::read_string(mode, path, "mode");
    std::vector<std::string> known;
    for (const auto& [name, factory] : bench_modes()) known.push_back(name);
    if (!bench_modes().count(spec.mode)) {
      const std::string suggestion = closest_name(spec.mode, known);
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw Error(yaml::where(path, mode) + ": unknown mode '" + spec.mode + "'" +
                  (suggestion.empty() ? "" : "; did you mean '" + suggestion + "'?") + " (known: " + list + ")");
    }
  }
  if (root["repetitions"]) spec.repetitions = read_int(root["repetitions"], path, "repetitions", 1, 1000000);
  if (root["warmup"]) spec.warmup = read_int(root["warmup"], path, "warmup", 0, 1000000);
  if (root["samples"]) spec.samples = read_int(root["samples"], path, "samples", 2, 1000000);
  if (const YAML::Node seeds = root["seeds"]) {
    if (!seeds.IsSequence() || seeds.size() == 0) throw Error(yaml::where(path, seeds) + ": 'seeds' must be a non-empty list of integers >= 0");
    spec.seeds.clear();
    std::set<std::uint64_t> seen;
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      unsigned long long v = 0;
      if (!seeds[i].IsScalar() || !YAML::convert<unsigned long long>::decode(seeds[i], v)) {
        throw Error(yaml::where(path, seeds[i]) + ": 'seeds[" + std::to_string(i) + "]' must be an integer >= 0");
      }
      if (!seen.insert(v).second) throw Error(yaml::where(path, seeds[i]) + ": seed " + std::to_string(v) + " is listed twice");
      spec.seeds.push_back(v);
    }
  }
  if (root["nominal_speed"]) {
    spec.nominal_speed = yaml::read_double(root["nominal_speed"], path, "nominal_speed");
    if (!(spec.nominal_speed > 0.0 && spec.nominal_speed <= kMaxSpeed)) {
      throw Error(yaml::where(path, root["nominal_speed"]) + ": 'nominal_speed' must be in (0, " +
                  std::to_string(static_cast<int>(kMaxSpeed)) + "] m/s, got " + root["nominal_speed"].Scalar());
    }
  }
  if (const YAML::Node start = root["start"]) {
    // A flight always plans from the vehicle's state; accuracy mode does not plan.
    if (spec.mode != "plan") {
      throw Error(yaml::where(path, start) + ": 'start' configures mode: plan, and this bench's mode is '" + spec.mode +
                  "'");
    }
    const std::string value = yaml::read_string(start, path, "start");
    if (value != "free" && value != "state") {
      throw Error(yaml::where(path, start) + ": start: expected free or state, got '" + value + "'");
    }
    spec.free_start = value == "free";
  }
  if (const YAML::Node limits = root["dynamic_limits"]) {
    yaml::require_map(limits, path, "dynamic_limits");
    yaml::reject_unknown_keys(limits, {"max_velocity", "max_acceleration"}, path, "dynamic_limits");
    if (limits["max_velocity"]) spec.max_velocity = yaml::read_double(limits["max_velocity"], path, "dynamic_limits.max_velocity");
    if (limits["max_acceleration"]) spec.max_acceleration = yaml::read_double(limits["max_acceleration"], path, "dynamic_limits.max_acceleration");
  }
  read_flight(root["flight"], path, spec.flight);
  bench::read_pipelines(yaml::child(root, "pipelines", path, "", true), path, dir, registry, spec);
  read_accuracy(root["accuracy"], path, spec);
  read_scenarios(yaml::child(root, "scenarios", path, "", true), path, dir, spec);
  if (spec.mode == "accuracy") check_accuracy_grids(root["accuracy"] ? root["accuracy"] : root["mode"], path, spec);
  read_paper(root["paper"], path, spec);
  return spec;
}

}  // namespace c3to
