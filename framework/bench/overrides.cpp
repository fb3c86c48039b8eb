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

}  // namespace

void apply_override(YAML::Node& root, const std::string& path, const YAML::Node& path_node, const YAML::Node& value,
                    const std::string& file, const PluginRegistry& registry) {
  const std::string at = yaml::where(file, path_node);
  const std::vector<Segment> segments = parse_path(path, at);

  YAML::Node node;
  node.reset(root);
  Holds holds = Holds::kRoot;
  std::string kind;        // the class kind of the component being walked
  YAML::Node owner;        // the component (or cost) whose class owns the parameters below
  std::string context;     // the path walked so far, as written in messages

  for (std::size_t s = 0; s < segments.size(); ++s) {
    const Segment& seg = segments[s];
    const bool last = s + 1 == segments.size();
    Holds next = Holds::kValue;
    std::string next_kind = kind;
    bool leaf_checked = false;
    const std::string here = join(context, seg.key);

    switch (holds) {
      case Holds::kRoot:
        check_key(seg.key,
                  {"plugin_paths", "field", "trajectory", "goal_selector", "local_window", "robot_radius",
                   "robot_radius_margin", "unknown_is_free", "stages"},
                  at, context);
        if (seg.key == "robot_radius" || seg.key == "robot_radius_margin" || seg.key == "unknown_is_free") {
          if (!last || seg.index) throw Error(at + ": '" + here + "' is a value; the path cannot go below it");
          if (seg.key != "unknown_is_free" && !(yaml::read_double(value, file, here) >= 0.0)) {
            throw Error(yaml::where(file, value) + ": '" + here + "' must be a length >= 0 m");
          }
          if (seg.key == "unknown_is_free") yaml::read_bool(value, file, here);
          leaf_checked = true;
        } else if (seg.key == "field" || seg.key == "trajectory" || seg.key == "goal_selector") {
          next = Holds::kComponent;
          next_kind = seg.key;
        } else if (seg.key == "local_window") {
          next = Holds::kWindow;
        } else if (seg.key == "stages") {
          next = Holds::kStages;
        } else {
          next = Holds::kList;
        }
        break;
      case Holds::kComponent: {
        std::vector<std::string> allowed = {"plugin", "params"};
        if (context == "field") allowed.push_back("teacher");
        check_key(seg.key, allowed, at, context);
        if (seg.key == "params") {
          next = Holds::kParams;
          owner.reset(node);
        } else if (seg.key == "teacher") {
          next = Holds::kComponent;
          next_kind = "field";
        } else if (last && !seg.index) {
          check_class_name(value, kind, file, here, registry);
          leaf_checked = true;
        }
        break;
      }
      case Holds::kParams:
      case Holds::kCost: {
        const ClassEntry& entry = class_of(owner, kind, at, context, registry);
        std::vector<std::string> allowed;
        if (holds == Holds::kCost) allowed = {"term", "weight", "constraint"};
        for (const ParamSpec& spec : entry.schema.specs()) allowed.push_back(spec.name);
        check_key(seg.key, allowed, at, context);
        if (!last || seg.index) throw Error(at + ": '" + here + "' is a value; the path cannot go below it");
        if (seg.key == "term") {
          check_class_name(value, "cost_term", file, here, registry);
        } else if (seg.key == "weight") {
          if (yaml::read_double(value, file, here) <= 0.0) throw Error(yaml::where(file, value) + ": '" + here + "' must be > 0");
        } else if (seg.key == "constraint") {
          yaml::read_bool(value, file, here);
        } else {
          yaml::read_param(value, *entry.schema.find(seg.key), file, context);
        }
        leaf_checked = true;
        break;
      }
      case Holds::kWindow:
        check_key(seg.key, {"size"}, at, context);
        if (last && !seg.index) {
          const Vec3 size = yaml::read_vec3(value, file, here);
          if ((size.array() <= 0.0).any()) throw Error(yaml::where(file, value) + ": '" + here + "' must be three lengths > 0");
          leaf_checked = true;
        }
        break;
      case Holds::kStage:
        check_key(seg.key, {"name", "solver", "costs"}, at, context);
        if (seg.key == "solver") {
          next = Holds::kComponent;
          next_kind = "solver";
        } else if (seg.key == "costs") {
          next = Holds::kCosts;
        }
        break;
      case Holds::kStages:
      case Holds::kCosts:
      case Holds::kList:
      case Holds::kValue:
        throw Error(at + ": '" + context + "' is " + (holds == Holds::kValue ? "a value" : "a list") +
                    "; the path cannot name a key '" + seg.key + "' below it" +
                    (holds == Holds::kValue ? "" : " (give an index, e.g. " + context + "[0])"));
    }
    (void)leaf_checked;

    // Descend into the key (creating intermediate maps the base leaves out, e.g. params).
    if (last && !seg.index) {
      if (!node.IsMap()) throw Error(at + ": '" + (context.empty() ? std::string("the pipeline") : context) + "' is not a map in the base pipeline");
      node[seg.key] = YAML::Clone(value);
      return;
    }
    if (!node.IsMap()) throw Error(at + ": '" + context + "' is not a map in the base pipeline");
    if (!node[seg.key]) {
      if (seg.index) throw Error(at + ": '" + here + "' is not in the base pipeline, so it has no entry [" + std::to_string(*seg.index) + "]");
      node[seg.key] = YAML::Node(YAML::NodeType::Map);
    }
    YAML::Node child = node[seg.key];
    node.reset(child);
    context = here;
    holds = next;
    kind = next_kind;

    if (seg.index) {
      if (holds != Holds::kStages && holds != Holds::kCosts && holds != Holds::kList) {
        throw Error(at + ": '" + here + "' is not a list; drop the [" + std::to_string(*seg.index) + "]");
      }
      if (!node.IsSequence() || *seg.index >= node.size()) {
        throw Error(at + ": '" + here + "[" + std::to_string(*seg.index) + "]': the base pipeline's '" + here + "' has " +
                    std::to_string(node.IsSequence() ? node.size() : 0) + " entries (indices from 0)");
      }
      context = here + "[" + std::to_string(*seg.index) + "]";
      if (last) {
        node[*seg.index] = YAML::Clone(value);
        return;
      }
      YAML::Node element = node[*seg.index];
      node.reset(element);
      if (holds == Holds::kStages) {
        holds = Holds::kStage;
      } else if (holds == Holds::kCosts) {
        holds = Holds::kCost;
        kind = "cost_term";
        owner.reset(node);
      } else {
        holds = Holds::kValue;
      }
    } else if (!last && (holds == Holds::kStages || holds == Holds::kCosts)) {
      throw Error(at + ": '" + here + "' is a list: name an entry, e.g. " + here + "[0]");
    }
  }
}

}  // namespace c3to::bench
