// PLY (Stanford polygon format): the `vertex` element's x, y, z and optional intensity, from
// ascii, binary_little_endian or binary_big_endian data. Elements before `vertex` are skipped;
// everything after it (faces) is ignored.

#include "c3to/error.hpp"
#include "c3to/io.hpp"
#include "record_fields.hpp"
#include "text_scan.hpp"
#include "write_helpers.hpp"

#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

namespace c3to::io {
namespace {

using detail::quoted;
using detail::ScalarKind;

struct PlyType {
  ScalarKind kind = ScalarKind::kFloat;
  int size = 4;
};

bool parse_type(std::string_view name, PlyType& type) {
  struct Entry { const char* a; const char* b; ScalarKind kind; int size; };
  static const Entry entries[] = {
      {"char", "int8", ScalarKind::kSigned, 1},    {"uchar", "uint8", ScalarKind::kUnsigned, 1},
      {"short", "int16", ScalarKind::kSigned, 2},  {"ushort", "uint16", ScalarKind::kUnsigned, 2},
      {"int", "int32", ScalarKind::kSigned, 4},    {"uint", "uint32", ScalarKind::kUnsigned, 4},
      {"float", "float32", ScalarKind::kFloat, 4}, {"double", "float64", ScalarKind::kFloat, 8}};
  for (const Entry& e : entries) {
    if (name == e.a || name == e.b) {
      type = PlyType{e.kind, e.size};
      return true;
    }
  }
  return false;
}

struct PlyProperty {
  std::string name;
  PlyType type;
  bool is_list = false;
  PlyType count_type;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

enum class PlyFormat { kAscii, kLittle, kBig };

class PlyParser {
 public:
  PlyParser(std::string_view bytes, const std::string& origin) : bytes_(bytes), origin_(origin), lines_(bytes) {}

  PointCloud parse() {
    read_header();
    for (const PlyElement& element : elements_) {
      if (element.name == "vertex") return read_vertices(element);
      skip_element(element);
    }
    fail("PLY header has no 'element vertex'");
  }

 private:
  [[noreturn]] void fail_line(const std::string& message) const {
    throw Error(detail::at_line(origin_, lines_.line_number()) + ": " + message);
  }
  [[noreturn]] void fail(const std::string& message) const { throw Error(origin_ + ": " + message); }

  void read_header() {
    std::string_view line;
    if (!lines_.next(line) || detail::trim(line) != "ply") fail("not a PLY file (the first line must be 'ply')");
    std::vector<std::string_view> t;
    bool have_format = false;
    while (true) {
      if (!lines_.next(line)) fail("PLY header ends before 'end_header'");
      detail::split(line, false, t);
      if (t.empty()) continue;
      if (t[0] == "comment" || t[0] == "obj_info") continue;
      if (t[0] == "end_header") break;
      if (t[0] == "format") {
        if (t.size() != 3) fail_line("'format' needs a format and a version, e.g. 'format ascii 1.0'");
        if (t[1] == "ascii") format_ = PlyFormat::kAscii;
        else if (t[1] == "binary_little_endian") format_ = PlyFormat::kLittle;
        else if (t[1] == "binary_big_endian") format_ = PlyFormat::kBig;
        else fail_line("unknown PLY format " + quoted(t[1]) + " (expected ascii, binary_little_endian or binary_big_endian)");
        have_format = true;
      } else if (t[0] == "element") {
        if (t.size() != 3) fail_line("'element " + std::string(t.size() > 1 ? t[1] : "") + "' needs a name and a count");
        PlyElement element;
        element.name = std::string(t[1]);
        if (!detail::parse_uint64(t[2], element.count)) {
          fail_line("count of element '" + element.name + "' must be a non-negative integer, found " + quoted(t[2]));
        }
        elements_.push_back(element);
      } else if (t[0] == "property") {
        if (elements_.empty()) fail_line("'property' before any 'element'");
        PlyProperty p;
        if (t.size() == 5 && t[1] == "list") {
          p.is_list = true;
          if (!parse_type(t[2], p.count_type) || p.count_type.kind == ScalarKind::kFloat) {
            fail_line("list count type must be an integer type, found " + quoted(t[2]));
          }
          if (!parse_type(t[3], p.type)) fail_line("unknown PLY type " + quoted(t[3]));
          p.name = std::string(t[4]);
        } else if (t.size() == 3) {
          if (!parse_type(t[1], p.type)) fail_line("unknown PLY type " + quoted(t[1]));
          p.name = std::string(t[2]);
        } else {
          fail_line("'property' needs a type and a name (or 'list', two types and a name)");
        }
        elements_.back().properties.push_back(p);
      } else {
        fail_line("unknown PLY header line starting with " + quoted(t[0]));
      }
    }
    if (!have_format) fail("PLY header has no 'format' line");
    data_ = lines_.offset();
  }

