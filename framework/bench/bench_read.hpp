#pragma once
// Small readers that the parts of the bench file reader share (bench_file.cpp, bench_pipelines.cpp).

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

namespace c3to::bench {

/// The whole file; throws c3to::Error "path: cannot open file".
std::string read_text(const std::string& path);

/// `path` as written in the bench file: relative paths are taken from `base` (the bench file's
/// directory); the result is lexically normal.
std::string resolve(const std::filesystem::path& base, const std::string& path);

/// A value as written, for labels and provenance: scalars bare, the rest in flow style.
std::string value_text(const YAML::Node& node);

}  // namespace c3to::bench
