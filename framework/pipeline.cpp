#include "c3to/pipeline.hpp"

#include "api/yaml_read.hpp"
#include "c3to/builtin.hpp"
#include "c3to/error.hpp"
#include "c3to/scenario.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <variant>

namespace c3to {

namespace {

const std::vector<std::string> kTopLevelKeys = {"plugin_paths", "field",        "trajectory",      "goal_selector",
                                                "local_window", "robot_radius", "robot_radius_margin", "unknown_is_free", "stages",
                                                "global_planner"};

// A box given as bounds_min / bounds_max (every field's convention) must not be inverted; both
// equal means "no box" (e.g. follow the map), so only min > max on some axis is an error.
void check_bounds_order(const Params& params, const YAML::Node& node, const std::string& file, const std::string& here) {
  if (!params.has("bounds_min") || !params.has("bounds_max")) return;
  const ParamValue& lo = params.values().at("bounds_min");
  const ParamValue& hi = params.values().at("bounds_max");
  if (!std::holds_alternative<std::vector<double>>(lo) || !std::holds_alternative<std::vector<double>>(hi)) return;
  const auto& a = std::get<std::vector<double>>(lo);
  const auto& b = std::get<std::vector<double>>(hi);
  if (a.size() != 3 || b.size() != 3) return;
  for (int axis = 0; axis < 3; ++axis) {
    if (a[axis] > b[axis]) {
      const YAML::Node at = node && node["bounds_min"] ? node["bounds_min"] : node;
      std::ostringstream s;
      s << (at ? yaml::where(file, at) : file) << ": " << here << ": bounds_min [" << a[0] << ", " << a[1] << ", "
        << a[2] << "] is above bounds_max [" << b[0] << ", " << b[1] << ", " << b[2] << "] on the "
        << char('x' + axis) << " axis; expected bounds_min <= bounds_max on every axis";
      throw Error(s.str());
    }
  }
}

// A number of the pipeline itself in [lo, hi] ((lo, hi] with `above_lo`), `what` in words: one
// far outside any real use (a 1e308 m radius) is a slip to refuse where it is written, not a
// plan that fails later with a 309-digit number.
double read_in_range(const YAML::Node& node, const std::string& file, const std::string& key, const char* what,
                     double lo, double hi, bool above_lo = false) {
  const double v = yaml::read_double(node, file, key);
  if ((above_lo ? v > lo : v >= lo) && v <= hi) return v;
  std::ostringstream s;
  s << yaml::where(file, node) << ": '" << key << "' must be " << what << " in " << (above_lo ? "(" : "[") << lo << ", "
    << hi << "], got " << node.Scalar();
  throw Error(s.str());
}

ComponentConfig read_component(const YAML::Node& root, const std::string& key, const std::string& kind,
                               const std::string& file, const std::string& context,
                               const PluginRegistry& registry,
                               const std::vector<std::string>& allowed_keys = {"plugin", "params"}) {
  const YAML::Node node = yaml::child(root, key, file, context, true);
  const std::string here = context.empty() ? key : context + "." + key;
  yaml::require_map(node, file, here);
  yaml::reject_unknown_keys(node, allowed_keys, file, here);
  ComponentConfig config;
  const YAML::Node plugin = yaml::child(node, "plugin", file, here, true);
  config.plugin = yaml::read_string(plugin, file, here + ".plugin");
  config.where = yaml::where(file, node);
  const ClassEntry* entry = registry.find(config.plugin);
  if (entry == nullptr || kind != entry->info.kind) {
    std::string message = entry == nullptr ? registry.unknown_class_message(kind, config.plugin)
                                           : "'" + config.plugin + "' is a " + entry->info.kind + ", not a " + kind;
    throw Error(yaml::where(file, plugin) + ": " + here + ".plugin: " + message);
  }
  config.params = yaml::read_params(node["params"], entry->schema, file, here + ".params");
  check_bounds_order(config.params, node["params"], file, here + ".params");
  return config;
}

CostConfig read_cost(const YAML::Node& node, const std::string& file, const std::string& context,
                     const PluginRegistry& registry) {
  yaml::require_map(node, file, context);
  CostConfig cost;
  const YAML::Node term = yaml::child(node, "term", file, context, true);
  cost.term = yaml::read_string(term, file, context + ".term");
  cost.where = yaml::where(file, node);
  const ClassEntry* entry = registry.find(cost.term);
  if (entry == nullptr || std::string(entry->info.kind) != "cost_term") {
    std::string message = entry == nullptr ? registry.unknown_class_message("cost_term", cost.term)
                                           : "'" + cost.term + "' is a " + entry->info.kind + ", not a cost_term";
    throw Error(yaml::where(file, term) + ": " + context + ".term: " + message);
  }
  if (const YAML::Node w = node["weight"]) {
    cost.weight = read_in_range(w, file, context + ".weight", "a weight", 0.0, kMaxCostWeight, true);
  }
  if (const YAML::Node c = node["constraint"]) cost.constraint = yaml::read_bool(c, file, context + ".constraint");
  cost.params = yaml::read_params(node, entry->schema, file, context, {"term", "weight", "constraint"});
  return cost;
}

StageConfig read_stage(const YAML::Node& node, const std::string& file, const std::string& context,
                       const PluginRegistry& registry) {
  yaml::require_map(node, file, context);
  yaml::reject_unknown_keys(node, {"name", "solver", "costs"}, file, context);
  StageConfig stage;
  stage.name = yaml::read_string(yaml::child(node, "name", file, context, true), file, context + ".name");
  stage.solver = read_component(node, "solver", "solver", file, context, registry);
  const YAML::Node costs = yaml::child(node, "costs", file, context, true);
  if (!costs.IsSequence() || costs.size() == 0) {
    throw Error(yaml::where(file, costs) + ": '" + context + ".costs' must be a non-empty list of cost terms");
  }
  for (std::size_t i = 0; i < costs.size(); ++i) {
    const std::string here = context + ".costs[" + std::to_string(i) + "]";
    CostConfig cost = read_cost(costs[i], file, here, registry);
    // A term twice in one role in a stage is a copy-paste slip (two weights, two sets of
    // parameters: which was meant?). Once as a cost and once as a constraint (`constraint:
    // true`) are two different uses, so each term may appear once in each role.
    for (std::size_t j = 0; j < stage.costs.size(); ++j) {
      if (stage.costs[j].term != cost.term || stage.costs[j].constraint != cost.constraint) continue;
      const std::string role = cost.constraint ? "a constraint" : "a cost";
      throw Error(yaml::where(file, costs[i]["term"]) + ": " + here + ".term: cost term '" + cost.term +
                  "' is already in stage '" + stage.name + "' as " + role + " (" + context + ".costs[" +
                  std::to_string(j) + "], " + stage.costs[j].where + "); expected each cost term at most once per stage "
                  "as a cost and once as a constraint");
    }
    stage.costs.push_back(std::move(cost));
  }
  return stage;
}

// plugin_paths (loaded into the registry) and the field with its teacher: all that a field alone needs.
PipelineConfig read_field_part(const YAML::Node& root, const std::string& file, const std::filesystem::path& base,
                               PluginRegistry& registry) {
  yaml::require_map(root, file, "");
  PipelineConfig config;
  config.source = file;
  if (const YAML::Node paths = root["plugin_paths"]) {
    if (!paths.IsSequence()) throw Error(yaml::where(file, paths) + ": 'plugin_paths' must be a list of directories");
    for (std::size_t i = 0; i < paths.size(); ++i) {
      const std::filesystem::path p = yaml::read_string(paths[i], file, "plugin_paths[" + std::to_string(i) + "]");
      config.plugin_paths.push_back((p.is_absolute() ? p : base / p).lexically_normal().string());
    }
  }
  registry.index_search_path(config.plugin_paths);
  register_builtin_classes(registry);

  config.field = read_component(root, "field", "field", file, "", registry, {"plugin", "params", "teacher"});
  if (root["field"]["teacher"]) {
    config.field_teacher = read_component(root["field"], "teacher", "field", file, "field", registry);
  }
  return config;
}

PipelineConfig read_pipeline(const YAML::Node& root, const std::string& file, const std::filesystem::path& base,
                             PluginRegistry& registry) {
  yaml::require_map(root, file, "");
  yaml::reject_unknown_keys(root, kTopLevelKeys, file, "");
  PipelineConfig config = read_field_part(root, file, base, registry);
  config.trajectory = read_component(root, "trajectory", "trajectory", file, "", registry);
  config.goal_selector = read_component(root, "goal_selector", "goal_selector", file, "", registry);
  if (root["global_planner"]) {
    config.global_planner = read_component(root, "global_planner", "global_planner", file, "", registry);
  }
  if (const YAML::Node window = root["local_window"]) {
    yaml::require_map(window, file, "local_window");
    yaml::reject_unknown_keys(window, {"size"}, file, "local_window");
    const YAML::Node size = yaml::child(window, "size", file, "local_window", true);
    yaml::read_vec3(size, file, "local_window.size");
    for (int axis = 0; axis < 3; ++axis) {
      config.local_window_size[axis] = read_in_range(size[axis], file, "local_window.size[" + std::to_string(axis) + "]",
                                                     "a length in metres", 0.0, kMaxWindowSize, true);
    }
  }
  if (const YAML::Node radius = root["robot_radius"]) {
    config.robot_radius = read_in_range(radius, file, "robot_radius", "a length in metres", 0.0, kMaxRobotRadius);
  }
  if (const YAML::Node margin = root["robot_radius_margin"]) {
    if (root["robot_radius"]) {
      throw Error(yaml::where(file, margin) + ": give either 'robot_radius' (the planning radius) or "
                  "'robot_radius_margin' (added to the vehicle's radius), not both");
    }
    const double m = read_in_range(margin, file, "robot_radius_margin", "a length in metres", 0.0, kMaxRobotRadius);
    config.robot_radius_margin = m;
    config.robot_radius = 0.3 + m;
  }
  if (const YAML::Node free = root["unknown_is_free"]) config.unknown_is_free = yaml::read_bool(free, file, "unknown_is_free");
  const YAML::Node stages = yaml::child(root, "stages", file, "", true);
  if (!stages.IsSequence() || stages.size() == 0) {
    throw Error(yaml::where(file, stages) + ": 'stages' must be a non-empty list of stages");
  }
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const std::string here = "stages[" + std::to_string(i) + "]";
    StageConfig stage = read_stage(stages[i], file, here, registry);
    // Stages are named in logs, reports and plan records: two of one name cannot be told apart.
    for (std::size_t j = 0; j < config.stages.size(); ++j) {
      if (config.stages[j].name != stage.name) continue;
      throw Error(yaml::where(file, stages[i]["name"]) + ": " + here + ".name: stage name '" + stage.name +
                  "' is already used by stages[" + std::to_string(j) + "] (" + yaml::where(file, stages[j]) +
                  "); expected a different name for each stage");
    }
    config.stages.push_back(std::move(stage));
  }
  substitute(config, "pipeline_dir", base.lexically_normal().string());
  return config;
}

void substitute_params(Params& params, const std::string& pattern, const std::string& value) {
  for (const auto& [name, v] : params.values()) {
    if (const auto* text = std::get_if<std::string>(&v)) {
      std::string replaced = *text;
      for (std::size_t at = replaced.find(pattern); at != std::string::npos; at = replaced.find(pattern, at + value.size())) {
        replaced.replace(at, pattern.size(), value);
      }
      if (replaced != *text) params.set(name, replaced);
    }
  }
}

}  // namespace

