#include "bench/overrides.hpp"

#include "api/yaml_read.hpp"
#include "c3to/error.hpp"

#include <optional>
#include <vector>

namespace c3to::bench {

namespace {

struct Segment {
  std::string key;
  std::optional<std::size_t> index;
};

// What a position in the pipeline tree holds, i.e. which keys are allowed below it.
enum class Holds { kRoot, kComponent, kParams, kWindow, kStages, kStage, kCosts, kCost, kList, kValue };

std::vector<Segment> parse_path(const std::string& path, const std::string& at) {
  std::vector<Segment> segments;
  std::size_t i = 0;
  auto fail = [&](const std::string& why) -> void {
    throw Error(at + ": key path '" + path + "': " + why + " (expected keys separated by '.', list entries as [index], e.g. stages[1].costs[0].weight)");
  };
  while (i <= path.size()) {
    Segment s;
    while (i < path.size() && path[i] != '.' && path[i] != '[') s.key += path[i++];
    if (s.key.empty()) fail("empty key");
    if (i < path.size() && path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos) fail("missing ']'");
      const std::string digits = path.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) fail("index '" + digits + "' is not a number");
      s.index = std::stoul(digits);
      i = close + 1;
    }
    segments.push_back(s);
    if (i == path.size()) break;
    if (path[i] != '.') fail("unexpected '" + std::string(1, path[i]) + "'");
    ++i;
  }
  return segments;
}

std::string known_list(const std::vector<std::string>& keys) {
  std::string text;
  for (const auto& k : keys) text += (text.empty() ? "" : ", ") + k;
  return text;
}

void check_key(const std::string& key, const std::vector<std::string>& allowed, const std::string& at,
               const std::string& context) {
  if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) return;
  std::string message = at + ": unknown key '" + key + "' in " + (context.empty() ? "the pipeline" : "'" + context + "'");
  const std::string suggestion = closest_name(key, allowed);
  if (!suggestion.empty()) message += "; did you mean '" + suggestion + "'?";
  throw Error(message + " (known: " + known_list(allowed) + ")");
}

const ClassEntry& class_of(const YAML::Node& component, const std::string& kind, const std::string& at,
                           const std::string& context, const PluginRegistry& registry) {
  const YAML::Node plugin = component.IsMap() ? component[kind == "cost_term" ? "term" : "plugin"] : YAML::Node();
  if (!plugin || !plugin.IsScalar()) throw Error(at + ": '" + context + "' names no class to take parameters");
  const ClassEntry* entry = registry.find(plugin.Scalar());
  if (entry == nullptr) throw Error(at + ": '" + context + "': " + registry.unknown_class_message(kind, plugin.Scalar()));
  return *entry;
}

void check_class_name(const YAML::Node& value, const std::string& kind, const std::string& file,
                      const std::string& context, const PluginRegistry& registry) {
  const std::string name = yaml::read_string(value, file, context);
  const ClassEntry* entry = registry.find(name);
  if (entry == nullptr || kind != entry->info.kind) {
    const std::string message = entry == nullptr ? registry.unknown_class_message(kind, name)
                                                 : "'" + name + "' is a " + entry->info.kind + ", not a " + kind;
    throw Error(yaml::where(file, value) + ": " + context + ": " + message);
  }
}

std::string join(const std::string& context, const std::string& key) { return context.empty() ? key : context + "." + key; }

// The override being applied: where its path was written and the value it sets.
struct Override {
  const std::string& at;  // "file:line:column" of the key path, for messages
  const std::string& file;
  const YAML::Node& value;
  const PluginRegistry& registry;
};

// One key of the path as the walk meets it.
struct Key {
  const Segment& seg;
  bool last;         // the path ends at this key (or at its [index])
  std::string here;  // the path up to and including the key, as written in messages
};

// Where the walk down the base pipeline stands. Its nodes move with reset(): assigning to a
// YAML::Node would overwrite the node it refers to.
struct Walk {
  YAML::Node node;      // the node the walked path names
  Holds holds = Holds::kRoot;
  std::string kind;     // the class kind of the component being walked
  YAML::Node owner;     // the component (or cost) whose class owns the parameters below
  std::string context;  // the path walked so far, as written in messages
};

// What a key's value holds, and the class kind of the component it belongs to.
struct Step {
  Holds holds;
  std::string kind;
};

