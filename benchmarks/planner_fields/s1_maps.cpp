#include "s1_maps.hpp"

#include <c3to/builtin.hpp>
#include <c3to/distance_field.hpp>
#include <c3to/error.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>

namespace c3to::bench {

PluginRegistry& registry() {
  return default_registry();
}

ComponentConfig component(const std::string& plugin, const std::map<std::string, ParamValue>& values) {
  const ClassEntry* entry = registry().find(plugin);
  if (!entry) throw Error("planner_fields: no plugin class " + plugin);
  ComponentConfig c;
  c.plugin = plugin;
  c.where = "planner_fields benchmark";
  c.params = Params::defaults(entry->schema, "planner_fields benchmark: " + plugin);
  for (const auto& [key, value] : values) {
    const ParamSpec* spec = entry->schema.find(key);
    if (!spec) throw Error("planner_fields: " + plugin + " has no parameter " + key);
    const std::string why = spec->check(value);
    if (!why.empty()) throw Error("planner_fields: " + plugin + "." + key + ": expected " + why);
    c.params.set(key, value);
  }
  return c;
}

namespace {

std::vector<double> vec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

// Sensor poses along the first metres of the path, passing the pole on its free side.
std::vector<SensorScan> simulate_scans(const World& world) {
  LidarOptions o;
  o.channels = 32;
  o.horizontal_samples = 720;
  o.vertical_fov_min_deg = -45.0;  // sees the floor near the vehicle
  o.vertical_fov_max_deg = 30.0;
  o.max_range = 20.0;
  Lidar lidar(o);
  std::vector<SensorScan> scans;
  for (const Vec3& p : {Vec3(-1.0, 0.0, 1.5), Vec3(0.0, 0.0, 1.5), Vec3(1.2, -1.0, 1.5), Vec3(2.5, -0.9, 1.5),
                        Vec3(4.0, 0.0, 1.5)}) {
    Pose pose;
    pose.position = p;
    scans.push_back(lidar.capture(world, pose));
  }
  return scans;
}

}  // namespace

const S1Maps& s1_maps() {
  static const S1Maps maps = [] {
    S1Maps m;
    m.scenario_file = C3TO_SOURCE_DIR "/examples/scenarios/s1_corridor_one_obstacle.yaml";
    m.scenario = load_scenario(m.scenario_file);
    m.pipeline = for_scenario(load_pipeline(C3TO_SOURCE_DIR "/examples/pipelines/ceres.yaml", registry()), m.scenario);
    m.map_box = Aabb{Vec3(-3.0, -4.5, -0.5), Vec3(13.0, 4.5, 4.5)};
    m.scans = simulate_scans(m.scenario.world);
    return m;
  }();
  return maps;
}

PipelineConfig with_field(const PipelineConfig& pipeline, ComponentConfig field, std::optional<ComponentConfig> teacher) {
  PipelineConfig config = pipeline;
  config.field = std::move(field);
  config.field_teacher = std::move(teacher);
  return config;
}

ComponentConfig voxel_component(double voxel_size, double free_ray_radius_voxels) {
  const S1Maps& m = s1_maps();
  return component("voxel_esdf_field", {{"voxel_size", voxel_size},
                                        {"free_ray_radius_voxels", free_ray_radius_voxels},
                                        {"max_range", 20.0},
                                        {"bounds_min", vec(m.map_box.min)},
                                        {"bounds_max", vec(m.map_box.max)}});
}

namespace {

// The voxel teacher carves free space from every ray passing a voxel: the 32-ring scans are too
// sparse for the default 0.3-voxel radius to observe much free space.
constexpr double kTeacherVoxel = 0.1, kTeacherFreeRayRadius = 1.0;

}  // namespace

std::shared_ptr<FieldSource> voxel_teacher() { return voxel_map(kTeacherVoxel, kTeacherFreeRayRadius); }

std::shared_ptr<FieldSource> voxel_map(double voxel_size, double free_ray_radius_voxels) {
  const S1Maps& m = s1_maps();
  const auto source = create_field(with_field(m.pipeline, voxel_component(voxel_size, free_ray_radius_voxels)), registry());
  for (const SensorScan& scan : m.scans) source->map_updater()->integrate(scan.cloud, scan.sensor);
  source->map_updater()->wait_until_current();
  return source;
}

std::string trained_siren_file(Teacher teacher) {
  // Bump the version when the training below (or the plugin's defaults it uses) changes, so that
  // stale caches are not reused.
  const std::string path = std::string(C3TO_BUILD_DIR "/cache/planner_fields/siren_s1_4x256_") +
                           (teacher == Teacher::kAnalytic ? "analytic" : "voxel") + "_v2.pt";
  if (std::filesystem::exists(path)) return path;
  const S1Maps& m = s1_maps();
  // Defaults (4 x 256, omega0 30, AdamW 1e-4 / 0.012, 5 L1 + 2 eikonal, 50 epochs per update
  // for the first 5 updates) except ~4700 samples per step, so that training takes minutes.
  const ComponentConfig siren = component("siren_field", {{"bounds_min", vec(m.map_box.min)},
                                                          {"bounds_max", vec(m.map_box.max)},
                                                          {"max_range", 15.0},
                                                          {"rays", std::int64_t{150}},
                                                          {"points_per_ray", std::int64_t{10}},
                                                          {"surface_samples", std::int64_t{800}},
                                                          {"free_samples", std::int64_t{2400}}});
  const ComponentConfig teacher_config =
      teacher == Teacher::kAnalytic
          ? component("analytic_field", {{"world_file", m.scenario_file},
                                         {"bounds_min", vec(m.map_box.min)},
                                         {"bounds_max", vec(m.map_box.max)}})
          : voxel_component(kTeacherVoxel, kTeacherFreeRayRadius);
  const auto source = create_field(with_field(m.pipeline, siren, teacher_config), registry());
  const auto begin = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < m.scans.size(); ++i) {
    source->map_updater()->integrate(m.scans[i].cloud, m.scans[i].sensor);
    source->map_updater()->wait_until_current();
    std::fprintf(stderr, "planner_fields: trained on scan %zu/%zu (%.0f s, %s teacher)\n", i + 1, m.scans.size(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count(),
                 teacher == Teacher::kAnalytic ? "analytic" : "voxel");
  }
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  source->save(path + ".tmp");
  std::filesystem::rename(path + ".tmp", path);
  return path;
}

}  // namespace c3to::bench
