#include "bench/field_build.hpp"
#include "c3to/timing.hpp"

#include "c3to/error.hpp"
#include "c3to/pipeline.hpp"
#include "c3to/sensor_sim.hpp"

#include <iomanip>
#include <sstream>
#include <type_traits>
#include <variant>

namespace c3to::bench {

namespace {

std::string component_key(const ComponentConfig& c) {
  std::ostringstream key;
  key << std::setprecision(17) << c.plugin;
  for (const auto& [name, value] : c.params.values()) {
    key << " " << name << "=";
    std::visit([&key](const auto& v) {
      using T = std::decay_t<decltype(v)>;
      if constexpr (std::is_same_v<T, std::vector<double>>) {
        for (double x : v) key << x << ",";
      } else {
        key << v;
      }
    }, value);
  }
  return key.str();
}

}  // namespace

void store(const BuiltField& built, RunRecord& record) {
  record.metrics["field_setup_ms"] = built.setup_ms;
  record.metrics["map_update_ms"] = built.map_update_ms;
  record.metrics["field_memory_bytes"] = built.memory_bytes;
  record.field_description = built.field->describe();
}

std::vector<SensorScan> mapping_scans(const BenchScenario& scenario, std::uint64_t seed) {
  LidarOptions lidar_options = scenario.lidar;
  lidar_options.seed = seed;
  Lidar lidar(lidar_options);
  const GroundTruthPtr truth = scenario.scenario.truth();
  std::vector<SensorScan> scans;
  for (const Vec3& position : scenario.scans) {
    Pose pose;
    pose.position = position;
    scans.push_back(lidar.capture(*truth, pose));
  }
  return scans;
}

const BuiltField& FieldCache::get(const PipelineConfig& pipeline, const BenchScenario& scenario, std::uint64_t seed,
                                  const Aabb& region, PluginRegistry& registry) {
  std::string key = scenario.label + "\n" + std::to_string(seed) + "\n" + component_key(pipeline.field);
  if (pipeline.field_teacher) key += "\nteacher " + component_key(*pipeline.field_teacher);
  const auto cached = fields_.find(key);
  if (cached != fields_.end()) return cached->second;

  BuiltField built;
  auto begin = std::chrono::steady_clock::now();
  built.source = create_field(pipeline, registry);
  built.source->set_region_of_interest(region);
  built.setup_ms = ms_since(begin);
  if (MapUpdater* updater = built.source->map_updater()) {
    const std::vector<SensorScan> scans = mapping_scans(scenario, seed);
    begin = std::chrono::steady_clock::now();
    for (const SensorScan& scan : scans) {
      updater->integrate_with_free_rays(scan.cloud, scan.free_ray_ends, scan.sensor);
      // Lock-step, as a simulated flight: each scan is mapped (a neural field trained on it)
      // before the next arrives, so an online learner gets one round per scan.
      updater->wait_until_current();
    }
    built.map_update_ms = ms_since(begin);
  }
  built.field = built.source->snapshot();
  if (!built.field) throw Error("the field '" + pipeline.field.plugin + "' has no snapshot after mapping");
  built.memory_bytes = static_cast<double>(built.source->memory_bytes());
  return fields_.emplace(key, std::move(built)).first->second;
}

}  // namespace c3to::bench
