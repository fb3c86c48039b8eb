// PCD (Point Cloud Library's format, v0.7): header, then DATA ascii, binary or
// binary_compressed (LZF-compressed, one array per field). Only x, y, z and intensity are kept.

#include "c3to/error.hpp"
#include "c3to/io.hpp"
#include "record_fields.hpp"
#include "text_scan.hpp"
#include "write_helpers.hpp"

#include <liblzf/lzf.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <optional>
#include <limits>
#include <sstream>

namespace c3to::io {
namespace {

using detail::quoted;

struct PcdField {
  std::string name;
  int size = 4;
  detail::ScalarKind kind = detail::ScalarKind::kFloat;
  std::uint64_t count = 1;
  std::size_t offset = 0;  ///< byte offset inside one point record
};

struct PcdHeader {
  std::vector<PcdField> fields;
  std::uint64_t points = 0;
  std::string data;  ///< ascii, binary or binary_compressed
  std::size_t record_size = 0;
  int x = -1, y = -1, z = -1, intensity = -1;  ///< indices into fields
};

class PcdParser {
 public:
  PcdParser(std::string_view bytes, const std::string& origin) : bytes_(bytes), origin_(origin), lines_(bytes) {}

  PointCloud parse() {
    read_header();
    if (header_.data == "ascii") return read_ascii();
    if (header_.data == "binary") return read_binary();
    return read_compressed();
  }

 private:
  [[noreturn]] void fail_line(const std::string& message) const {
    throw Error(detail::at_line(origin_, lines_.line_number()) + ": " + message);
  }
  [[noreturn]] void fail(const std::string& message) const { throw Error(origin_ + ": " + message); }

  std::uint64_t read_count(std::string_view token, const char* key) const {
    std::uint64_t v = 0;
    if (!detail::parse_uint64(token, v)) fail_line(std::string(key) + " must be a non-negative integer, found " + quoted(token));
    return v;
  }

  // The header's lines as written, before their values are checked against each other.
  struct HeaderLines {
    std::vector<std::string> names;
    std::vector<std::string_view> sizes, types, counts;
    bool have_width = false, have_points = false;
    std::uint64_t width = 0, height = 1, points = 0;
  };

  void read_header() {
    const HeaderLines h = read_header_lines();
    check_field_lists(h);
    read_fields(h);
    header_.points = point_count(h);
  }

  // The lines up to and including DATA (which sets header_.data).
  HeaderLines read_header_lines() {
    HeaderLines h;
    std::vector<std::string_view> t;
    std::string_view line;
    while (true) {
      if (!lines_.next(line)) fail("PCD header ends before its DATA line");
      detail::split(line, false, t);
      if (t.empty() || t[0].front() == '#') continue;
      if (t[0] == "DATA") {
        if (t.size() != 2 || (t[1] != "ascii" && t[1] != "binary" && t[1] != "binary_compressed")) {
          fail_line("DATA must be ascii, binary or binary_compressed");
        }
        header_.data = std::string(t[1]);
        return h;
      }
      read_header_line(t, h);
    }
  }

  // One header line other than DATA, split into its key t[0] and values.
  void read_header_line(const std::vector<std::string_view>& t, HeaderLines& h) {
    const std::string_view key = t[0];
    const auto values = [&] { return std::vector<std::string_view>(t.begin() + 1, t.end()); };
    if (key == "VERSION") {
      return;
    } else if (key == "FIELDS" || key == "COLUMNS") {
      h.names.clear();
      for (std::size_t i = 1; i < t.size(); ++i) h.names.emplace_back(t[i]);
    } else if (key == "SIZE") {
      h.sizes = values();
    } else if (key == "TYPE") {
      h.types = values();
    } else if (key == "COUNT") {
      h.counts = values();
    } else if (key == "WIDTH") {
      if (t.size() != 2) fail_line("WIDTH needs one value");
      h.width = read_count(t[1], "WIDTH");
      h.have_width = true;
    } else if (key == "HEIGHT") {
      if (t.size() != 2) fail_line("HEIGHT needs one value");
      h.height = read_count(t[1], "HEIGHT");
    } else if (key == "VIEWPOINT") {
      read_viewpoint(t);
    } else if (key == "POINTS") {
      if (t.size() != 2) fail_line("POINTS needs one value");
      h.points = read_count(t[1], "POINTS");
      h.have_points = true;
    } else {
      fail_line("unknown PCD header key " + quoted(key) +
                " (expected VERSION, FIELDS, SIZE, TYPE, COUNT, WIDTH, HEIGHT, VIEWPOINT, POINTS, DATA)");
    }
  }

