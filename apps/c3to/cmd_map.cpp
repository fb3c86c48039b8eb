// `c3to map`: builds a map from a point cloud, a mesh or an OctoMap with any field plugin that
// has a map updater, and saves it in the plugin's own format (FieldSource::save).

#include "commands.hpp"

#include "c3to/error.hpp"
#include "c3to/file_inspector.hpp"
#include "c3to/io.hpp"
#include "c3to/builtin.hpp"
#include "c3to/plugin_registry.hpp"

#include "octree_io/octree_file.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>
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
  double min_range = 0.0;              ///< metres from the sensor; closer returns are dropped
  double max_range = 0.0;              ///< metres from the sensor; 0: no limit
};

std::string number_text(double value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

/// Coordinates beyond this (metres) are no measurement (e.g. 1e300 from a broken driver).
constexpr double kAbsurdCoordinate = 1e6;

/// What the input check dropped before any field saw the cloud, so that every field is fed and
/// counted the same way.
struct CloudCheck {
  std::size_t non_finite = 0, absurd = 0, at_origin = 0, too_close = 0, too_far = 0;
};

/// Drops non-finite points, coordinates beyond kAbsurdCoordinate, returns closer than min_range or
/// farther than max_range (when > 0) from `sensor` and, in a sensor's cloud (`scan`), returns at
/// exactly (0, 0, 0): many LiDAR drivers write a missing return so. Points sampled from a mesh
/// or an OctoMap are geometry, where (0, 0, 0) is a point like any other.
PointCloud check_cloud(const PointCloud& in, const Vec3& sensor, double min_range, double max_range, bool scan,
                       CloudCheck& c) {
  PointCloud out;
  out.points.reserve(in.size());
  const bool with_intensity = in.intensities.size() == in.size() && !in.intensities.empty();
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Vec3& p = in.points[i];
    if (!p.allFinite()) {
      ++c.non_finite;
    } else if (p.cwiseAbs().maxCoeff() > kAbsurdCoordinate) {
      ++c.absurd;
    } else if (scan && p == Vec3::Zero()) {
      ++c.at_origin;
    } else if ((p - sensor).norm() < min_range) {
      ++c.too_close;
    } else if (max_range > 0.0 && (p - sensor).norm() > max_range) {
      ++c.too_far;
    } else {
      out.points.push_back(p);
      if (with_intensity) out.intensities.push_back(in.intensities[i]);
    }
  }
  return out;
}

/// The field's own plugin's file inspector (which reads its maps back), or null when the plugin
/// offers none.
std::unique_ptr<FileInspector> map_inspector(const PluginRegistry& registry, const ClassEntry& field) {
  for (const std::string& name : registry.names_of_kind(InterfaceKind<FileInspector>::value)) {
    const ClassEntry* entry = registry.find(name);
    if (entry == nullptr || entry->plugin_name != field.plugin_name) continue;
    return registry.create<FileInspector>(name, Params{});
  }
  return nullptr;
}

bool is_mesh(const std::string& path) {
  const std::string ext = io::format_extension(path);
  return ext == ".obj" || ext == ".stl" || ext == ".dae" || ext == ".off" || ext == ".fbx" || ext == ".3ds";
}

bool is_octomap(const std::string& path) {
  const std::string ext = io::format_extension(path);
  return ext == ".bt" || ext == ".ot";
}

/// More points than this from an OctoMap (its pruned leaves expanded) is refused rather than
/// swapping: 24 bytes each, 1.2 GB.
constexpr std::size_t kMaxOctomapPoints = 50'000'000;

/// The centres of an OctoMap's occupied voxels at its resolution (a pruned leaf gives every
/// voxel it covers), read with the same checks as the field's own reader. Free space is not
/// carried over: rays cast to these points clear it again, as for a scan.
PointCloud octomap_points(const std::string& path, double& resolution) {
  const std::unique_ptr<octomap::OcTree> tree = octree_io::load_octree(path);
  resolution = tree->getResolution();
  PointCloud cloud;
  for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it) {
    if (!tree->isNodeOccupied(*it)) continue;
    const std::size_t n = std::size_t(1) << (tree->getTreeDepth() - it.getDepth());
    if (cloud.size() + n * n * n > kMaxOctomapPoints) {
      throw Error(path + ": its occupied voxels give more than " + std::to_string(kMaxOctomapPoints) +
                  " points; map a part of it, or a coarser copy");
    }
    const octomap::point3d c = it.getCoordinate();
    const Vec3 first = Vec3(c.x(), c.y(), c.z()) - Vec3::Constant(0.5 * it.getSize() - 0.5 * resolution);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        for (std::size_t k = 0; k < n; ++k) cloud.points.push_back(first + resolution * Vec3(double(i), double(j), double(k)));
  }
  if (cloud.points.empty()) throw Error(path + ": the OctoMap has no occupied voxel to map");
  return cloud;
}

