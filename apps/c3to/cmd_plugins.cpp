// `c3to plugins`: every loaded plugin class with its kind and parameters (a reference).

#include "commands.hpp"

#include "c3to/builtin.hpp"
#include "c3to/plugin_registry.hpp"

#include <nlohmann/json.hpp>

#include <iostream>
#include <sstream>

namespace c3to::app {

namespace {

std::string value_text(const ParamValue& value) {
  std::ostringstream s;
  std::visit(
      [&s](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) {
          s << (v ? "true" : "false");
        } else if constexpr (std::is_same_v<T, std::string>) {
          s << '"' << v << '"';
        } else if constexpr (std::is_same_v<T, std::vector<double>>) {
          s << '[';
          for (std::size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
          s << ']';
        } else {
          s << v;
        }
      },
      value);
  return s.str();
}

nlohmann::json value_json(const ParamValue& value) {
  return std::visit([](const auto& v) { return nlohmann::json(v); }, value);
}

void print_text(const PluginRegistry& registry) {
  std::string kind;
  for (const ClassEntry* entry : registry.classes()) {
    if (kind != entry->info.kind) {
      kind = entry->info.kind;
      std::cout << "\n[" << kind << "]\n";
    }
    std::cout << "  " << entry->info.name << "  (plugin " << entry->plugin_name << ", " << entry->file << ")\n"
              << "    " << (entry->info.summary ? entry->info.summary : "") << "\n";
    for (const ParamSpec& spec : entry->schema.specs()) {
      std::cout << "    - " << spec.name << ": " << to_string(spec.type) << " = " << value_text(spec.default_value)
                << "  (" << spec.expectation() << ")\n"
                << "        " << spec.doc << "\n";
    }
  }
}

nlohmann::json to_json(const PluginRegistry& registry) {
  nlohmann::json classes = nlohmann::json::array();
  for (const ClassEntry* entry : registry.classes()) {
    nlohmann::json params = nlohmann::json::array();
    for (const ParamSpec& spec : entry->schema.specs()) {
      nlohmann::json p = {{"name", spec.name},
                          {"type", to_string(spec.type)},
                          {"default", value_json(spec.default_value)},
                          {"expected", spec.expectation()},
                          {"doc", spec.doc}};
      if (spec.min_value) p["min"] = *spec.min_value;
      if (spec.max_value) p["max"] = *spec.max_value;
      if (!spec.choices.empty()) p["choices"] = spec.choices;
      params.push_back(p);
    }
    classes.push_back({{"kind", entry->info.kind},
                       {"name", entry->info.name},
                       {"summary", entry->info.summary ? entry->info.summary : ""},
                       {"plugin", entry->plugin_name},
                       {"file", entry->file},
                       {"parameters", params}});
  }
  return {{"plugin_files", registry.files()}, {"classes", classes}};
}

}  // namespace

Command add_plugins_command(CLI::App& app, const GlobalOptions& options) {
  auto* cmd = app.add_subcommand("plugins", "List every plugin class, its kind and its parameters");
  auto json = std::make_shared<bool>(false);
  auto manifest_of = std::make_shared<std::string>();
  cmd->add_flag("--json", *json, "print JSON instead of text");
  cmd->add_option("--write-manifest", *manifest_of,
                  "load only this plugin file, check it, and write its manifest next to it (c3to_add_plugin runs this)");
  return [&options, json, manifest_of]() {
    if (!manifest_of->empty()) {
      PluginRegistry::write_manifest(*manifest_of);
      return kOk;
    }
    PluginRegistry registry;
    registry.load_search_path(options.plugin_paths);
    register_builtin_classes(registry);
    if (*json) {
      std::cout << to_json(registry).dump(2) << "\n";
    } else {
      std::cout << "plugin search path:\n";
      for (const auto& dir : PluginRegistry::search_path(options.plugin_paths)) std::cout << "  " << dir << "\n";
      print_text(registry);
    }
    return kOk;
  };
}

}  // namespace c3to::app