  // Binary reading: every read checks the bytes left.
  double take(const PlyType& type) {
    if (bytes_.size() - data_ < static_cast<std::size_t>(type.size)) {
      fail("PLY binary data ends early (truncated file, or the header's counts do not match the data)");
    }
    const double v = detail::read_scalar(bytes_.data() + data_, type.kind, type.size, format_ == PlyFormat::kBig);
    data_ += static_cast<std::size_t>(type.size);
    return v;
  }

  void skip_binary_property(const PlyProperty& p) {
    if (!p.is_list) {
      take(p.type);
      return;
    }
    const double n = take(p.count_type);
    if (n < 0) fail("PLY list property '" + p.name + "' has a negative length");
    const double bytes = n * p.type.size;
    if (bytes > static_cast<double>(bytes_.size() - data_)) fail("PLY binary data ends early inside list '" + p.name + "'");
    data_ += static_cast<std::size_t>(bytes);
  }

  void skip_element(const PlyElement& element) {
    if (format_ == PlyFormat::kAscii) {
      detail::LineReader lines(bytes_.substr(data_));
      std::string_view line;
      for (std::uint64_t i = 0; i < element.count; ++i) {
        if (!lines.next(line)) fail("PLY data ends inside element '" + element.name + "'");
      }
      data_ += lines.offset();
      ascii_line_ += element.count;
      return;
    }
    // An element without properties holds no bytes, however large its declared count.
    if (element.properties.empty()) return;
    for (std::uint64_t i = 0; i < element.count; ++i) {
      for (const PlyProperty& p : element.properties) skip_binary_property(p);
    }
  }