/// --max-range is also the field's own `max_range` (when it has one and --param does not set
/// it), so that a field's default range (voxel_esdf_field's 10 m) does not drop what the user
/// asked to keep.
void apply_max_range(Params& params, const ParamSchema& schema, double max_range, const std::string& who) {
  const ParamSpec* spec = schema.find("max_range");
  if (max_range <= 0.0 || spec == nullptr || spec->type != ParamType::kDouble) return;
  const std::string problem = spec->check(ParamValue(max_range));
  if (!problem.empty()) {
    throw Error("--max-range " + number_text(max_range) + ": it also sets " + who + "'s max_range, expected " + problem);
  }
  params.set("max_range", max_range);
}


/// `--teacher PLUGIN[:key=value,...]` (commas inside [...] belong to the value): the field the
/// mapped field learns from (FieldSource::set_teacher), fed the same clouds. Its bounds_min /
/// bounds_max default to the mapped field's.
std::shared_ptr<FieldSource> make_teacher(const PluginRegistry& registry, const std::string& spec,
                                          const Params& field_params, double max_range) {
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
  if (!param_given(assignments, "max_range")) apply_max_range(params, entry->schema, max_range, "--teacher " + name);
  params = params_from_assignments(entry->schema, name, assignments, params, "--teacher " + name);
  return registry.create<FieldSource>(name, params);
}

/// The output's extension must be one the field's own reader takes, and the ranges consistent:
/// a wrong name is refused before any work, not after integrating.
void check_output(const MapOptions& o, const FileInspector* inspector) {
  if (const std::vector<std::string> extensions = inspector ? inspector->extensions() : std::vector<std::string>{};
      !extensions.empty()) {
    const std::string ext = io::format_extension(o.output);
    if (std::find(extensions.begin(), extensions.end(), ext) == extensions.end()) {
      std::string list;
      for (const std::string& e : extensions) list += (list.empty() ? "" : ", ") + e;
      throw Error("-o " + o.output + ": " + o.field + " writes " + list + " files, not '" + ext + "'");
    }
  }
  check_output_file("-o", o.output);
  if (o.max_range > 0.0 && o.max_range <= o.min_range) {
    throw Error("--max-range " + number_text(o.max_range) + " must be greater than --min-range " + number_text(o.min_range));
  }
}

/// An OctoMap's occupied voxels as points, with a note when the field's resolution is finer.
PointCloud octomap_input(const MapOptions& o, const ClassEntry& entry, const Params& params) {
  double resolution = 0.0;
  PointCloud cloud = octomap_points(o.input, resolution);
  std::cerr << o.input << ": " << cloud.size() << " occupied voxels of " << resolution
            << " m taken as points (its free space is not carried over)\n";
  for (const char* key : {"resolution", "voxel_size"}) {
    const ParamSpec* spec = entry.schema.find(key);
    if (spec != nullptr && spec->type == ParamType::kDouble && params.real(key) < resolution * (1.0 - 1e-6)) {
      std::cerr << "note: the field's " << key << " " << params.real(key) << " m is finer than the map's voxels: a "
                << "surface comes out with gaps between their centres; --param " << key << "=" << resolution
                << " matches them\n";
    }
  }
  return cloud;
}

/// A mesh's surface sampled at --mesh-spacing (default: half the field's resolution, else 0.05 m).
PointCloud mesh_input(const MapOptions& o, const ClassEntry& entry, const Params& params) {
  const io::TriangleMesh mesh = io::read_mesh(o.input);
  const double spacing = o.mesh_spacing > 0 ? o.mesh_spacing
                         : params.has("resolution") && entry.schema.find("resolution")->type == ParamType::kDouble
                             ? 0.5 * params.real("resolution")
                             : 0.05;
  PointCloud cloud = io::sample_mesh_surface(mesh, spacing);
  std::cerr << o.input << ": " << mesh.triangles.size() << " triangles sampled into " << cloud.size()
            << " points at " << spacing << " m\n";
  return cloud;
}

