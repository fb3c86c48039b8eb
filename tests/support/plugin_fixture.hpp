#pragma once
// Creating a plugin class of the build tree with parameters given as a list of (name, value).

#include <c3to/distance_field.hpp>
#include <c3to/error.hpp>
#include <c3to/plugin_registry.hpp>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace c3to::test {

using ParamList = std::vector<std::pair<std::string, ParamValue>>;

/// The registry with one plugin of the build tree loaded (c3to_<plugin>.so).
inline PluginRegistry& registry_with(const std::string& plugin) {
  static PluginRegistry registry;
  registry.load_file(std::string(C3TO_BUILD_DIR) + "/lib/c3to/plugins/c3to_" + plugin + ".so");
  return registry;
}

/// Parameters of class `name`: defaults, then `values` (each checked against the schema).
inline Params make_params(const PluginRegistry& registry, const std::string& name, const ParamList& values) {
  const ClassEntry* entry = registry.find(name);
  if (entry == nullptr) throw Error("test: no class " + name);
  Params params = Params::defaults(entry->schema, "test " + name);
  for (const auto& [key, value] : values) {
    const ParamSpec* spec = entry->schema.find(key);
    if (spec == nullptr) throw Error("test: " + name + " has no parameter " + key);
    const std::string problem = spec->check(value);
    if (!problem.empty()) throw Error("test: " + key + " must be " + problem);
    params.set(key, value);
  }
  return params;
}

inline std::shared_ptr<FieldSource> make_field(const std::string& plugin, const std::string& name, const ParamList& values) {
  PluginRegistry& registry = registry_with(plugin);
  return registry.create<FieldSource>(name, make_params(registry, name, values));
}

inline ParamValue vec(double x, double y, double z) { return std::vector<double>{x, y, z}; }

}  // namespace c3to::test