  PointCloud read_vertices(const PlyElement& element) {
    int index[4] = {-1, -1, -1, -1};  // x, y, z, intensity
    for (std::size_t i = 0; i < element.properties.size(); ++i) {
      const PlyProperty& p = element.properties[i];
      const char* names[4] = {"x", "y", "z", "intensity"};
      for (int k = 0; k < 4; ++k) {
        if (p.name != names[k]) continue;
        if (p.is_list) fail("PLY vertex property '" + p.name + "' must not be a list");
        index[k] = static_cast<int>(i);
      }
    }
    if (index[0] < 0 || index[1] < 0 || index[2] < 0) fail("PLY element 'vertex' must have properties x, y and z");
    PointCloud cloud;
    // Every vertex takes at least one byte, so a larger count is corrupt: refuse before reserving.
    if (element.count > bytes_.size() - data_) {
      fail("PLY header declares " + std::to_string(element.count) + " vertices but only " +
           std::to_string(bytes_.size() - data_) + " bytes of data follow");
    }
    cloud.points.reserve(element.count);
    if (index[3] >= 0) cloud.intensities.reserve(element.count);
    std::vector<double> values(element.properties.size());
    std::vector<std::string_view> t;
    detail::LineReader lines(bytes_.substr(data_));
    for (std::uint64_t v = 0; v < element.count; ++v) {
      if (format_ == PlyFormat::kAscii) {
        std::string_view line;
        if (!lines.next(line)) {
          fail("PLY data ends after " + std::to_string(v) + " of the header's " + std::to_string(element.count) + " vertices");
        }
        const std::string where = detail::at_line(origin_, lines_.line_number() + ascii_line_ + lines.line_number());
        detail::split(line, false, t);
        std::size_t token = 0;
        for (std::size_t i = 0; i < element.properties.size(); ++i) {
          const PlyProperty& p = element.properties[i];
          std::size_t n = 1;
          if (p.is_list) {
            double count = 0;
            if (token >= t.size() || !detail::parse_double(t[token], count) || !(count >= 0 && count <= t.size())) {
              throw Error(where + ": bad length of list '" + p.name + "'");
            }
            ++token;
            n = static_cast<std::size_t>(count);
          }
          for (std::size_t k = 0; k < n; ++k, ++token) {
            if (token >= t.size()) throw Error(where + ": vertex line has too few values (property '" + p.name + "' missing)");
            if (!detail::parse_double(t[token], values[i])) {
              throw Error(where + ": property '" + p.name + "' is not a number: " + quoted(t[token]));
            }
            // The declared type holds the value: a float32 property is a float32 however it is printed.
            if (p.type.kind == ScalarKind::kFloat && p.type.size == 4) values[i] = static_cast<float>(values[i]);
          }
        }
        if (token != t.size()) {
          throw Error(where + ": vertex line has " + std::to_string(t.size()) + " values, the header's properties need " +
                      std::to_string(token));
        }
      } else {
        for (std::size_t i = 0; i < element.properties.size(); ++i) {
          const PlyProperty& p = element.properties[i];
          if (p.is_list) skip_binary_property(p);
          else values[i] = take(p.type);
        }
      }
      cloud.points.emplace_back(values[static_cast<std::size_t>(index[0])], values[static_cast<std::size_t>(index[1])],
                                values[static_cast<std::size_t>(index[2])]);
      if (index[3] >= 0) cloud.intensities.push_back(static_cast<float>(values[static_cast<std::size_t>(index[3])]));
    }
    return cloud;
  }

  std::string_view bytes_;
  const std::string& origin_;
  detail::LineReader lines_;
  std::vector<PlyElement> elements_;
  PlyFormat format_ = PlyFormat::kAscii;
  std::size_t data_ = 0;        ///< offset of the next unread data byte
  std::uint64_t ascii_line_ = 0;  ///< data lines skipped before the vertex element
};

}  // namespace

PointCloud parse_ply(std::string_view bytes, const std::string& origin) { return PlyParser(bytes, origin).parse(); }

void write_ply(const std::string& path, const PointCloud& cloud, PlyEncoding encoding) {
  const bool with_intensity = detail::has_intensities(path, cloud);
  const int fields = with_intensity ? 4 : 3;
  std::ostringstream out;
  out << "ply\nformat "
      << (encoding == PlyEncoding::kAscii ? "ascii"
          : encoding == PlyEncoding::kBinaryLittleEndian ? "binary_little_endian" : "binary_big_endian")
      << " 1.0\ncomment written by c3to\nelement vertex " << cloud.size()
      << "\nproperty float x\nproperty float y\nproperty float z\n"
      << (with_intensity ? "property float intensity\n" : "") << "end_header\n";
  std::string body;
  char buffer[64];
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    for (int f = 0; f < fields; ++f) {
      const float v = f < 3 ? static_cast<float>(cloud.points[i][f]) : cloud.intensities[i];
      if (encoding == PlyEncoding::kAscii) {
        std::snprintf(buffer, sizeof(buffer), f + 1 < fields ? "%.9g " : "%.9g\n", static_cast<double>(v));
        body += buffer;
      } else {
        char b[4];
        std::memcpy(b, &v, 4);
        if (encoding == PlyEncoding::kBinaryBigEndian) {
          std::swap(b[0], b[3]);
          std::swap(b[1], b[2]);
        }
        body.append(b, 4);
      }
    }
  }
  detail::write_whole_file(path, out.str(), body);
}

}  // namespace c3to::io
