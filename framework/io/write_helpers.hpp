#pragma once
// Internal: what every point-cloud writer checks and how it writes.

#include "c3to/error.hpp"
#include "c3to/types.hpp"

#include <fstream>
#include <string>

namespace c3to::io::detail {

/// True when the cloud has intensities; throws naming `path` when their count is wrong.
inline bool has_intensities(const std::string& path, const PointCloud& cloud) {
  if (!cloud.intensities.empty() && cloud.intensities.size() != cloud.points.size()) {
    throw Error(path + ": cloud has " + std::to_string(cloud.intensities.size()) + " intensities for " +
                std::to_string(cloud.points.size()) + " points");
  }
  return !cloud.intensities.empty();
}

/// Writes header and body to `path`, throwing naming the file on failure.
inline void write_whole_file(const std::string& path, const std::string& header, const std::string& body) {
  std::ofstream file(path, std::ios::binary);
  if (!file) throw Error(path + ": cannot open for writing");
  file << header << body;
  if (!file) throw Error(path + ": write failed");
}

}  // namespace c3to::io::detail
