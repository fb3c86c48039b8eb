#pragma once
// The bench file's `pipelines:` list (format at the top of c3to/bench.hpp): each entry's base
// pipeline, its overrides (set, variants, grid) and local_planner, expanded into configurations.

#include "c3to/bench.hpp"
#include "c3to/plugin_registry.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

namespace c3to::bench {

/// Appends one BenchConfiguration per entry, variant and grid combination to spec.configurations
/// (and the grid's axis names to spec.axis_names). `file` is the bench file (for messages), `dir`
/// the directory its relative pipeline paths start from. Throws c3to::Error "file:line:column: ..."
/// for a malformed entry, an override the pipeline does not accept, or a label used twice.
void read_pipelines(const YAML::Node& list, const std::string& file, const std::filesystem::path& dir,
                    PluginRegistry& registry, BenchSpec& spec);

}  // namespace c3to::bench
