// `c3to map`: builds a map from a point cloud or a mesh with any field plugin that has a map
// updater, and saves it in the plugin's own format (FieldSource::save).

#include "commands.hpp"

#include "c3to/error.hpp"
#include "c3to/io.hpp"
#include "c3to/plugin_registry.hpp"

#include <iostream>
#include <sstream>

namespace c3to::app {
namespace {

struct MapOptions {
  std::string input;
  std::string output;
  std::string field = "octomap_field";
  std::vector<double> sensor;          ///< x y z, repeatable in threes
  std::vector<std::string> params;     ///< key=value
  std::string teacher;                 ///< PLUGIN[:key=value,key=value...]; empty: none
  double mesh_spacing = 0.0;           ///< 0: the field's resolution parameter, else 0.05 m
};

bool is_mesh(const std::string& path) {
  const std::string ext = io::format_extension(path);
  return ext == ".obj" || ext == ".stl" || ext == ".dae" || ext == ".off" || ext == ".fbx" || ext == ".3ds";
}

/// Parses "key=value" against the class's schema: numbers, booleans, [x,y,z] lists or text.
void set_param(Params& params, const ParamSchema& schema, const std::string& assignment,
               const std::string& flag = "--param") {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos) throw Error(flag + " '" + assignment + "': expected key=value");
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  const ParamSpec* spec = schema.find(key);
  if (spec == nullptr) {
    const std::string hint = schema.closest(key);
    throw Error(flag + ": unknown parameter '" + key + "'" + (hint.empty() ? "" : "; did you mean '" + hint + "'?"));
  }
  ParamValue value;
  std::istringstream in(text);
  switch (spec->type) {
    case ParamType::kBool: value = text == "true" || text == "1"; break;
    case ParamType::kInt: { std::int64_t v = 0; in >> v; value = v; break; }
    case ParamType::kDouble: { double v = 0; in >> v; value = v; break; }
    case ParamType::kString: value = text; break;
    case ParamType::kVec3:
    case ParamType::kDoubleList: {
      std::vector<double> list;
      std::string item;
      std::istringstream items(text.front() == '[' ? text.substr(1, text.size() - 2) : text);
      while (std::getline(items, item, ',')) list.push_back(std::stod(item));
      value = list;
      break;
    }
  }
  if (!in && (spec->type == ParamType::kInt || spec->type == ParamType::kDouble)) {
    throw Error(flag + " " + key + ": '" + text + "' is not " + spec->expectation());
  }
  const std::string problem = spec->check(value);
  if (!problem.empty()) throw Error(flag + " " + key + ": expected " + problem);
  params.set(key, value);
}

/// `--teacher PLUGIN[:key=value,...]` (commas inside [...] belong to the value): the field the
/// mapped field learns from (FieldSource::set_teacher), fed the same clouds. Its bounds_min /
/// bounds_max default to the mapped field's.
std::shared_ptr<FieldSource> make_teacher(const PluginRegistry& registry, const std::string& spec,
                                          const Params& field_params) {
  const std::size_t colon = spec.find(':');
  const std::string name = spec.substr(0, colon);
  const ClassEntry* entry = registry.find(name);
  if (entry == nullptr || std::string(entry->info.kind) != "field") {
    throw Error("--teacher: " + registry.unknown_class_message("field", name));
  }
  Params params = Params::defaults(entry->schema, "c3to map --teacher " + name);
  for (const char* key : {"bounds_min", "bounds_max"}) {
    if (entry->schema.find(key) != nullptr && field_params.has(key)) {
      const Vec3 v = field_params.vec3(key);
      params.set(key, std::vector<double>{v.x(), v.y(), v.z()});
    }
  }
  std::vector<std::string> assignments;
  int depth = 0;
  std::string current;
  for (char c : colon == std::string::npos ? std::string() : spec.substr(colon + 1)) {
    depth += c == '[' ? 1 : c == ']' ? -1 : 0;
    if (c == ',' && depth == 0) {
      assignments.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) assignments.push_back(current);
  for (const std::string& a : assignments) set_param(params, entry->schema, a, "--teacher " + name);
  return registry.create<FieldSource>(name, params);
}

int run_map(const MapOptions& o, const GlobalOptions& global) {
  PluginRegistry registry;
  registry.index_search_path(global.plugin_paths);
  const ClassEntry* entry = registry.find(o.field);
  if (entry == nullptr || std::string(entry->info.kind) != "field") {
    throw Error(registry.unknown_class_message("field", o.field));
  }
  Params params = Params::defaults(entry->schema, "c3to map --param");
  for (const std::string& p : o.params) set_param(params, entry->schema, p);

  PointCloud cloud;
  Aabb extent;
  if (is_mesh(o.input)) {
    const io::TriangleMesh mesh = io::read_mesh(o.input);
    const double spacing = o.mesh_spacing > 0 ? o.mesh_spacing
                           : params.has("resolution") && entry->schema.find("resolution")->type == ParamType::kDouble
                               ? 0.5 * params.real("resolution")
                               : 0.05;
    cloud = io::sample_mesh_surface(mesh, spacing);
    std::cerr << o.input << ": " << mesh.triangles.size() << " triangles sampled into " << cloud.size()
              << " points at " << spacing << " m\n";
  } else {
    cloud = io::read_point_cloud(o.input);
  }
  for (const Vec3& p : cloud.points)
    if (p.allFinite()) extent.extend(p);
  if (extent.empty()) throw Error(o.input + ": no finite points to map");

  std::vector<Vec3> sensors;
  if (o.sensor.size() % 3 != 0) throw Error("--sensor takes x y z (three numbers per sensor position)");
  for (std::size_t i = 0; i < o.sensor.size(); i += 3) sensors.emplace_back(o.sensor[i], o.sensor[i + 1], o.sensor[i + 2]);
  if (sensors.empty()) sensors.push_back(extent.centre());

  std::shared_ptr<FieldSource> source = registry.create<FieldSource>(o.field, params);
  MapUpdater* updater = source->map_updater();
  if (updater == nullptr) throw Error("field '" + o.field + "' has no map updater: it cannot build a map from data");
  if (!o.teacher.empty()) source->set_teacher(make_teacher(registry, o.teacher, params));
  for (const Vec3& s : sensors) {
    Pose pose;
    pose.position = s;
    const IntegrationReport r = updater->integrate(cloud, pose);
    std::cerr << "integrated " << r.points_used << " points from [" << s.transpose() << "] in " << r.time_ms << " ms ("
              << r.points_rejected_non_finite << " non-finite, " << r.points_rejected_range << " beyond range)\n";
  }
  updater->wait_until_current();
  source->save(o.output);
  if (const FieldPtr snap = source->snapshot()) std::cout << snap->describe() << "\n";
  std::cout << "saved " << o.output << " (" << source->memory_bytes() / (1024.0 * 1024.0) << " MiB in memory)\n";
  return kOk;
}

}  // namespace

Command add_map_command(CLI::App& app, const GlobalOptions& options) {
  auto* cmd = app.add_subcommand("map", "Build a map from a point cloud or mesh with a field plugin and save it");
  auto o = std::make_shared<MapOptions>();
  cmd->add_option("input", o->input, "point cloud (.pcd .ply .xyz .txt .dat, optionally .bz2) or mesh (.obj .stl .dae .off)")
      ->required();
  cmd->add_option("-o,--output", o->output, "map file to write, in the plugin's format (octomap_field: .bt or .ot)")->required();
  cmd->add_option("--field", o->field, "field plugin class with a map updater")->capture_default_str();
  cmd->add_option("--sensor", o->sensor, "sensor position x y z for ray casting (repeat for several); default: the cloud's centre")
      ->expected(3, 3 * 64);
  cmd->add_option("--param", o->params, "field parameter key=value (repeatable), e.g. resolution=0.05 or bounds_min=[0,0,0]");
  cmd->add_option("--teacher", o->teacher,
                  "field the mapped field learns from, fed the same clouds: PLUGIN[:key=value,...], e.g. "
                  "voxel_esdf_field:voxel_size=0.05 (siren_field; bounds default to the field's)");
  cmd->add_option("--mesh-spacing", o->mesh_spacing, "surface sample spacing for a mesh input (default: half the resolution)");
  return [o, &options]() { return run_map(*o, options); };
}

}  // namespace c3to::app
