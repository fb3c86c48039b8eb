#include "c3to/plugin_registry.hpp"

#include "api/yaml_read.hpp"
#include "c3to/cost_term.hpp"
#include "c3to/error.hpp"
#include "elf_check.hpp"

#include <dlfcn.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#ifndef C3TO_INSTALL_PLUGIN_DIR
#define C3TO_INSTALL_PLUGIN_DIR "/usr/local/lib/c3to/plugins"
#endif

namespace fs = std::filesystem;

namespace c3to {

namespace {

const PluginDescriptor& read_descriptor(void* handle, const std::string& path) {
  dlerror();
  void* symbol = dlsym(handle, C3TO_PLUGIN_ENTRY_SYMBOL);
  if (symbol == nullptr) {
    throw Error(path + ": not a c3to plugin: it does not export '" C3TO_PLUGIN_ENTRY_SYMBOL
                "' (define it with C3TO_PLUGIN(...))");
  }
  using EntryFunction = const PluginDescriptor* (*)();
  const PluginDescriptor* descriptor = reinterpret_cast<EntryFunction>(symbol)();
  if (descriptor == nullptr) throw Error(path + ": " C3TO_PLUGIN_ENTRY_SYMBOL "() returned null");
  // Only the first two members are read before the version is known to match.
  if (descriptor->abi_version != kPluginAbiVersion) {
    throw Error(path + ": plugin ABI version " + std::to_string(descriptor->abi_version) +
                " does not match the host's ABI version " + std::to_string(kPluginAbiVersion) +
                "; rebuild the plugin against this c3to (" + kVersion + ")");
  }
  if (descriptor->descriptor_size != sizeof(PluginDescriptor)) {
    throw Error(path + ": plugin descriptor size " + std::to_string(descriptor->descriptor_size) +
                " does not match the host's " + std::to_string(sizeof(PluginDescriptor)));
  }
  if (descriptor->build_tag == nullptr || std::strcmp(descriptor->build_tag, C3TO_BUILD_TAG) != 0) {
    throw Error(path + ": plugin was built with '" +
                std::string(descriptor->build_tag ? descriptor->build_tag : "(none)") +
                "' but the host with '" C3TO_BUILD_TAG "'; rebuild it with the same compiler settings");
  }
  if (descriptor->num_classes > 0 && descriptor->classes == nullptr) {
    throw Error(path + ": plugin descriptor lists " + std::to_string(descriptor->num_classes) + " classes but no table");
  }
  return *descriptor;
}

struct Provider {
  std::string file;  ///< absolute path of the shared object
  std::string plugin;
  std::string kind;
};

struct Manifest {
  std::string plugin;
  std::vector<std::pair<std::string, std::string>> classes;  ///< (name, kind) in descriptor order
};

Manifest read_manifest(const std::string& path) {
  const YAML::Node root = yaml::load_file(path);
  yaml::require_map(root, path, "");
  Manifest manifest;
  manifest.plugin = yaml::read_string(yaml::child(root, "plugin", path, "", true), path, "plugin");
  const YAML::Node classes = yaml::child(root, "classes", path, "", true);
  if (!classes.IsSequence()) throw Error(yaml::where(path, classes) + ": 'classes' must be a list");
  for (std::size_t i = 0; i < classes.size(); ++i) {
    const std::string here = "classes[" + std::to_string(i) + "]";
    yaml::require_map(classes[i], path, here);
    manifest.classes.emplace_back(yaml::read_string(yaml::child(classes[i], "name", path, here, true), path, here + ".name"),
                                  yaml::read_string(yaml::child(classes[i], "kind", path, here, true), path, here + ".kind"));
  }
  return manifest;
}

Manifest manifest_of(const PluginDescriptor& descriptor, const std::string& plugin_name) {
  Manifest manifest{plugin_name, {}};
  for (std::size_t i = 0; i < descriptor.num_classes; ++i) {
    manifest.classes.emplace_back(descriptor.classes[i].name, descriptor.classes[i].kind);
  }
  return manifest;
}

std::string describe(const Manifest& m) {
  std::string text = "plugin '" + m.plugin + "' with";
  for (const auto& [name, kind] : m.classes) text += " " + kind + " " + name;
  return text;
}

std::string absolute_text(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::absolute(path, ec);
  return (ec ? fs::path(path) : p).lexically_normal().string();
}

}  // namespace

struct PluginRegistry::Impl {
  std::recursive_mutex mutex;
  std::deque<ClassEntry> entries;               // stable addresses: find() hands out pointers
  std::vector<std::string> files;               // loaded, in load order
  std::map<std::string, std::string> file_names;  // file name -> the path that claimed it first
  std::set<std::string> directories;            // visited (canonical)
  std::map<std::string, Manifest> pending;      // indexed, not loaded: file -> its manifest
  std::map<std::string, std::vector<Provider>> providers;  // class name -> every file claiming it
  std::map<std::string, std::string> duplicates;           // class name -> the error text
  std::vector<std::string> problems;                       // plugins skipped by index_search_path