  // The pose the cloud was taken from: c3to takes the points as already in the world frame and
  // the translation as the sensor position rays are cast from.
  void read_viewpoint(const std::vector<std::string_view>& t) {
    if (t.size() != 8) fail_line("VIEWPOINT needs 7 numbers tx ty tz qw qx qy qz, found " + std::to_string(t.size() - 1));
    double v[7];
    for (int i = 0; i < 7; ++i) {
      if (!detail::parse_double(t[i + 1], v[i]) || !std::isfinite(v[i])) {
        fail_line("VIEWPOINT value " + std::to_string(i + 1) + " must be a finite number, found " + quoted(t[i + 1]));
      }
    }
    Pose pose;
    pose.position = Vec3(v[0], v[1], v[2]);
    pose.orientation = Eigen::Quaterniond(v[3], v[4], v[5], v[6]);
    if (std::abs(pose.orientation.norm() - 1.0) > 1e-3) {
      fail_line("VIEWPOINT's quaternion qw qx qy qz must have unit length, found norm " +
                std::to_string(pose.orientation.norm()));
    }
    pose.orientation.normalize();
    viewpoint_ = pose;
  }

  // SIZE, TYPE and COUNT (when given) have one value per FIELDS name.
  void check_field_lists(const HeaderLines& h) const {
    if (h.names.empty()) fail("PCD header has no FIELDS line");
    if (h.sizes.size() != h.names.size()) {
      fail("PCD header: FIELDS names " + std::to_string(h.names.size()) + " fields but SIZE gives " +
           std::to_string(h.sizes.size()) + " sizes");
    }
    if (h.types.size() != h.names.size()) {
      fail("PCD header: FIELDS names " + std::to_string(h.names.size()) + " fields but TYPE gives " +
           std::to_string(h.types.size()) + " types");
    }
    if (!h.counts.empty() && h.counts.size() != h.names.size()) {
      fail("PCD header: FIELDS names " + std::to_string(h.names.size()) + " fields but COUNT gives " +
           std::to_string(h.counts.size()) + " counts");
    }
  }

  // Field i's name, SIZE, TYPE and COUNT (its offset is set by read_fields).
  PcdField read_field(const HeaderLines& h, std::size_t i) const {
    PcdField f;
    f.name = h.names[i];
    std::uint64_t size = 0;
    if (!detail::parse_uint64(h.sizes[i], size) || (size != 1 && size != 2 && size != 4 && size != 8)) {
      fail("PCD header: SIZE of field '" + f.name + "' must be 1, 2, 4 or 8, found " + quoted(h.sizes[i]));
    }
    f.size = static_cast<int>(size);
    if (h.types[i] == "F") {
      if (size != 4 && size != 8) fail("PCD header: float field '" + f.name + "' must have SIZE 4 or 8");
      f.kind = detail::ScalarKind::kFloat;
    } else if (h.types[i] == "I") {
      f.kind = detail::ScalarKind::kSigned;
    } else if (h.types[i] == "U") {
      f.kind = detail::ScalarKind::kUnsigned;
    } else {
      fail("PCD header: TYPE of field '" + f.name + "' must be F, I or U, found " + quoted(h.types[i]));
    }
    if (!h.counts.empty()) {
      f.count = 0;
      if (!detail::parse_uint64(h.counts[i], f.count) || f.count == 0 || f.count > (1u << 20)) {
        fail("PCD header: COUNT of field '" + f.name + "' must be an integer in [1, 1048576], found " + quoted(h.counts[i]));
      }
    }
    return f;
  }