/// The points to map, read from the input by its kind.
struct MapInput {
  PointCloud cloud;
  std::optional<Pose> viewpoint;  ///< a PCD's VIEWPOINT
  bool scan = false;              ///< a sensor's cloud (not a mesh's or an OctoMap's points)
};

MapInput read_input(const MapOptions& o, const ClassEntry& entry, const Params& params) {
  MapInput in;
  in.scan = !is_mesh(o.input) && !is_octomap(o.input);
  if (is_octomap(o.input)) {
    in.cloud = octomap_input(o, entry, params);
  } else if (is_mesh(o.input)) {
    in.cloud = mesh_input(o, entry, params);
  } else {
    in.cloud = io::read_point_cloud(o.input, &in.viewpoint);
  }
  return in;
}

/// Where rays are cast from: --sensor, else a PCD's VIEWPOINT, else the centre of the cloud's
/// measured points.
std::vector<Vec3> sensor_positions(const MapOptions& o, const MapInput& in) {
  Aabb extent;
  for (const Vec3& p : in.cloud.points)
    if (p.allFinite() && p.cwiseAbs().maxCoeff() <= kAbsurdCoordinate) extent.extend(p);
  if (extent.empty()) throw Error(o.input + ": no finite points to map");

  std::vector<Vec3> sensors;
  if (o.sensor.size() % 3 != 0) throw Error("--sensor takes x y z (three numbers per sensor position)");
  for (std::size_t i = 0; i < o.sensor.size(); i += 3) sensors.emplace_back(o.sensor[i], o.sensor[i + 1], o.sensor[i + 2]);
  if (sensors.empty() && in.viewpoint) {
    sensors.push_back(in.viewpoint->position);
    std::cerr << o.input << ": rays cast from the PCD VIEWPOINT [" << in.viewpoint->position.transpose() << "]\n";
  } else if (sensors.empty()) {
    sensors.push_back(extent.centre());
    std::cerr << o.input << ": no --sensor and no PCD VIEWPOINT: rays cast from the cloud's centre ["
              << extent.centre().transpose() << "]\n";
  }
  return sensors;
}

/// One line per sensor position: what the input check and the field dropped.
void report_integration(const MapOptions& o, const Params& params, const Vec3& sensor, std::size_t points,
                        const CloudCheck& c, const IntegrationReport& r) {
  std::cerr << "integrated " << r.points_used << " of " << points << " points from [" << sensor.transpose()
            << "] in " << r.time_ms << " ms; dropped " << c.non_finite << " non-finite, " << c.absurd
            << " beyond +-1e6 m, " << c.at_origin << " at (0,0,0) (a LiDAR driver's no-return; clouds only), " << c.too_close << " closer than --min-range "
            << o.min_range << " m, " << c.too_far << " farther than --max-range"
            << (o.max_range > 0 ? " " + number_text(o.max_range) + " m" : " (none)") << "; the field dropped "
            << r.points_rejected_too_close << " closer than its minimum range, " << r.points_rejected_too_far
            << " beyond its maximum range, " << r.points_rejected_outside_bounds << " outside its bounds, "
            << r.points_rejected_non_finite << " non-finite and " << r.points_rejected_capacity
            << " over its memory cap\n";
  if (r.points_rejected_too_far > 0 && o.max_range <= 0.0 && !param_given(o.params, "max_range") &&
      params.has("max_range")) {
    std::cerr << "note: " << o.field << "'s own max_range is " << params.real("max_range")
              << " m; --max-range M (or --param max_range=M) keeps points up to M m\n";
  }
}

/// Integrates the checked cloud once from each sensor position; returns the points the field used.
std::size_t integrate(MapUpdater& updater, const MapOptions& o, const Params& params, const MapInput& in,
                      const std::vector<Vec3>& sensors) {
  std::size_t used = 0;
  for (const Vec3& s : sensors) {
    Pose pose;
    pose.position = s;
    CloudCheck c;
    const PointCloud checked = check_cloud(in.cloud, s, o.min_range, o.max_range, in.scan, c);
    const IntegrationReport r = updater.integrate(checked, pose);
    used += r.points_used;
    report_integration(o, params, s, in.cloud.size(), c, r);
  }
  updater.wait_until_current();
  return used;
}

