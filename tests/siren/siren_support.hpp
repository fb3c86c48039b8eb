#pragma once
// Helpers of the siren_field tests and benchmarks: the plugin registry, parameter overrides, a test
// world and scans of it by the framework's simulated LiDAR.

#include <c3to/builtin.hpp>
#include <c3to/distance_field.hpp>
#include <c3to/pipeline.hpp>
#include <c3to/plugin_registry.hpp>
#include <c3to/sensor_sim.hpp>
#include <c3to/world.hpp>

#include <cmath>
#include <map>
#include <memory>
#include <string>

namespace siren_test {

/// The build tree's plugins and the built-in classes (c3to::default_registry()).
inline c3to::PluginRegistry& registry() { return c3to::default_registry(); }

/// Plugin `name` with its defaults overridden by `values` (each checked against the schema), as a
/// pipeline component.
inline c3to::ComponentConfig component(const std::string& name, const std::map<std::string, c3to::ParamValue>& values) {
  const c3to::ClassEntry* entry = registry().find(name);
  if (!entry) throw c3to::Error("no plugin class " + name);
  c3to::ComponentConfig c;
  c.plugin = name;
  c.params = c3to::Params::defaults(entry->schema, "test " + name);
  for (const auto& [key, value] : values) {
    const c3to::ParamSpec* spec = entry->schema.find(key);
    if (!spec) throw c3to::Error("unknown parameter " + key);
    const std::string why = spec->check(value);
    if (!why.empty()) throw c3to::Error(key + ": expected " + why);
    c.params.set(key, value);
  }
  return c;
}

/// Creates plugin `name` with its defaults overridden by `values`.
inline std::unique_ptr<c3to::FieldSource> make_field(const std::string& name,
                                                     const std::map<std::string, c3to::ParamValue>& values) {
  return registry().create<c3to::FieldSource>(name, component(name, values).params);
}

/// The pipeline's field entry `field: {plugin: siren_field, params: ..., teacher: {...}}`, created
/// the way the planner's pipeline creates it.
inline std::shared_ptr<c3to::FieldSource> make_field_with_teacher(const c3to::ComponentConfig& field,
                                                                  const c3to::ComponentConfig& teacher) {
  c3to::PipelineConfig config;
  config.field = field;
  config.field_teacher = teacher;
  return c3to::create_field(config, registry());
}

inline std::vector<double> vec(const c3to::Vec3& v) { return {v.x(), v.y(), v.z()}; }

/// Norm-wise relative error max|a - b| / max|b|.
inline double relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

/// Ground, a box, a sphere and a cylinder inside [-6, 6] x [-6, 6] x [-0.5, 3.5].
inline const char* kWorldYaml = R"(world:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}
  - {type: box, centre: [2.5, 1.0, 1.0], size: [1.5, 2.0, 2.0]}
  - {type: sphere, centre: [-2.0, -2.0, 1.2], radius: 1.0}
  - {type: cylinder, centre: [-1.5, 3.0, 1.5], radius: 0.6, height: 3.0}
)";
inline const c3to::Vec3 kBoundsMin(-6.0, -6.0, -0.5);
inline const c3to::Vec3 kBoundsMax(6.0, 6.0, 3.5);

/// A scan of `world` from `origin` (identity orientation) by the framework's simulated LiDAR:
/// `azimuths` rays per ring, `elevations` rings over +-`half_fov_deg`, exact ray casting up to
/// `max_range`, no noise.
inline c3to::PointCloud scan(const c3to::World& world, const c3to::Vec3& origin, int azimuths, int elevations,
                             double half_fov_deg = 30.0, double max_range = 20.0) {
  c3to::LidarOptions o;
  o.channels = elevations;
  o.horizontal_samples = azimuths;
  o.vertical_fov_min_deg = -half_fov_deg;
  o.vertical_fov_max_deg = half_fov_deg;
  o.min_range = 0.0;
  o.max_range = max_range;
  c3to::Lidar lidar(o);
  c3to::Pose pose;
  pose.position = origin;
  return lidar.capture(world, pose).cloud;
}

}  // namespace siren_test