PipelineConfig load_pipeline(const std::string& path, PluginRegistry& registry) {
  return read_pipeline(yaml::load_file(path), path, std::filesystem::absolute(path).parent_path(), registry);
}

PipelineConfig load_field_section(const std::string& path, PluginRegistry& registry) {
  const std::filesystem::path base = std::filesystem::absolute(path).parent_path();
  PipelineConfig config = read_field_part(yaml::load_file(path), path, base, registry);
  substitute(config, "pipeline_dir", base.lexically_normal().string());
  return config;
}

PipelineConfig parse_pipeline(const std::string& yaml_text, const std::string& origin, PluginRegistry& registry) {
  return read_pipeline(yaml::load_text(yaml_text, origin), origin, std::filesystem::current_path(), registry);
}

namespace {
// A constructor's error prefixed with the pipeline entry that configured it (file:line:column).
std::unique_ptr<FieldSource> construct(const ComponentConfig& c, const PluginRegistry& registry,
                                       const CreationContext& context) {
  try {
    return registry.create<FieldSource>(c.plugin, c.params, context);
  } catch (const ScenarioRequired& e) {
    throw ScenarioRequired(c.where + ": field '" + c.plugin + "': " + e.what());
  } catch (const Error& e) {
    throw Error(c.where + ": field '" + c.plugin + "': " + e.what());
  } catch (const std::exception& e) {
    throw Error(c.where + ": field '" + c.plugin + "' failed to construct: " + e.what());
  }
}
}  // namespace

