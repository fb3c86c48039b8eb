#pragma once
// Overrides of a pipeline by key path ("stages[1].costs[1].samples"), applied to the YAML node
// tree of a base pipeline before the pipeline reader runs. Each path and value is checked
// against the pipeline's structure and the plugin schemas, so that a typo in a bench file fails
// with the bench file's line and column and the closest known key, as the pipeline reader does.

#include "c3to/plugin_registry.hpp"

#include <yaml-cpp/yaml.h>

#include <string>

namespace c3to::bench {

/// Sets `path` in `root` (a pipeline's node tree) to a copy of `value`. `path_node` and `value`
/// are nodes of the bench file `bench_file` (their marks locate errors). Throws c3to::Error
/// "bench_file:line:column: ..." for a malformed path, an unknown key (with a suggestion), an
/// index out of range, or a value that the key does not accept.
void apply_override(YAML::Node& root, const std::string& path, const YAML::Node& path_node, const YAML::Node& value,
                    const std::string& bench_file, const PluginRegistry& registry);

}  // namespace c3to::bench