/// Saves the map; what was written must read back with the plugin's own reader, as `c3to info`
/// and the field would read it: a file that does not is removed.
void save_map(FieldSource& source, const std::string& output, const FileInspector* inspector) {
  source.save(output);
  if (!inspector) return;
  try {
    inspector->inspect(output);
  } catch (const Error& e) {
    std::error_code ignored;
    std::filesystem::remove(output, ignored);
    throw Error(output + ": the saved map does not read back (" + e.what() + "); removed");
  }
}

int run_map(const MapOptions& o, const GlobalOptions& global) {
  PluginRegistry registry;
  open_plugins(registry, global.plugin_paths);
  const ClassEntry* entry = registry.find(o.field);
  if (entry == nullptr || std::string(entry->info.kind) != "field") {
    throw Error(registry.unknown_class_message("field", o.field));
  }
  Params params = Params::defaults(entry->schema, "c3to map --param");
  params = params_from_assignments(entry->schema, o.field, o.params, params, "--param");
  if (!param_given(o.params, "max_range")) apply_max_range(params, entry->schema, o.max_range, o.field);
  const std::unique_ptr<FileInspector> inspector = map_inspector(registry, *entry);
  check_output(o, inspector.get());

  const MapInput in = read_input(o, *entry, params);
  const std::vector<Vec3> sensors = sensor_positions(o, in);

  std::shared_ptr<FieldSource> source = registry.create<FieldSource>(o.field, params);
  MapUpdater* updater = source->map_updater();
  if (updater == nullptr) throw Error("field '" + o.field + "' has no map updater: it cannot build a map from data");
  if (!o.teacher.empty()) source->set_teacher(make_teacher(registry, o.teacher, params, o.max_range));
  updater->set_publishing(false);  // the map is saved, not queried: no distance transform for it
  const FieldPtr before = source->snapshot();
  const std::size_t used = integrate(*updater, o, params, in, sensors);
  // A map of no point would be saved as a file that its own reader calls corrupt (an empty
  // octree): said here instead, and nothing is written.
  if (used == 0) {
    throw Error(o.input + ": none of its " + std::to_string(in.cloud.size()) +
                " points was integrated (see the counts above): no map to save to " + o.output);
  }
  save_map(*source, o.output, inspector.get());
  // A field that publishes anyway (the SIREN's training rounds) describes what it saved.
  if (const FieldPtr after = source->snapshot(); after && (!before || after->revision() != before->revision())) {
    std::cout << after->describe() << "\n";
  }
  std::cout << "saved " << o.output << " (" << source->memory_bytes() / (1024.0 * 1024.0)
            << " MiB in memory; `c3to info " << o.output << "` describes it)\n";
  return kOk;
}

}  // namespace

Command add_map_command(CLI::App& app, const GlobalOptions& options) {
  auto* cmd = app.add_subcommand("map", "Build a map from a point cloud, a mesh or an OctoMap with a field plugin and save it");
  auto o = std::make_shared<MapOptions>();
  cmd->add_option("input", o->input,
                  "point cloud (.pcd .ply .xyz .txt .dat, optionally .bz2), mesh (.obj .stl .dae .off) or OctoMap (.bt .ot: "
                  "its occupied voxels as points)")
      ->required();
  cmd->add_option("-o,--output", o->output, "map file to write, in the plugin's format (octomap_field: .bt or .ot)")->required();
  cmd->add_option("--field", o->field, "field plugin class with a map updater")->capture_default_str();
  cmd->add_option("--sensor", o->sensor,
                  "sensor position x y z for ray casting (repeat for several); default: a PCD's VIEWPOINT, else the "
                  "cloud's centre")
      ->expected(3, 3 * 64);
  cmd->add_option("--param", o->params, "field parameter key=value (repeatable), e.g. resolution=0.05 or bounds_min=[0,0,0]");
  cmd->add_option("--teacher", o->teacher,
                  "field the mapped field learns from, fed the same clouds: PLUGIN[:key=value,...], e.g. "
                  "voxel_esdf_field:voxel_size=0.05 (siren_field; bounds default to the field's)");
  cmd->add_option("--mesh-spacing", o->mesh_spacing, "surface sample spacing for a mesh input (default: half the resolution)");
  cmd->add_option("--min-range", o->min_range, "drop returns closer than this to the sensor, metres")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  cmd->add_option("--max-range", o->max_range,
                  "drop returns farther than this from the sensor, metres; also the field's own max_range unless --param "
                  "sets it (default: no limit here, the field's own)")
      ->check(positive_number());
  return [o, &options]() { return run_map(*o, options); };
}

}  // namespace c3to::app
