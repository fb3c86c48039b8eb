#pragma once
// The S1 scenario mapped from simulated LiDAR scans, for the planning benchmarks: the example
// Ceres pipeline with its field swapped for a voxel ESDF built from the scans or for a 4 x 256
// SIREN trained online on them (once: the trained network is cached in the build directory).

#include <c3to/pipeline.hpp>
#include <c3to/plugin_registry.hpp>
#include <c3to/scenario.hpp>
#include <c3to/sensor_sim.hpp>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace c3to::bench {

/// Every plugin of the build plus the built-in classes.
PluginRegistry& registry();

/// Class `plugin` with its defaults overridden by `values` (each checked against the schema).
ComponentConfig component(const std::string& plugin, const std::map<std::string, ParamValue>& values);

struct S1Maps {
  std::string scenario_file;
  Scenario scenario;
  PipelineConfig pipeline;        ///< examples/pipelines/ceres.yaml, ${scenario} substituted
  Aabb map_box;                   ///< the SIREN's box and the voxel map's bounds
  std::vector<SensorScan> scans;  ///< 32-ring LiDAR scans from poses along the first metres of the path
};

/// Loads the scenario and the pipeline and simulates the scans (once per process).
const S1Maps& s1_maps();

/// The pipeline's field replaced by `field` (and the teacher by `teacher`, when given).
PipelineConfig with_field(const PipelineConfig& pipeline, ComponentConfig field,
                          std::optional<ComponentConfig> teacher = std::nullopt);

/// The voxel_esdf_field of the benchmarks: `voxel_size` metres, bounded to map_box, free space
/// carved by every ray passing a voxel within `free_ray_radius_voxels`.
ComponentConfig voxel_component(double voxel_size, double free_ray_radius_voxels);

/// A voxel_esdf_field (voxel_component) that has integrated every scan.
std::shared_ptr<FieldSource> voxel_map(double voxel_size, double free_ray_radius_voxels = 0.3);

/// The voxel teacher of trained_siren_file(Teacher::kVoxel), on its own.
std::shared_ptr<FieldSource> voxel_teacher();

enum class Teacher { kAnalytic, kVoxel };

/// Path of a TorchScript 4 x 256 SIREN trained online on the scans (one training round per scan)
/// with the analytic field or a voxel_esdf_field (10 cm, fed the same scans) as the teacher;
/// trains it (a few minutes) only when the cached file is missing.
std::string trained_siren_file(Teacher teacher);

}  // namespace c3to::bench
