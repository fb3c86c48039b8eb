// Plain text point clouds: x y z [intensity] per line (OctoMap's scan.dat and most LiDAR
// exports), and the dispatch by extension.

#include "c3to/error.hpp"
#include "c3to/io.hpp"
#include "text_scan.hpp"
#include "write_helpers.hpp"

#include <bzlib.h>

#include <cstdio>
#include <fstream>

namespace c3to::io {

PointCloud parse_xyz(std::string_view text, const std::string& origin) {
  PointCloud cloud;
  detail::LineReader lines(text);
  std::vector<std::string_view> t;
  std::string_view line;
  std::size_t columns = 0;  // 3 or 4, fixed by the first point line
  while (lines.next(line)) {
    line = detail::trim(line);
    if (line.empty() || line.front() == '#') continue;
    detail::split(line, true, t);
    const std::string where = detail::at_line(origin, lines.line_number());
    if (t.size() != 3 && t.size() != 4) {
      throw Error(where + ": expected 3 or 4 numbers (x y z [intensity]), found " + std::to_string(t.size()) + " values");
    }
    if (columns == 0) columns = t.size();
    if (t.size() != columns) {
      throw Error(where + ": " + std::to_string(t.size()) + " values, but earlier lines have " + std::to_string(columns));
    }
    double v[4] = {0, 0, 0, 0};
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (!detail::parse_double(t[k], v[k])) throw Error(where + ": not a number: " + detail::quoted(t[k]));
    }
    cloud.points.emplace_back(v[0], v[1], v[2]);
    if (columns == 4) cloud.intensities.push_back(static_cast<float>(v[3]));
  }
  return cloud;
}

PointCloud read_point_cloud(const std::string& path) { return read_point_cloud(path, nullptr); }

PointCloud read_point_cloud(const std::string& path, std::optional<Pose>* viewpoint) {
  if (viewpoint != nullptr) *viewpoint = std::nullopt;
  const std::string ext = format_extension(path);
  const bool pcd = ext == ".pcd", ply = ext == ".ply";
  const bool text = ext == ".xyz" || ext == ".txt" || ext == ".dat" || ext == ".asc" || ext == ".pts";
  if (!pcd && !ply && !text) {
    throw Error(path + ": unknown point cloud extension '" + ext +
                "' (expected .pcd, .ply, .xyz, .txt, .dat, .asc or .pts, optionally followed by .bz2)");
  }
  std::string bytes = read_file_bytes(path);
  if (detail::ends_with_nocase(path, ".bz2")) bytes = decompress_bz2(bytes, path);
  if (pcd) return parse_pcd(bytes, path, viewpoint);
  if (ply) return parse_ply(bytes, path);
  return parse_xyz(bytes, path);
}

void write_xyz(const std::string& path, const PointCloud& cloud) {
  const bool with_intensity = detail::has_intensities(path, cloud);
  std::string text;
  char buffer[128];
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Vec3& p = cloud.points[i];
    int n = std::snprintf(buffer, sizeof(buffer), "%.17g %.17g %.17g", p.x(), p.y(), p.z());
    text.append(buffer, static_cast<std::size_t>(n));
    if (with_intensity) {
      n = std::snprintf(buffer, sizeof(buffer), " %.9g", static_cast<double>(cloud.intensities[i]));
      text.append(buffer, static_cast<std::size_t>(n));
    }
    text += '\n';
  }
  if (detail::ends_with_nocase(path, ".bz2")) {
    std::string packed(text.size() + text.size() / 100 + 700, '\0');
    unsigned size = static_cast<unsigned>(packed.size());
    if (BZ2_bzBuffToBuffCompress(packed.data(), &size, text.data(), static_cast<unsigned>(text.size()), 9, 0, 0) != BZ_OK) {
      throw Error(path + ": bzip2 compression failed");
    }
    packed.resize(size);
    text = std::move(packed);
  }
  detail::write_whole_file(path, "", text);
}

}  // namespace c3to::io
