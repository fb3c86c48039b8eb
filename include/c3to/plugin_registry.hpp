#pragma once
// The host side of the plugin interface: loads plugin shared objects, checks their ABI, and
// creates objects of their classes by name.

#include "c3to/plugin.hpp"

#include <memory>
#include <string>
#include <vector>

namespace c3to {

/// One class known to the registry.
struct ClassEntry {
  ClassInfo info;
  ParamSchema schema;
  std::string plugin_name;  ///< descriptor's plugin name, or "builtin"
  std::string file;         ///< the shared object, or "builtin"
};

/// Holds every loaded plugin. Plugins are never unloaded (objects they created may outlive any
/// scope the registry can see), so a registry is cheap to keep for the whole process.
class PluginRegistry {
 public:
  PluginRegistry() = default;
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  /// Loads one plugin file. Throws c3to::Error naming the file for: a missing or unreadable
  /// file, a dlopen failure (e.g. an undefined symbol), no c3to_plugin_descriptor symbol, an ABI
  /// version or build tag different from the host's, a malformed class table, and a class name
  /// already registered by another plugin (naming both files). Loading the same path twice is a
  /// no-op.
  void load_file(const std::string& path);
  /// Loads every `*.so` in `directory`, in name order, except file names already loaded from an
  /// earlier directory (earlier directories of a search path shadow later ones). A missing
  /// directory is skipped; any bad file is an error as in load_file().
  void load_directory(const std::string& directory);
  /// Loads the directories of `search_path()` in order.
  void load_search_path(const std::vector<std::string>& extra_directories = {});

  /// Registers classes compiled into the host (the framework's own cost terms).
  void add_builtin(const ClassInfo* classes, std::size_t count);

  /// The class named `name`, or null.
  const ClassEntry* find(const std::string& name) const;
  /// All classes, sorted by kind then name.
  std::vector<const ClassEntry*> classes() const;
  /// Names of the classes of one kind.
  std::vector<std::string> names_of_kind(const std::string& kind) const;
  /// Files loaded so far, in load order.
  const std::vector<std::string>& files() const { return files_; }

  /// Creates an object of class `name`, which must be of Interface's kind. `params` must have
  /// been validated against the class's schema. Throws c3to::Error for an unknown name (with a
  /// suggestion), a class of another kind, or a failing constructor.
  template <class Interface>
  std::unique_ptr<Interface> create(const std::string& name, const Params& params) const {
    return std::unique_ptr<Interface>(
        static_cast<Interface*>(create_raw(InterfaceKind<Interface>::value, name, params)));
  }

  /// The error text for an unknown class of `kind`, e.g. "unknown solver 'cerse'; did you mean 'ceres'? (known: ...)".
  std::string unknown_class_message(const std::string& kind, const std::string& name) const;

  /// The search path: `extra` (pipeline plugin_paths), then $C3TO_PLUGIN_PATH (colon-separated),
  /// then <directory of the running executable>/../lib/c3to/plugins (the build tree and an
  /// installed tree share this layout), then <install prefix>/lib/c3to/plugins.
  static std::vector<std::string> search_path(const std::vector<std::string>& extra = {});

 private:
  void* create_raw(const std::string& kind, const std::string& name, const Params& params) const;
  void add_class(const ClassInfo& info, const std::string& plugin_name, const std::string& file);

  std::vector<ClassEntry> entries_;
  std::vector<std::string> files_;
  std::vector<std::string> file_names_;
};

}  // namespace c3to