void check_is_leaf(const Override& o, const Key& k) {
  if (!k.last || k.seg.index) throw Error(o.at + ": '" + k.here + "' is a value; the path cannot go below it");
}

// The pipeline's top-level keys: its lengths and flag are checked as values, the rest are walked into.
Step check_root_key(const Override& o, const Walk& walk, const Key& k) {
  const std::string& key = k.seg.key;
  check_key(key,
            {"plugin_paths", "field", "trajectory", "goal_selector", "local_window", "robot_radius",
             "robot_radius_margin", "unknown_is_free", "stages"},
            o.at, walk.context);
  if (key == "robot_radius" || key == "robot_radius_margin" || key == "unknown_is_free") {
    check_is_leaf(o, k);
    if (key != "unknown_is_free" && !(yaml::read_double(o.value, o.file, k.here) >= 0.0)) {
      throw Error(yaml::where(o.file, o.value) + ": '" + k.here + "' must be a length >= 0 m");
    }
    if (key == "unknown_is_free") yaml::read_bool(o.value, o.file, k.here);
    return {Holds::kValue, walk.kind};
  }
  if (key == "field" || key == "trajectory" || key == "goal_selector") return {Holds::kComponent, key};
  if (key == "local_window") return {Holds::kWindow, walk.kind};
  if (key == "stages") return {Holds::kStages, walk.kind};
  return {Holds::kList, walk.kind};
}

// A component's plugin (a class name of its kind), its params, or the field's teacher.
Step check_component_key(const Override& o, Walk& walk, const Key& k) {
  std::vector<std::string> allowed = {"plugin", "params"};
  if (walk.context == "field") allowed.push_back("teacher");
  check_key(k.seg.key, allowed, o.at, walk.context);
  if (k.seg.key == "params") {
    walk.owner.reset(walk.node);
    return {Holds::kParams, walk.kind};
  }
  if (k.seg.key == "teacher") return {Holds::kComponent, "field"};
  if (k.last && !k.seg.index) check_class_name(o.value, walk.kind, o.file, k.here, o.registry);
  return {Holds::kValue, walk.kind};
}

// A parameter of the owner's class, or (in a cost) the cost's term, weight or constraint flag.
Step check_parameter_key(const Override& o, const Walk& walk, const Key& k) {
  const ClassEntry& entry = class_of(walk.owner, walk.kind, o.at, walk.context, o.registry);
  std::vector<std::string> allowed;
  if (walk.holds == Holds::kCost) allowed = {"term", "weight", "constraint"};
  for (const ParamSpec& spec : entry.schema.specs()) allowed.push_back(spec.name);
  check_key(k.seg.key, allowed, o.at, walk.context);
  check_is_leaf(o, k);
  if (k.seg.key == "term") {
    check_class_name(o.value, "cost_term", o.file, k.here, o.registry);
  } else if (k.seg.key == "weight") {
    if (yaml::read_double(o.value, o.file, k.here) <= 0.0) throw Error(yaml::where(o.file, o.value) + ": '" + k.here + "' must be > 0");
  } else if (k.seg.key == "constraint") {
    yaml::read_bool(o.value, o.file, k.here);
  } else {
    yaml::read_param(o.value, *entry.schema.find(k.seg.key), o.file, walk.context);
  }
  return {Holds::kValue, walk.kind};
}

Step check_window_key(const Override& o, const Walk& walk, const Key& k) {
  check_key(k.seg.key, {"size"}, o.at, walk.context);
  if (k.last && !k.seg.index) {
    const Vec3 size = yaml::read_vec3(o.value, o.file, k.here);
    if ((size.array() <= 0.0).any()) throw Error(yaml::where(o.file, o.value) + ": '" + k.here + "' must be three lengths > 0");
  }
  return {Holds::kValue, walk.kind};
}

Step check_stage_key(const Override& o, const Walk& walk, const Key& k) {
  check_key(k.seg.key, {"name", "solver", "costs"}, o.at, walk.context);
  if (k.seg.key == "solver") return {Holds::kComponent, "solver"};
  if (k.seg.key == "costs") return {Holds::kCosts, walk.kind};
  return {Holds::kValue, walk.kind};
}

