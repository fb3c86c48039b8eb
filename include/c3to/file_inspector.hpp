#pragma once
// File inspectors: what a map or model file holds, for `c3to info`. A plugin whose backend has
// its own file format (an OctoMap .bt, a voxel map, a SIREN .pt) offers a class of kind
// `file_inspector` that reads such a file the way the backend does, with the backend's checks,
// and reports on it; the host picks the inspector by the file's extension and knows no format
// itself. The class is optional: a plugin without one still works everywhere else.
//
// A plugin source file offers one next to its field, e.g.
//
//   C3TO_PLUGIN("my_fields",
//               c3to::make_class<c3to::FieldSource, MyField>("my_field", "..."),
//               c3to::make_class<c3to::FileInspector, MyFileInspector>("my_field_file", "..."));
//
// where MyFileInspector takes no parameters (an empty `declare`).

#include "c3to/interface_kind.hpp"
#include "c3to/types.hpp"

#include <string>
#include <vector>

namespace c3to {

/// One line of a FileInfo: a name and its value with units, e.g. {"resolution", "0.1 m"}.
struct FileFact {
  std::string name;
  std::string value;
};

/// What a file holds.
struct FileInfo {
  std::string format;           ///< what kind of file it is, e.g. "OctoMap OcTree (binary .bt)"
  std::vector<FileFact> facts;  ///< in the order they are printed
  Aabb bounds;                  ///< the region the file's content covers; empty when it has none
};

/// What a `file_inspector` plugin class creates. Thread-safe: inspect() is const and keeps no
/// state between calls.
class FileInspector {
 public:
  virtual ~FileInspector() = default;
  /// The file extensions this inspector reads, lower case with the dot, e.g. {".bt", ".ot"}.
  virtual std::vector<std::string> extensions() const = 0;
  /// Reads `path` completely and says what it holds. Throws c3to::Error naming the file and
  /// what was expected for an unreadable, truncated, corrupt or foreign file; never crashes on
  /// one.
  virtual FileInfo inspect(const std::string& path) const = 0;
};

template <> struct InterfaceKind<FileInspector> { static constexpr const char* value = "file_inspector"; };

}  // namespace c3to
