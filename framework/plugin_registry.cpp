#include "c3to/plugin_registry.hpp"

#include "c3to/error.hpp"

#include <dlfcn.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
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

}  // namespace

void PluginRegistry::load_file(const std::string& path_text) {
  std::error_code ec;
  const fs::path path = fs::absolute(path_text, ec);
  const std::string path_string = path.string();
  if (std::find(files_.begin(), files_.end(), path_string) != files_.end()) return;
  if (!fs::is_regular_file(path, ec)) throw Error(path_text + ": plugin file does not exist");

  void* handle = dlopen(path_string.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw Error(path_text + ": cannot load plugin: " + std::string(why ? why : "unknown dlopen error"));
  }
  // From here on the handle is deliberately never closed: see the class comment.
  const PluginDescriptor& descriptor = read_descriptor(handle, path_text);
  const std::string plugin_name = descriptor.plugin_name ? descriptor.plugin_name : path.stem().string();

  // Validate the whole table before registering any class, so that a bad plugin adds nothing.
  std::vector<std::string> names;
  for (std::size_t i = 0; i < descriptor.num_classes; ++i) {
    const ClassInfo& info = descriptor.classes[i];
    if (!info.kind || !info.name || !info.declare || !info.create) {
      throw Error(path_text + ": class " + std::to_string(i) + " of plugin '" + plugin_name + "' is incomplete");
    }
    if (const ClassEntry* existing = find(info.name)) {
      throw Error(path_text + ": class '" + info.name + "' is already provided by " + existing->file +
                  " (plugin '" + existing->plugin_name + "'); class names must be unique");
    }
    if (std::find(names.begin(), names.end(), info.name) != names.end()) {
      throw Error(path_text + ": class '" + info.name + "' appears twice in plugin '" + plugin_name + "'");
    }
    names.push_back(info.name);
  }
  for (std::size_t i = 0; i < descriptor.num_classes; ++i) add_class(descriptor.classes[i], plugin_name, path_text);
  files_.push_back(path_string);
  file_names_.push_back(path.filename().string());
  spdlog::debug("loaded plugin '{}' from {} ({} classes)", plugin_name, path_string, descriptor.num_classes);
}

void PluginRegistry::add_class(const ClassInfo& info, const std::string& plugin_name, const std::string& file) {
  ClassEntry entry{info, {}, plugin_name, file};
  try {
    info.declare(entry.schema);
  } catch (const std::exception& e) {
    throw Error(file + ": class '" + info.name + "' failed to declare its parameters: " + e.what());
  }
  entries_.push_back(std::move(entry));
}

void PluginRegistry::load_directory(const std::string& directory) {
  std::error_code ec;
  if (!fs::is_directory(directory, ec)) {
    spdlog::debug("plugin directory {} does not exist; skipped", directory);
    return;
  }
  std::vector<fs::path> candidates;
  for (const auto& entry : fs::directory_iterator(directory, ec)) {
    if (entry.path().extension() == ".so") candidates.push_back(entry.path());
  }
  std::sort(candidates.begin(), candidates.end());
  for (const auto& candidate : candidates) {
    const std::string name = candidate.filename().string();
    if (std::find(file_names_.begin(), file_names_.end(), name) != file_names_.end()) {
      spdlog::debug("{} is shadowed by a plugin of the same name loaded earlier", candidate.string());
      continue;
    }
    load_file(candidate.string());
  }
}

void PluginRegistry::load_search_path(const std::vector<std::string>& extra_directories) {
  for (const auto& directory : search_path(extra_directories)) load_directory(directory);
}

void PluginRegistry::add_builtin(const ClassInfo* classes, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    if (const ClassEntry* existing = find(classes[i].name)) {
      throw Error(std::string("builtin class '") + classes[i].name + "' clashes with " + existing->file);
    }
    add_class(classes[i], "builtin", "builtin");
  }
}

const ClassEntry* PluginRegistry::find(const std::string& name) const {
  for (const auto& entry : entries_) {
    if (name == entry.info.name) return &entry;
  }
  return nullptr;
}

std::vector<const ClassEntry*> PluginRegistry::classes() const {
  std::vector<const ClassEntry*> all;
  for (const auto& entry : entries_) all.push_back(&entry);
  std::sort(all.begin(), all.end(), [](const ClassEntry* a, const ClassEntry* b) {
    const int kind = std::strcmp(a->info.kind, b->info.kind);
    return kind != 0 ? kind < 0 : std::strcmp(a->info.name, b->info.name) < 0;
  });
  return all;
}

std::vector<std::string> PluginRegistry::names_of_kind(const std::string& kind) const {
  std::vector<std::string> names;
  for (const auto& entry : entries_) {
    if (kind == entry.info.kind) names.emplace_back(entry.info.name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string PluginRegistry::unknown_class_message(const std::string& kind, const std::string& name) const {
  const std::vector<std::string> names = names_of_kind(kind);
  std::string message = "unknown " + kind + " '" + name + "'";
  const std::string suggestion = closest_name(name, names);
  if (!suggestion.empty()) message += "; did you mean '" + suggestion + "'?";
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  message += known.empty() ? " (no " + kind + " class is loaded; check the plugin search path)" : " (known: " + known + ")";
  return message;
}

void* PluginRegistry::create_raw(const std::string& kind, const std::string& name, const Params& params) const {
  const ClassEntry* entry = find(name);
  if (entry == nullptr) throw Error(unknown_class_message(kind, name));
  if (kind != entry->info.kind) {
    throw Error("class '" + name + "' is a " + entry->info.kind + ", not a " + kind);
  }
  return entry->info.create(params);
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