  // header_'s fields, their offsets in a record, the record size and the indices of x, y, z and
  // intensity (x, y and z required, each of the four a single value).
  void read_fields(const HeaderLines& h) {
    std::size_t offset = 0;
    for (std::size_t i = 0; i < h.names.size(); ++i) {
      PcdField f = read_field(h, i);
      f.offset = offset;
      offset += static_cast<std::size_t>(f.size) * f.count;
      const int index = static_cast<int>(i);
      if (f.name == "x") header_.x = index;
      if (f.name == "y") header_.y = index;
      if (f.name == "z") header_.z = index;
      if (f.name == "intensity") header_.intensity = index;
      header_.fields.push_back(f);
    }
    header_.record_size = offset;
    if (header_.x < 0 || header_.y < 0 || header_.z < 0) fail("PCD header: FIELDS must include x, y and z");
    for (int i : {header_.x, header_.y, header_.z, header_.intensity}) {
      if (i >= 0 && header_.fields[i].count != 1) fail("PCD header: field '" + header_.fields[i].name + "' must have COUNT 1");
    }
  }

  // WIDTH * HEIGHT, which POINTS must equal when both are given; POINTS alone otherwise.
  std::uint64_t point_count(const HeaderLines& h) const {
    if (!h.have_width && !h.have_points) fail("PCD header has neither WIDTH nor POINTS");
    if (!h.have_width) return h.points;
    if (h.height != 0 && h.width > std::numeric_limits<std::uint64_t>::max() / h.height) fail("PCD header: WIDTH * HEIGHT overflows");
    if (h.have_points && h.points != h.width * h.height) {
      fail("PCD header: POINTS " + std::to_string(h.points) + " but WIDTH * HEIGHT = " + std::to_string(h.width * h.height));
    }
    return h.width * h.height;
  }

  void add_point(PointCloud& cloud, const char* record, bool soa, std::size_t index) const {
    const auto value = [&](int f) {
      const PcdField& field = header_.fields[static_cast<std::size_t>(f)];
      const char* p = soa ? bytes_of_field_[static_cast<std::size_t>(f)] + index * static_cast<std::size_t>(field.size)
                          : record + field.offset;
      return detail::read_scalar(p, field.kind, field.size, false);
    };
    cloud.points.emplace_back(value(header_.x), value(header_.y), value(header_.z));
    if (header_.intensity >= 0) cloud.intensities.push_back(static_cast<float>(value(header_.intensity)));
  }

  PointCloud read_ascii() {
    PointCloud cloud;
    cloud.points.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(header_.points, 1 << 20)));
    std::uint64_t values_per_line = 0;
    for (const auto& f : header_.fields) values_per_line += f.count;
    // Column of the first value of each field.
    std::vector<std::size_t> column(header_.fields.size());
    std::size_t c = 0;
    for (std::size_t i = 0; i < header_.fields.size(); ++i) {
      column[i] = c;
      c += header_.fields[i].count;
    }
    std::vector<std::string_view> t;
    std::string_view line;
    while (lines_.next(line)) {
      detail::split(line, false, t);
      if (t.empty()) continue;
      if (cloud.points.size() == header_.points) fail_line("more data lines than the header's " + std::to_string(header_.points) + " points");
      if (t.size() != values_per_line) {
        fail_line(std::to_string(t.size()) + " values, but the header's fields need " + std::to_string(values_per_line));
      }
      double v[4] = {0, 0, 0, 0};
      const int wanted[4] = {header_.x, header_.y, header_.z, header_.intensity};
      for (int k = 0; k < 4; ++k) {
        if (wanted[k] < 0) continue;
        const std::string_view token = t[column[static_cast<std::size_t>(wanted[k])]];
        const PcdField& field = header_.fields[static_cast<std::size_t>(wanted[k])];
        if (!detail::parse_double(token, v[k])) fail_line("field '" + field.name + "' is not a number: " + quoted(token));
        // The declared type holds the value: a float32 field is a float32 however it is printed.
        if (field.kind == detail::ScalarKind::kFloat && field.size == 4) v[k] = static_cast<float>(v[k]);
      }
      cloud.points.emplace_back(v[0], v[1], v[2]);
      if (header_.intensity >= 0) cloud.intensities.push_back(static_cast<float>(v[3]));
    }
    if (cloud.points.size() != header_.points) {
      fail("PCD data ends after " + std::to_string(cloud.points.size()) + " of the header's " +
           std::to_string(header_.points) + " points");
    }
    return cloud;
  }