FieldAndTeacher create_field_and_teacher(const PipelineConfig& config, const PluginRegistry& registry) {
  FieldAndTeacher built;
  CreationContext context;
  context.ground_truth = config.ground_truth;
  built.field = construct(config.field, registry, context);
  if (config.field_teacher) {
    try {
      built.teacher = construct(*config.field_teacher, registry, context);
      built.field->set_teacher(built.teacher);
    } catch (const ScenarioRequired& e) {
      throw ScenarioRequired(config.field_teacher->where + ": " + e.what());
    } catch (const Error& e) {
      throw Error(config.field_teacher->where + ": " + e.what());
    }
  }
  return built;
}

std::shared_ptr<FieldSource> create_field(const PipelineConfig& config, const PluginRegistry& registry) {
  return create_field_and_teacher(config, registry).field;
}

namespace {
/// Calls `visit(params, owner, where)` for every class entry of the pipeline.
template <class Config, class Visit>
void for_each_params(Config& config, Visit visit) {
  for (auto* c : {&config.field, &config.trajectory, &config.goal_selector}) visit(c->params, c->plugin, c->where);
  if (config.field_teacher) visit(config.field_teacher->params, config.field_teacher->plugin, config.field_teacher->where);
  if (config.global_planner) visit(config.global_planner->params, config.global_planner->plugin, config.global_planner->where);
  for (auto& stage : config.stages) {
    visit(stage.solver.params, stage.solver.plugin, stage.solver.where);
    for (auto& cost : stage.costs) visit(cost.params, cost.term, cost.where);
  }
}
}  // namespace

