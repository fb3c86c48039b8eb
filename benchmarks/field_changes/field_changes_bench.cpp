// field_changes_bench: a mapping field fed LiDAR scans along a path, and a copy of it kept up to
// date the way c3to_planner_node (~field: changes) does: every --scans-per-update scans the
// changes since the previous update are exported and applied to the copy. Prints the median and
// 95th percentile of the apply time and the bytes per update, the full export's, and what the
// old transport cost: writing the whole map file (FieldSource::save) and creating a field from
// it, as ~field: snapshots does on every update.
//
//   field_changes_bench --pipeline examples/pipelines/flight_voxel.yaml
//       --scenario examples/scenarios/s1_corridor_one_obstacle.yaml   (one command line)
//   field_changes_bench --pipeline P.yaml --truth map.bt --prior map.bt --from 0,0,1 --to 20,0,1

#include "c3to/bench.hpp"
#include "c3to/builtin.hpp"
#include "c3to/error.hpp"
#include "c3to/flight.hpp"
#include "c3to/ground_truth.hpp"
#include "c3to/pipeline.hpp"
#include "c3to/plugin_registry.hpp"
#include "c3to/scenario.hpp"
#include "c3to/sensor_sim.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace {

using namespace c3to;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

double percentile(std::vector<double> xs, double q) {
  if (xs.empty()) return 0.0;
  std::sort(xs.begin(), xs.end());
  return xs[std::min(xs.size() - 1, static_cast<std::size_t>(q * double(xs.size() - 1) + 0.5))];
}

Vec3 parse_point(const std::string& text) {
  Vec3 p;
  char c1 = 0, c2 = 0;
  std::istringstream in(text);
  if (!(in >> p.x() >> c1 >> p.y() >> c2 >> p.z()) || c1 != ',' || c2 != ',') {
    throw Error("expected a point x,y,z, got '" + text + "'");
  }
  return p;
}

