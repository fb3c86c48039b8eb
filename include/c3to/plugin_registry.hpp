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
///
/// Two ways to fill it. load_file / load_directory / load_search_path dlopen every plugin now and
/// fail on the first bad one (`c3to plugins` checks everything this way). index_search_path reads
/// each plugin's manifest (`c3to_<name>.manifest`, written next to the `.so` at build time by
/// c3to_add_plugin from the plugin's descriptor) and dlopens a plugin only when one of its classes
/// is first looked up, so a pipeline loads only what it names; a plugin without a manifest is
/// loaded at once, and a broken plugin is a warning until one of its classes is asked for.
/// All methods are thread-safe.
class PluginRegistry {
 public:
  PluginRegistry();
  ~PluginRegistry();
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  /// Loads one plugin file. Throws c3to::Error naming the file for: a missing or unreadable
  /// file, a dlopen failure (e.g. an undefined symbol), no c3to_plugin_descriptor symbol, an ABI
  /// version or build tag different from the host's, a malformed class table, a class name
  /// already registered by another plugin (naming both files), and a manifest that does not
  /// match the descriptor. Loading the same path twice is a no-op.
  void load_file(const std::string& path);
  /// Loads every `*.so` in `directory`, in name order, except file names already seen in an
  /// earlier directory (earlier directories of a search path shadow later ones; a warning names
  /// both). A missing directory is skipped; any bad file is an error as in load_file().
  void load_directory(const std::string& directory);
  /// Loads the directories of `search_path(extra_directories)` in order, as load_directory().
  /// A missing directory among `extra_directories` is a warning.
  void load_search_path(const std::vector<std::string>& extra_directories = {});
  /// Indexes the directories of `search_path(extra_directories)` without loading plugins that
  /// have a manifest (see the class comment). Never throws for a bad plugin: it is logged as a
  /// warning and named by unknown_class_message(); find() of one of its classes throws.
  /// Directories already indexed or loaded are skipped.
  void index_search_path(const std::vector<std::string>& extra_directories = {});
  /// Loads every indexed plugin not loaded yet (`c3to plugins` checks everything this way);
  /// throws c3to::Error listing, one a line, every plugin that could not be loaded (now or when
  /// indexed) and every class claimed by two plugins. The plugins that loaded stay usable.
  void load_all();

  /// Registers classes compiled into the host (the framework's own cost terms).
  void add_builtin(const ClassInfo* classes, std::size_t count);

  /// The class named `name`, or null. Loads the indexed plugin providing it on first use; throws
  /// c3to::Error when that plugin cannot be loaded or two indexed plugins provide the name.
  const ClassEntry* find(const std::string& name) const;
  /// The loaded classes (call load_all() first for every class), sorted by kind then name.
  std::vector<const ClassEntry*> classes() const;
  /// Names of the classes of one kind, loaded or indexed.
  std::vector<std::string> names_of_kind(const std::string& kind) const;
  /// Files loaded so far, in load order.
  std::vector<std::string> files() const;

  /// Creates an object of class `name`, which must be of Interface's kind. `params` must have
  /// been validated against the class's schema; `context` is what the class may read beside them
  /// (CreationContext). Throws c3to::Error for an unknown name (with a suggestion), a class of
  /// another kind, or a failing constructor.
  template <class Interface>
  std::unique_ptr<Interface> create(const std::string& name, const Params& params,
                                    const CreationContext& context = {}) const {
    return std::unique_ptr<Interface>(
        static_cast<Interface*>(create_raw(InterfaceKind<Interface>::value, name, params, context)));
  }

  /// The error text for an unknown class of `kind`, e.g. "unknown solver 'cerse'; did you mean
  /// 'ceres'? (known: ...)", followed by the plugins that failed to load, if any.
  std::string unknown_class_message(const std::string& kind, const std::string& name) const;

  /// The search path: `extra` (pipeline plugin_paths), then $C3TO_PLUGIN_PATH (colon-separated),
  /// then <directory of the running executable>/../lib/c3to/plugins (the build tree and an
  /// installed tree share this layout), then <install prefix>/lib/c3to/plugins.
  static std::vector<std::string> search_path(const std::vector<std::string>& extra = {});

  /// The manifest file of a plugin file: `dir/c3to_x.so` -> `dir/c3to_x.manifest`.
  static std::string manifest_path(const std::string& plugin_file);
  /// Loads `plugin_file` (as load_file) and writes its manifest: the plugin name and every
  /// class's name and kind. c3to_add_plugin runs this after linking (`c3to plugins
  /// --write-manifest FILE`).
  static void write_manifest(const std::string& plugin_file);

 private:
  struct Impl;
  void* create_raw(const std::string& kind, const std::string& name, const Params& params,
                   const CreationContext& context) const;

  std::unique_ptr<Impl> impl_;
};

}  // namespace c3to