void substitute(PipelineConfig& config, const std::string& name, const std::string& value) {
  const std::string pattern = "${" + name + "}";
  for_each_params(config, [&](Params& params, const std::string&, const std::string&) {
    substitute_params(params, pattern, value);
  });
}

PipelineConfig for_scenario(PipelineConfig config, const Scenario& scenario) {
  config = for_vehicle(std::move(config), scenario.robot_radius);
  config.ground_truth = scenario.truth();
  const std::string pattern = "${scenario}";
  std::error_code ec;
  if (std::filesystem::is_regular_file(scenario.source, ec)) {
    substitute(config, "scenario", std::filesystem::absolute(scenario.source).string());
    return config;
  }
  for_each_params(config, [&](const Params& params, const std::string& owner, const std::string& where) {
    for (const auto& [name, value] : params.values()) {
      const auto* text = std::get_if<std::string>(&value);
      if (!text || text->find(pattern) == std::string::npos) continue;
      throw Error(where + ": parameter '" + name + "' of '" + owner + "' names ${scenario}, the scenario's file, but " +
                  scenario.source + " is no file (an oracle field such as analytic_field, given no world, serves the "
                  "scenario's ground truth itself)");
    }
  });
  return config;
}

PipelineConfig for_vehicle(PipelineConfig config, double vehicle_radius_m) {
  if (!config.robot_radius_margin) return config;
  if (!(vehicle_radius_m > 0.0) || !std::isfinite(vehicle_radius_m)) {
    throw Error(config.source + ": the vehicle's radius must be a length in metres > 0, got " +
                std::to_string(vehicle_radius_m));
  }
  config.robot_radius = vehicle_radius_m + *config.robot_radius_margin;
  return config;
}

}  // namespace c3to