  std::uint64_t data_bytes_needed() const {
    if (header_.record_size != 0 && header_.points > std::numeric_limits<std::uint64_t>::max() / header_.record_size) {
      fail("PCD header: POINTS * record size overflows");
    }
    return header_.points * header_.record_size;
  }

  PointCloud read_binary() {
    const std::string_view data = bytes_.substr(lines_.offset());
    const std::uint64_t needed = data_bytes_needed();
    if (data.size() != needed) {
      fail("PCD binary data holds " + std::to_string(data.size()) + " bytes but the header's " +
           std::to_string(header_.points) + " points of " + std::to_string(header_.record_size) + " bytes need " +
           std::to_string(needed) + " (do FIELDS, SIZE and COUNT match the data?)");
    }
    PointCloud cloud;
    cloud.points.reserve(header_.points);
    for (std::uint64_t i = 0; i < header_.points; ++i) add_point(cloud, data.data() + i * header_.record_size, false, i);
    return cloud;
  }

  PointCloud read_compressed() {
    const std::string_view data = bytes_.substr(lines_.offset());
    if (data.size() < 8) fail("PCD binary_compressed data is shorter than its 8-byte size header");
    std::uint32_t compressed = 0, uncompressed = 0;
    std::memcpy(&compressed, data.data(), 4);
    std::memcpy(&uncompressed, data.data() + 4, 4);
    const std::uint64_t needed = data_bytes_needed();
    if (uncompressed != needed) {
      fail("PCD binary_compressed data decompresses to " + std::to_string(uncompressed) + " bytes but the header's " +
           std::to_string(header_.points) + " points of " + std::to_string(header_.record_size) + " bytes need " +
           std::to_string(needed) + " (do FIELDS, SIZE and COUNT match the data?)");
    }
    if (compressed > data.size() - 8) {
      fail("PCD binary_compressed data is truncated: " + std::to_string(compressed) + " compressed bytes declared, " +
           std::to_string(data.size() - 8) + " present");
    }
    PointCloud cloud;
    if (needed == 0) return cloud;
    // LZF expands at most about 100-fold; a larger claim is corrupt and must not allocate.
    if (needed > std::uint64_t{compressed} * 128 + 1024) {
      fail("PCD binary_compressed data claims " + std::to_string(needed) + " bytes from " + std::to_string(compressed) +
           " compressed bytes, more than LZF can expand");
    }
    std::string raw(static_cast<std::size_t>(needed), '\0');
    const unsigned got = lzf_decompress(data.data() + 8, compressed, raw.data(), static_cast<unsigned>(needed));
    if (got != needed) fail("PCD binary_compressed data is corrupt (LZF decompression failed)");
    // Decompressed layout: all values of field 0, then all of field 1, ... (structure of arrays).
    bytes_of_field_.resize(header_.fields.size());
    for (std::size_t f = 0; f < header_.fields.size(); ++f) {
      bytes_of_field_[f] = raw.data() + header_.fields[f].offset * header_.points;
    }
    cloud.points.reserve(header_.points);
    for (std::uint64_t i = 0; i < header_.points; ++i) add_point(cloud, nullptr, true, i);
    return cloud;
  }