// Checks the key against what the walk stands on (and, at the path's end, the value against the
// key); returns what the key's value holds.
Step check_segment(const Override& o, Walk& walk, const Key& k) {
  switch (walk.holds) {
    case Holds::kRoot: return check_root_key(o, walk, k);
    case Holds::kComponent: return check_component_key(o, walk, k);
    case Holds::kParams:
    case Holds::kCost: return check_parameter_key(o, walk, k);
    case Holds::kWindow: return check_window_key(o, walk, k);
    case Holds::kStage: return check_stage_key(o, walk, k);
    case Holds::kStages:
    case Holds::kCosts:
    case Holds::kList:
    case Holds::kValue: break;
  }
  const bool value = walk.holds == Holds::kValue;
  throw Error(o.at + ": '" + walk.context + "' is " + (value ? "a value" : "a list") +
              "; the path cannot name a key '" + k.seg.key + "' below it" +
              (value ? "" : " (give an index, e.g. " + walk.context + "[0])"));
}

// Moves the walk into the key, creating intermediate maps the base leaves out (e.g. params).
// Returns true when the path ends there and the value is written.
bool descend_into_key(const Override& o, Walk& walk, const Key& k, const Step& step) {
  if (k.last && !k.seg.index) {
    if (!walk.node.IsMap()) throw Error(o.at + ": '" + (walk.context.empty() ? std::string("the pipeline") : walk.context) + "' is not a map in the base pipeline");
    walk.node[k.seg.key] = YAML::Clone(o.value);
    return true;
  }
  if (!walk.node.IsMap()) throw Error(o.at + ": '" + walk.context + "' is not a map in the base pipeline");
  if (!walk.node[k.seg.key]) {
    if (k.seg.index) throw Error(o.at + ": '" + k.here + "' is not in the base pipeline, so it has no entry [" + std::to_string(*k.seg.index) + "]");
    walk.node[k.seg.key] = YAML::Node(YAML::NodeType::Map);
  }
  YAML::Node child = walk.node[k.seg.key];
  walk.node.reset(child);
  walk.context = k.here;
  walk.holds = step.holds;
  walk.kind = step.kind;
  return false;
}

// Moves the walk into entry [index] of the list it stands on (a stage, a cost, or a value).
// Returns true when the path ends there and the value is written.
bool descend_into_entry(const Override& o, Walk& walk, const Key& k) {
  const std::size_t index = *k.seg.index;
  if (walk.holds != Holds::kStages && walk.holds != Holds::kCosts && walk.holds != Holds::kList) {
    throw Error(o.at + ": '" + k.here + "' is not a list; drop the [" + std::to_string(index) + "]");
  }
  if (!walk.node.IsSequence() || index >= walk.node.size()) {
    throw Error(o.at + ": '" + k.here + "[" + std::to_string(index) + "]': the base pipeline's '" + k.here + "' has " +
                std::to_string(walk.node.IsSequence() ? walk.node.size() : 0) + " entries (indices from 0)");
  }
  walk.context = k.here + "[" + std::to_string(index) + "]";
  if (k.last) {
    walk.node[index] = YAML::Clone(o.value);
    return true;
  }
  YAML::Node element = walk.node[index];
  walk.node.reset(element);
  if (walk.holds == Holds::kStages) {
    walk.holds = Holds::kStage;
  } else if (walk.holds == Holds::kCosts) {
    walk.holds = Holds::kCost;
    walk.kind = "cost_term";
    walk.owner.reset(walk.node);
  } else {
    walk.holds = Holds::kValue;
  }
  return false;
}

}  // namespace

void apply_override(YAML::Node& root, const std::string& path, const YAML::Node& path_node, const YAML::Node& value,
                    const std::string& file, const PluginRegistry& registry) {
  const std::string at = yaml::where(file, path_node);
  const std::vector<Segment> segments = parse_path(path, at);
  const Override o{at, file, value, registry};
  Walk walk;
  walk.node.reset(root);
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const Key k{segments[s], s + 1 == segments.size(), join(walk.context, segments[s].key)};
    const Step step = check_segment(o, walk, k);
    if (descend_into_key(o, walk, k, step)) return;
    if (k.seg.index) {
      if (descend_into_entry(o, walk, k)) return;
    } else if (!k.last && (walk.holds == Holds::kStages || walk.holds == Holds::kCosts)) {
      throw Error(at + ": '" + k.here + "' is a list: name an entry, e.g. " + k.here + "[0]");
    }
  }
}

}  // namespace c3to::bench
