// read_pipelines: the bench file's `pipelines:` list, expanded into configurations.

#include "bench/bench_pipelines.hpp"

#include "api/yaml_read.hpp"
#include "bench/bench_read.hpp"
#include "bench/overrides.hpp"
#include "c3to/error.hpp"
#include "c3to/pipeline.hpp"

#include <algorithm>
#include <optional>
#include <vector>

namespace c3to::bench {

namespace {

namespace fs = std::filesystem;

struct Override {
  std::string path;
  YAML::Node key;    // the bench file's node of the path (for its mark)
  YAML::Node value;
};

std::vector<Override> read_set(const YAML::Node& set, const std::string& file, const std::string& context) {
  std::vector<Override> overrides;
  if (!set) return overrides;
  yaml::require_map(set, file, context);
  for (const auto& entry : set) overrides.push_back({entry.first.as<std::string>(), entry.first, entry.second});
  return overrides;
}

struct Axis {
  std::string name;
  std::vector<std::string> paths;  // one value sets every path (e.g. both stages' solver)
  YAML::Node key;
  std::vector<YAML::Node> values;
};

std::vector<Axis> read_grid(const YAML::Node& grid, const std::string& file, const std::string& context) {
  std::vector<Axis> axes;
  if (!grid) return axes;
  yaml::require_map(grid, file, context);
  for (const auto& entry : grid) {
    Axis axis;
    axis.name = entry.first.as<std::string>();
    axis.key.reset(entry.first);
    // reset(), not assignment: assigning to a YAML::Node overwrites the node it refers to (here
    // the bench file's own tree, which an alias may share with another grid).
    YAML::Node values;
    values.reset(entry.second);
    if (values.IsMap()) {
      yaml::reject_unknown_keys(values, {"key", "values"}, file, context + "." + axis.name);
      const YAML::Node key = yaml::child(values, "key", file, context + "." + axis.name, true);
      if (key.IsSequence()) {
        for (std::size_t k = 0; k < key.size(); ++k) {
          axis.paths.push_back(yaml::read_string(key[k], file, context + "." + axis.name + ".key[" + std::to_string(k) + "]"));
        }
        if (axis.paths.empty()) throw Error(yaml::where(file, key) + ": '" + context + "." + axis.name + ".key' lists no key path");
      } else {
        axis.paths.push_back(yaml::read_string(key, file, context + "." + axis.name + ".key"));
      }
      axis.key.reset(key);
      values.reset(yaml::child(values, "values", file, context + "." + axis.name, true));
    } else {
      axis.paths.push_back(axis.name);
    }
    if (!values.IsSequence() || values.size() == 0) {
      throw Error(yaml::where(file, values) + ": '" + context + "." + axis.name + "' must be a non-empty list of values");
    }
    for (std::size_t i = 0; i < values.size(); ++i) axis.values.push_back(values[i]);
    axes.push_back(axis);
  }
  return axes;
}

struct Variant {
  std::string label;
  std::vector<Override> set;
};

// The entry's variants; without `variants:` one that changes nothing.
std::vector<Variant> read_variants(const YAML::Node& v, const std::string& file, const std::string& context) {
  if (!v) return {Variant{"", {}}};
  if (!v.IsSequence() || v.size() == 0) throw Error(yaml::where(file, v) + ": '" + context + ".variants' must be a non-empty list");
  std::vector<Variant> variants;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const std::string vc = context + ".variants[" + std::to_string(k) + "]";
    yaml::require_map(v[k], file, vc);
    yaml::reject_unknown_keys(v[k], {"label", "set"}, file, vc);
    variants.push_back({yaml::read_string(yaml::child(v[k], "label", file, vc, true), file, vc + ".label"),
                        read_set(v[k]["set"], file, vc + ".set")});
  }
  return variants;
}

// An entry's local_planner: a global_planner class that replaces the pipeline's stages.
struct LocalPlanner {
  std::optional<ComponentConfig> config;
  std::string text;  // the comment the configurations' pipeline text ends with ("" without one)
};

LocalPlanner read_local_planner(const YAML::Node& lp, const std::string& file, const std::string& context,
                                const PluginRegistry& registry) {
  if (!lp) return {};
  const std::string lc = context + ".local_planner";
  yaml::require_map(lp, file, lc);
  yaml::reject_unknown_keys(lp, {"plugin", "params"}, file, lc);
  const YAML::Node plugin = yaml::child(lp, "plugin", file, lc, true);
  ComponentConfig c;
  c.plugin = yaml::read_string(plugin, file, lc + ".plugin");
  c.where = yaml::where(file, lp);
  const ClassEntry* found = registry.find(c.plugin);
  if (found == nullptr || std::string(found->info.kind) != "global_planner") {
    throw Error(yaml::where(file, plugin) + ": " + lc + ".plugin: " +
                (found == nullptr ? registry.unknown_class_message("global_planner", c.plugin)
                                  : "'" + c.plugin + "' is a " + found->info.kind + ", not a global_planner"));
  }
  c.params = yaml::read_params(lp["params"], found->schema, file, lc + ".params");
  return {c, "# local_planner (replaces the stages): " + value_text(lp) + "\n"};
}

// One entry of the list, checked, with its base pipeline loaded.
struct PipelineEntry {
  YAML::Node node;  // the bench file's entry (for its mark)
  std::string pipeline_file;
  std::string label;
  LocalPlanner local_planner;
  std::vector<Override> common;  // `set:`, applied to every configuration of the entry
  std::vector<Axis> axes;
  std::vector<Variant> variants;
  std::string base_text;
  YAML::Node base_root;
};

PipelineEntry read_entry(const YAML::Node& entry, const std::string& file, const fs::path& dir,
                         const std::string& context, const PluginRegistry& registry) {
  yaml::require_map(entry, file, context);
  yaml::reject_unknown_keys(entry, {"file", "base", "label", "set", "variants", "grid", "local_planner"}, file, context);
  PipelineEntry e;
  e.node.reset(entry);
  e.local_planner = read_local_planner(entry["local_planner"], file, context, registry);
  const YAML::Node file_node = entry["file"] ? entry["file"] : entry["base"];
  if (!file_node || (entry["file"] && entry["base"])) {
    throw Error(yaml::where(file, entry) + ": '" + context + "' needs exactly one of 'file' or 'base'");
  }
  e.pipeline_file = resolve(dir, yaml::read_string(file_node, file, context + ".file"));
  if (!fs::exists(e.pipeline_file)) throw Error(yaml::where(file, file_node) + ": " + context + ": no pipeline file " + e.pipeline_file);
  e.label = entry["label"] ? yaml::read_string(entry["label"], file, context + ".label")
                           : fs::path(e.pipeline_file).stem().string();
  e.common = read_set(entry["set"], file, context + ".set");
  e.axes = read_grid(entry["grid"], file, context + ".grid");
  if (entry["file"] && (entry["set"] || entry["grid"] || entry["variants"])) {
    throw Error(yaml::where(file, entry) + ": '" + context + "': overrides need 'base:' (a 'file:' entry runs the file as it is)");
  }
  e.variants = read_variants(entry["variants"], file, context);
  e.base_text = read_text(e.pipeline_file);
  e.base_root.reset(yaml::load_text(e.base_text, e.pipeline_file));
  return e;
}

// Makes the base's plugin_paths absolute, since the edited pipeline is parsed from text.
void absolute_plugin_paths(YAML::Node& root, const fs::path& base_dir) {
  YAML::Node paths = root["plugin_paths"];
  if (!paths || !paths.IsSequence()) return;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    if (paths[i].IsScalar()) paths[i] = resolve(base_dir, paths[i].Scalar());
  }
}