  std::string_view bytes_;
  const std::string& origin_;
  detail::LineReader lines_;
  PcdHeader header_;
  std::vector<const char*> bytes_of_field_;

 public:
  std::optional<Pose> viewpoint_;  ///< the VIEWPOINT line, when the header has one
};

}  // namespace

PointCloud parse_pcd(std::string_view bytes, const std::string& origin) { return PcdParser(bytes, origin).parse(); }

PointCloud parse_pcd(std::string_view bytes, const std::string& origin, std::optional<Pose>* viewpoint) {
  PcdParser parser(bytes, origin);
  PointCloud cloud = parser.parse();
  if (viewpoint != nullptr) *viewpoint = parser.viewpoint_;
  return cloud;
}

void write_pcd(const std::string& path, const PointCloud& cloud, PcdEncoding encoding) {
  write_pcd(path, cloud, encoding, Pose{});
}

void write_pcd(const std::string& path, const PointCloud& cloud, PcdEncoding encoding, const Pose& viewpoint) {
  const bool with_intensity = detail::has_intensities(path, cloud);
  const std::size_t n = cloud.size();
  const int fields = with_intensity ? 4 : 3;
  std::ostringstream out;
  out << "# .PCD v0.7 - Point Cloud Data file format (written by c3to)\nVERSION 0.7\n"
      << (with_intensity ? "FIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n"
                         : "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n")
      << "WIDTH " << n << "\nHEIGHT 1\nVIEWPOINT " << std::setprecision(9) << viewpoint.position.x() << ' '
      << viewpoint.position.y() << ' ' << viewpoint.position.z() << ' ' << viewpoint.orientation.w() << ' '
      << viewpoint.orientation.x() << ' ' << viewpoint.orientation.y() << ' ' << viewpoint.orientation.z()
      << "\nPOINTS " << n << "\nDATA "
      << (encoding == PcdEncoding::kAscii ? "ascii" : encoding == PcdEncoding::kBinary ? "binary" : "binary_compressed")
      << "\n";
  const auto value = [&](std::size_t i, int f) {
    return f < 3 ? static_cast<float>(cloud.points[i][f]) : cloud.intensities[i];
  };
  std::string body;
  if (encoding == PcdEncoding::kAscii) {
    char buffer[64];
    for (std::size_t i = 0; i < n; ++i) {
      for (int f = 0; f < fields; ++f) {
        std::snprintf(buffer, sizeof(buffer), f + 1 < fields ? "%.9g " : "%.9g\n", static_cast<double>(value(i, f)));
        body += buffer;
      }
    }
  } else {
    std::string raw(n * static_cast<std::size_t>(fields) * 4, '\0');
    for (std::size_t i = 0; i < n; ++i) {
      for (int f = 0; f < fields; ++f) {
        const float v = value(i, f);
        // binary: one record per point; binary_compressed: one array per field.
        const std::size_t at = encoding == PcdEncoding::kBinary ? (i * fields + f) * 4 : (f * n + i) * 4;
        std::memcpy(raw.data() + at, &v, 4);
      }
    }
    if (encoding == PcdEncoding::kBinary) {
      body = std::move(raw);
    } else {
      std::string packed(raw.size() + raw.size() / 16 + 64, '\0');
      const unsigned size = raw.empty() ? 0
                                        : lzf_compress(raw.data(), static_cast<unsigned>(raw.size()), packed.data(),
                                                       static_cast<unsigned>(packed.size()));
      if (!raw.empty() && size == 0) throw Error(path + ": LZF compression failed");
      const std::uint32_t sizes[2] = {size, static_cast<std::uint32_t>(raw.size())};
      body.assign(reinterpret_cast<const char*>(sizes), 8);
      body.append(packed.data(), size);
    }
  }
  detail::write_whole_file(path, out.str(), body);
}

}  // namespace c3to::io