  const ClassEntry* loaded(const std::string& name) const {
    for (const auto& entry : entries) {
      if (name == entry.info.name) return &entry;
    }
    return nullptr;
  }

  // Records that `file` claims class `name`; a second file is a duplicate (an error once used).
  void claim(const std::string& name, const std::string& kind, const std::string& plugin, const std::string& file) {
    std::vector<Provider>& list = providers[name];
    for (const Provider& p : list) {
      if (p.file == file) return;
      duplicates[name] = "class '" + name + "' is provided by both " + p.file + " (plugin '" + p.plugin + "') and " +
                         file + " (plugin '" + plugin + "'); class names must be unique: remove one of them "
                         "from the plugin search path";
    }
    list.push_back({file, plugin, kind});
  }

  void add_class(const ClassInfo& info, const std::string& plugin_name, const std::string& file) {
    ClassEntry entry{info, {}, plugin_name, file};
    try {
      info.declare(entry.schema);
    } catch (const std::exception& e) {
      throw Error(file + ": class '" + info.name + "' failed to declare its parameters: " + e.what());
    }
    if (std::string(info.kind) == InterfaceKind<CostTerm>::value) {
      // The pipeline host reads these keys of a cost entry itself; a parameter so named could
      // never be set.
      for (const char* reserved : {"term", "weight", "constraint"}) {
        if (entry.schema.find(reserved) != nullptr) {
          throw Error(file + ": cost term '" + info.name + "' declares a parameter '" + reserved +
                      "', a key the pipeline reserves (term, weight, constraint); rename it");
        }
      }
    }
    entries.push_back(std::move(entry));
  }