// The configuration's pipeline: the entry's base with the overrides applied, parsed again.
void edit_pipeline(const PipelineEntry& e, const std::vector<Override>& overrides, const std::string& file,
                   PluginRegistry& registry, BenchConfiguration& config) {
  YAML::Node root = YAML::Clone(e.base_root);
  absolute_plugin_paths(root, fs::path(e.pipeline_file).parent_path());
  for (const Override& o : overrides) {
    // The classes a base names must be known before paths below them are checked.
    if (root["plugin_paths"]) {
      std::vector<std::string> paths;
      for (const auto& p : root["plugin_paths"]) paths.push_back(p.Scalar());
      registry.index_search_path(paths);
    }
    apply_override(root, o.path, o.key, o.value, file, registry);
    config.overrides[o.path] = value_text(o.value);
  }
  YAML::Emitter out;
  out << root;
  config.pipeline_text = std::string("# ") + e.pipeline_file + " with the overrides of " + config.origin + "\n" +
                         out.c_str() + "\n";
  try {
    config.pipeline = parse_pipeline(config.pipeline_text, "configuration '" + config.label + "'", registry);
  } catch (const Error& error) {
    throw Error(config.origin + ": configuration '" + config.label + "' is not a valid pipeline: " + error.what());
  }
  config.pipeline.source = e.pipeline_file;
}