/// Poses every `step` metres along the polyline `path`.
std::vector<Vec3> poses_along(const std::vector<Vec3>& path, double step) {
  std::vector<Vec3> out{path.front()};
  double carried = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec3 a = path[i - 1], d = path[i] - a;
    const double length = d.norm();
    for (double s = step - carried; s <= length; s += step) out.push_back(a + d * (s / length));
    carried = std::fmod(carried + length, step);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The cost of a planner's copy of a mapping field: changes against whole map files"};
  std::string pipeline_file, scenario_file, truth_file, prior_file, from_text, to_text, json_file, label;
  double step = 0.25;
  int scans_per_update = 2;
  app.add_option("--pipeline", pipeline_file, "pipeline YAML (its field)")->required();
  app.add_option("--scenario", scenario_file, "scenario: its ground truth is scanned along its global path");
  app.add_option("--truth", truth_file, "a ground-truth file to scan instead (mesh, OctoMap, world YAML)");
  app.add_option("--prior", prior_file, "a map file both fields start from (the field's map_file)");
  app.add_option("--from", from_text, "with --truth: the path's start x,y,z");
  app.add_option("--to", to_text, "with --truth: the path's end x,y,z");
  app.add_option("--step", step, "metres between scans (a vehicle at 1 m/s and a 2 Hz LiDAR: 0.5)");
  app.add_option("--scans-per-update", scans_per_update, "scans between two updates of the copy");
  app.add_option("--json", json_file, "also write the figures, the inputs and the provenance to this file");
  app.add_option("--label", label, "the map's name in the JSON (default: the scenario or truth file)");
  CLI11_PARSE(app, argc, argv);
  std::string command = "field_changes_bench";
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
  try {
    PluginRegistry registry;
    open_plugins(registry);
    PipelineConfig config = load_pipeline(pipeline_file, registry);
    config.field_teacher.reset();
    if (!prior_file.empty()) config.field.params.set("map_file", prior_file);
    GroundTruthPtr truth;
    std::vector<Vec3> path;
    if (!scenario_file.empty()) {
      const Scenario scenario = load_scenario(scenario_file);
      truth = scenario.truth();
      path = scenario.path.waypoints;
    } else {
      if (truth_file.empty() || from_text.empty() || to_text.empty()) throw Error("give --scenario, or --truth, --from and --to");
      truth = load_ground_truth(truth_file);
      path = {parse_point(from_text), parse_point(to_text)};
    }
    if (path.size() < 2) throw Error("the path needs two points");
    auto mapping = create_field(config, registry);
    auto copy = create_field(config, registry);
    if (!mapping->map_updater()) throw Error(config.field.plugin + " takes no scans");
    mapping->map_updater()->set_publishing(false);  // as the mapping node: nobody queries it
    Lidar lidar(default_flight_lidar());
    const Vec3 window = config.local_window_size;

    std::vector<double> apply_ms, export_ms, bytes;
    std::uint64_t held = 0;
    auto update = [&](const Vec3& at) {
      const auto t0 = Clock::now();
      const FieldChanges changes = mapping->export_changes(held);
      export_ms.push_back(ms_since(t0));
      if (changes.bytes.empty()) return;
      copy->set_region_of_interest(Aabb::from_centre(at, window));  // as the planner does before each plan
      const auto t1 = Clock::now();
      held = copy->apply_changes(changes.bytes.data(), changes.bytes.size());
      if (changes.base != 0) {  // the first update is a full export
        apply_ms.push_back(ms_since(t1));
        bytes.push_back(double(changes.bytes.size()));
      }
    };
    const std::vector<Vec3> poses = poses_along(path, step);
    int scans = 0;
    for (const Vec3& p : poses) {
      Pose body;
      body.position = p;
      const SensorScan scan = lidar.capture_from_body(*truth, body);
      mapping->map_updater()->integrate_with_free_rays(scan.cloud, scan.free_ray_ends, scan.sensor);
      mapping->map_updater()->wait_until_current();
      if (++scans % scans_per_update == 0) update(p);
    }
    update(poses.back());

    // A late joiner: the full export; and the old transport: the whole file, written and loaded.
    auto late = create_field(config, registry);
    late->set_region_of_interest(Aabb::from_centre(poses.back(), window));
    auto t = Clock::now();
    const FieldChanges full = mapping->export_changes(0);
    const double full_export_ms = ms_since(t);
    t = Clock::now();
    late->apply_changes(full.bytes.data(), full.bytes.size());
    const double full_apply_ms = ms_since(t);
    const std::string extension = config.field.plugin == "octomap_field" ? ".bt" : config.field.plugin == "siren_field" ? ".pt" : ".c3vox";
    const std::string file = (std::filesystem::temp_directory_path() / ("field_changes_bench" + extension)).string();
    t = Clock::now();
    mapping->save(file);
    const double save_ms = ms_since(t);
    PipelineConfig from_file = config;
    from_file.field.params.set(config.field.plugin == "siren_field" ? "model" : "map_file", file);
    t = Clock::now();
    auto loaded = create_field(from_file, registry);
    loaded->set_region_of_interest(Aabb::from_centre(poses.back(), window));
    const FieldPtr loaded_snapshot = loaded->snapshot();
    const double load_ms = ms_since(t);
    const auto file_bytes = std::filesystem::file_size(file);
    std::filesystem::remove(file);

    std::printf("field %s, %zu scans every %.2f m, an update every %d scans: %zu updates\n", config.field.plugin.c_str(),
                poses.size(), step, scans_per_update, apply_ms.size());
    std::printf("changes: apply median %.1f ms, p95 %.1f ms, max %.1f ms; export median %.1f ms; bytes median %.0f, p95 %.0f, max %.0f\n",
                percentile(apply_ms, 0.5), percentile(apply_ms, 0.95), percentile(apply_ms, 1.0), percentile(export_ms, 0.5),
                percentile(bytes, 0.5), percentile(bytes, 0.95), percentile(bytes, 1.0));
    std::printf("full export: %zu bytes, export %.1f ms, apply %.1f ms\n", full.bytes.size(), full_export_ms, full_apply_ms);
    std::printf("whole file (the old transport): %ju bytes, save %.1f ms, load %.1f ms\n", static_cast<std::uintmax_t>(file_bytes),
                save_ms, load_ms);
    std::printf("%s\n", copy->snapshot() ? copy->snapshot()->describe().c_str() : "(no snapshot)");
    if (!json_file.empty()) {
      const Provenance p = current_provenance(command);
      const nlohmann::json j = {
          {"format", "c3to-field-changes/1"},
          {"field", config.field.plugin},
          {"map", label.empty() ? std::filesystem::path(scenario_file.empty() ? truth_file : scenario_file).stem().string() : label},
          {"prior", !prior_file.empty()},
          {"scans", poses.size()},
          {"step_m", step},
          {"scans_per_update", scans_per_update},
          {"updates", apply_ms.size()},
          {"apply_ms", {{"median", percentile(apply_ms, 0.5)}, {"p95", percentile(apply_ms, 0.95)}, {"max", percentile(apply_ms, 1.0)}}},
          {"export_ms_median", percentile(export_ms, 0.5)},
          {"bytes_median", percentile(bytes, 0.5)},
          {"full_export", {{"bytes", full.bytes.size()}, {"export_ms", full_export_ms}, {"apply_ms", full_apply_ms}}},
          {"whole_file", {{"bytes", file_bytes}, {"save_ms", save_ms}, {"load_ms", load_ms}}},
          {"provenance",
           {{"git_revision", p.git_revision}, {"build_type", p.build_type}, {"compiler", p.compiler}, {"cxx_flags", p.cxx_flags},
            {"cpu_model", p.cpu_model}, {"cpu_isa", p.cpu_isa}, {"date_utc", p.date_utc}, {"command", p.command}}}};
      std::ofstream out(json_file);
      out << j.dump(1) << "\n";
      if (!out) throw Error(json_file + ": cannot write the figures");
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "field_changes_bench: %s\n", e.what());
    return 2;
  }
}