  void load(const std::string& path_text) {
    const std::string path_string = absolute_text(path_text);
    if (std::find(files.begin(), files.end(), path_string) != files.end()) return;
    std::error_code ec;
    if (!fs::is_regular_file(path_string, ec)) throw Error(path_text + ": plugin file does not exist");
    // dlopen maps the file's segments as its headers say; one that runs past the end of a
    // truncated file is a SIGBUS inside the dynamic loader, so such a file is refused here.
    if (const std::string problem = elf::load_problem(path_string); !problem.empty()) {
      throw Error(path_text + ": cannot load plugin: " + problem);
    }

    void* handle = dlopen(path_string.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = dlerror();
      throw Error(path_text + ": cannot load plugin: " + std::string(why ? why : "unknown dlopen error"));
    }
    // From here on the handle is deliberately never closed: see the class comment.
    const PluginDescriptor& descriptor = read_descriptor(handle, path_text);
    const std::string plugin_name =
        descriptor.plugin_name ? descriptor.plugin_name : fs::path(path_string).stem().string();

    // Validate the whole table before registering any class, so that a bad plugin adds nothing.
    std::vector<std::string> names;
    for (std::size_t i = 0; i < descriptor.num_classes; ++i) {
      const ClassInfo& info = descriptor.classes[i];
      if (!info.kind || !info.name || !info.declare || !info.create) {
        throw Error(path_text + ": class " + std::to_string(i) + " of plugin '" + plugin_name + "' is incomplete");
      }
      if (std::find(names.begin(), names.end(), info.name) != names.end()) {
        throw Error(path_text + ": class '" + info.name + "' appears twice in plugin '" + plugin_name + "'");
      }
      names.push_back(info.name);
      if (const ClassEntry* existing = loaded(info.name)) {
        claim(info.name, info.kind, plugin_name, path_string);
        throw Error("class '" + std::string(info.name) + "' is provided by both " + existing->file + " (plugin '" +
                    existing->plugin_name + "') and " + path_string + " (plugin '" + plugin_name +
                    "'); class names must be unique");
      }
    }
    if (const auto it = pending.find(path_string); it != pending.end()) {
      const Manifest actual = manifest_of(descriptor, plugin_name);
      if (actual.plugin != it->second.plugin || actual.classes != it->second.classes) {
        throw Error(path_text + ": its manifest " + manifest_path(path_string) + " lists " + describe(it->second) +
                    " but the plugin provides " + describe(actual) +
                    "; the manifest is stale: rebuild the plugin (c3to_add_plugin rewrites it)");
      }
    }
    for (std::size_t i = 0; i < descriptor.num_classes; ++i) add_class(descriptor.classes[i], plugin_name, path_string);
    for (std::size_t i = 0; i < descriptor.num_classes; ++i) {
      claim(descriptor.classes[i].name, descriptor.classes[i].kind, plugin_name, path_string);
    }
    pending.erase(path_string);
    files.push_back(path_string);
    spdlog::debug("loaded plugin '{}' from {} ({} classes)", plugin_name, path_string, descriptor.num_classes);
  }