// The value index of each axis in grid combination `c`: the last axis varies fastest (as nested
// loops written in the order of the grid).
std::vector<std::size_t> pick_values(const std::vector<Axis>& axes, std::size_t c) {
  std::vector<std::size_t> pick(axes.size());
  for (std::size_t a = axes.size(); a-- > 0;) {
    pick[a] = c % axes[a].values.size();
    c /= axes[a].values.size();
  }
  return pick;
}

// The entry's configuration for one variant and grid combination `c`.
BenchConfiguration configuration(const PipelineEntry& e, const Variant& variant, std::size_t c, const std::string& file,
                                 PluginRegistry& registry) {
  BenchConfiguration config;
  config.label = e.label + (variant.label.empty() ? "" : " " + variant.label);
  config.group = config.label;
  config.local_planner = e.local_planner.config;
  std::vector<Override> overrides = e.common;
  overrides.insert(overrides.end(), variant.set.begin(), variant.set.end());
  const std::vector<std::size_t> pick = pick_values(e.axes, c);
  for (std::size_t a = 0; a < e.axes.size(); ++a) {
    const YAML::Node value = e.axes[a].values[pick[a]];
    for (const std::string& path : e.axes[a].paths) overrides.push_back({path, e.axes[a].key, value});
    config.axes.emplace_back(e.axes[a].name, value_text(value));
    config.label += " " + e.axes[a].name + "=" + value_text(value);
  }
  config.origin = yaml::where(file, e.node) + " (" + e.pipeline_file + (overrides.empty() ? ")" : " + overrides)");
  if (overrides.empty()) {
    config.pipeline_text = e.base_text;
    config.pipeline = load_pipeline(e.pipeline_file, registry);
  } else {
    edit_pipeline(e, overrides, file, registry, config);
  }
  config.pipeline_text += e.local_planner.text;
  return config;
}

// Adds the configuration and its axis names to the spec; labels must be unique.
void add_configuration(BenchConfiguration config, const YAML::Node& entry, const std::string& file, BenchSpec& spec) {
  for (const auto& [name, value] : config.axes) {
    if (std::find(spec.axis_names.begin(), spec.axis_names.end(), name) == spec.axis_names.end()) {
      spec.axis_names.push_back(name);
    }
  }
  for (const BenchConfiguration& other : spec.configurations) {
    if (other.label == config.label) {
      throw Error(yaml::where(file, entry) + ": configuration label '" + config.label + "' is used twice; give the entries distinct 'label's");
    }
  }
  spec.configurations.push_back(std::move(config));
}

}  // namespace

void read_pipelines(const YAML::Node& list, const std::string& file, const fs::path& dir, PluginRegistry& registry,
                    BenchSpec& spec) {
  if (!list.IsSequence() || list.size() == 0) {
    throw Error(yaml::where(file, list) + ": 'pipelines' must be a non-empty list of pipeline entries");
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const PipelineEntry e = read_entry(list[i], file, dir, "pipelines[" + std::to_string(i) + "]", registry);
    std::size_t combinations = 1;
    for (const Axis& a : e.axes) combinations *= a.values.size();
    for (const Variant& variant : e.variants) {
      for (std::size_t c = 0; c < combinations; ++c) {
        add_configuration(configuration(e, variant, c, file, registry), e.node, file, spec);
      }
    }
  }
}

}  // namespace c3to::bench