  // One directory of a search path. `lazy`: index plugins with a manifest, turn failures into
  // warnings. `named`: the user named this directory, so its absence is worth a warning. A path
  // that is a file is always one (from --plugin-path, plugin_paths or C3TO_PLUGIN_PATH): someone
  // named a plugin where the search path takes the directory that holds it.
  void visit(const std::string& directory, bool lazy, bool named) {
    std::error_code ec;
    if (!fs::is_directory(directory, ec)) {
      if (fs::exists(directory, ec)) {
        spdlog::warn("plugin path {} is a file, expected a directory (the search path lists directories of plugins); "
                     "skipped", directory);
      } else if (named) {
        spdlog::warn("plugin directory {} does not exist; skipped", directory);
      } else {
        spdlog::debug("plugin directory {} does not exist; skipped", directory);
      }
      return;
    }
    const std::string canonical = fs::weakly_canonical(directory, ec).string();
    if (!directories.insert(ec ? directory : canonical).second) return;
    std::vector<fs::path> candidates;
    for (const auto& entry : fs::directory_iterator(directory, ec)) {
      if (entry.path().extension() == ".so") candidates.push_back(entry.path());
    }
    std::sort(candidates.begin(), candidates.end());
    for (const auto& candidate : candidates) {
      const std::string file = absolute_text(candidate.string());
      const auto [seen, first] = file_names.emplace(candidate.filename().string(), file);
      if (!first) {
        if (seen->second != file) {
          spdlog::warn("plugin {} is shadowed by {}, found earlier in the search path; skipped", file, seen->second);
        }
        continue;
      }
      const std::string manifest_file = manifest_path(file);
      if (fs::is_regular_file(manifest_file, ec)) {
        try {
          const Manifest manifest = read_manifest(manifest_file);
          pending[file] = manifest;
          for (const auto& [name, kind] : manifest.classes) claim(name, kind, manifest.plugin, file);
          if (lazy) continue;
        } catch (const Error& e) {
          if (!lazy) throw;
          spdlog::warn("{}; loading the plugin to read its classes instead", e.what());
        }
      }
      if (!lazy) {
        load(file);
        continue;
      }
      try {
        load(file);
      } catch (const Error& e) {
        problems.push_back(e.what());
        spdlog::warn("plugin skipped: {}", e.what());
      }
    }
    if (lazy) {
      for (const auto& [name, message] : duplicates) spdlog::warn("{}", message);
    }
  }
};

PluginRegistry::PluginRegistry() : impl_(std::make_unique<Impl>()) {}
PluginRegistry::~PluginRegistry() = default;

void PluginRegistry::load_file(const std::string& path) {
  std::lock_guard<std::recursive_mutex> lock(impl_->mutex);
  impl_->load(path);
}

void PluginRegistry::load_directory(const std::string& directory) {
  std::lock_guard<std::recursive_mutex> lock(impl_->mutex);
  impl_->visit(directory, false, false);
}

void PluginRegistry::load_search_path(const std::vector<std::string>& extra_directories) {
  std::lock_guard<std::recursive_mutex> lock(impl_->mutex);
  const std::vector<std::string> path = search_path(extra_directories);
  for (std::size_t i = 0; i < path.size(); ++i) impl_->visit(path[i], false, i < extra_directories.size());
}

void PluginRegistry::index_search_path(const std::vector<std::string>& extra_directories) {
  std::lock_guard<std::recursive_mutex> lock(impl_->mutex);
  const std::vector<std::string> path = search_path(extra_directories);
  for (std::size_t i = 0; i < path.size(); ++i) impl_->visit(path[i], true, i < extra_directories.size());
}

void PluginRegistry::load_all() {
  std::lock_guard<std::recursive_mutex> lock(impl_->mutex);
  std::vector<std::string> failures = impl_->problems;  // those indexing could not load
  std::vector<std::string> pending;
  for (const auto& [file, manifest] : impl_->pending) pending.push_back(file);
  for (const std::string& file : pending) {
    try {
      impl_->load(file);
    } catch (const Error& e) {
      failures.push_back(e.what());
    }
  }
  for (const auto& [name, message] : impl_->duplicates) failures.push_back(message);
  if (failures.empty()) return;
  std::string text = std::to_string(failures.size()) + (failures.size() == 1 ? " plugin problem" : " plugin problems");
  for (const std::string& f : failures) text += "\n  " + f;
  throw Error(text);
}

void PluginRegistry::add_builtin(const ClassInfo* classes, std::size_t count) {
  std::lock_guard<std::recursive_mutex> lock(impl_->mutex);
  for (std::size_t i = 0; i < count; ++i) {
    if (const ClassEntry* existing = impl_->loaded(classes[i].name)) {
      throw Error(std::string("builtin class '") + classes[i].name + "' clashes with " + existing->file);
    }
    impl_->add_class(classes[i], "builtin", "builtin");
    impl_->claim(classes[i].name, classes[i].kind, "builtin", "builtin");
  }
}

const ClassEntry* PluginRegistry::find(const std::string& name) const {
  std::lock_guard<std::recursive_mutex> lock(impl_->mutex);
  if (const auto dup = impl_->duplicates.find(name); dup != impl_->duplicates.end()) throw Error(dup->second);
  if (const ClassEntry* entry = impl_->loaded(name)) return entry;
  const auto providers = impl_->providers.find(name);
  if (providers == impl_->providers.end()) return nullptr;
  impl_->load(providers->second.front().file);
  return impl_->loaded(name);
}

std::vector<const ClassEntry*> PluginRegistry::classes() const {
  std::lock_guard<std::recursive_mutex> lock(impl_->mutex);
  std::vector<const ClassEntry*> all;
  for (const auto& entry : impl_->entries) all.push_back(&entry);
  std::sort(all.begin(), all.end(), [](const ClassEntry* a, const ClassEntry* b) {
    const int kind = std::strcmp(a->info.kind, b->info.kind);
    return kind != 0 ? kind < 0 : std::strcmp(a->info.name, b->info.name) < 0;
  });
  return all;
}

std::vector<std::string> PluginRegistry::names_of_kind(const std::string& kind) const {
  std::lock_guard<std::recursive_mutex> lock(impl_->mutex);
  std::vector<std::string> names;
  for (const auto& [name, providers] : impl_->providers) {
    if (kind == providers.front().kind) names.push_back(name);
  }
  return names;  // std::map: already sorted
}

std::vector<std::string> PluginRegistry::files() const {
  std::lock_guard<std::recursive_mutex> lock(impl_->mutex);
  return impl_->files;
}

std::string PluginRegistry::unknown_class_message(const std::string& kind, const std::string& name) const {
  const std::vector<std::string> names = names_of_kind(kind);
  std::string message = "unknown " + kind + " '" + name + "'";
  const std::string suggestion = closest_name(name, names);
  if (!suggestion.empty()) message += "; did you mean '" + suggestion + "'?";
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  message += known.empty() ? " (no " + kind + " class is loaded; check the plugin search path)" : " (known: " + known + ")";
  std::lock_guard<std::recursive_mutex> lock(impl_->mutex);
  for (const std::string& problem : impl_->problems) message += "; a plugin that could not be loaded: " + problem;
  return message;
}

void* PluginRegistry::create_raw(const std::string& kind, const std::string& name, const Params& params,
                                 const CreationContext& context) const {
  const ClassEntry* entry = find(name);
  if (entry == nullptr) throw Error(unknown_class_message(kind, name));
  if (kind != entry->info.kind) {
    throw Error("class '" + name + "' is a " + entry->info.kind + ", not a " + kind);
  }
  return entry->info.create(params, context);
}

std::string PluginRegistry::manifest_path(const std::string& plugin_file) {
  return fs::path(plugin_file).replace_extension(".manifest").string();
}

void PluginRegistry::write_manifest(const std::string& plugin_file) {
  PluginRegistry registry;
  registry.load_file(plugin_file);
  const std::string file = absolute_text(plugin_file);
  std::string plugin;
  std::string text = "# c3to plugin manifest of " + fs::path(file).filename().string() +
                     ", written from its descriptor when it was built.\n"
                     "# c3to reads it to know the plugin's classes without loading it, and checks it at load.\n";
  std::string classes;
  for (const ClassEntry& entry : registry.impl_->entries) {
    plugin = entry.plugin_name;
    classes += "  - {name: " + std::string(entry.info.name) + ", kind: " + entry.info.kind + "}\n";
  }
  if (plugin.empty()) plugin = fs::path(file).stem().string();
  text += "plugin: " + plugin + "\nclasses:\n" + (classes.empty() ? "  []\n" : classes);
  if (classes.empty()) text.replace(text.find("classes:\n  []"), 13, "classes: []");
  const std::string target = manifest_path(file);
  const std::string temporary = target + ".tmp";
  {
    std::ofstream out(temporary);
    out << text;
    if (!out) throw Error(temporary + ": cannot write the plugin manifest");
  }
  std::error_code ec;
  fs::rename(temporary, target, ec);
  if (ec) throw Error(target + ": cannot write the plugin manifest: " + ec.message());
}

std::vector<std::string> PluginRegistry::search_path(const std::vector<std::string>& extra) {
  std::vector<std::string> path = extra;
  if (const char* env = std::getenv("C3TO_PLUGIN_PATH")) {
    std::stringstream list(env);
    std::string item;
    while (std::getline(list, item, ':')) {
      if (!item.empty()) path.push_back(item);
    }
  }
  std::error_code ec;
  const fs::path executable = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) path.push_back((executable.parent_path().parent_path() / "lib" / "c3to" / "plugins").string());
  path.push_back(C3TO_INSTALL_PLUGIN_DIR);
  return path;
}

}  // namespace c3to
