#include "c3to/pipeline_builder.hpp"

#include "c3to/error.hpp"

#include <cmath>
#include <sstream>

namespace c3to {

PipelineBuilder::PipelineBuilder(const PluginRegistry& registry) : registry_(registry) {
  config_.source = "<PipelineBuilder>";
}

Params PipelineBuilder::checked_params(const std::string& call, const ClassEntry& entry, const ParamList& params) const {
  Params out = Params::defaults(entry.schema, "PipelineBuilder::" + call + "(" + entry.info.name + ")");
  for (const auto& [key, given] : params) {
    const ParamSpec* spec = entry.schema.find(key);
    if (spec == nullptr) {
      const std::string hint = entry.schema.closest(key);
      throw Error("PipelineBuilder::" + call + ": " + entry.info.name + " has no parameter '" + key + "'" +
                  (hint.empty() ? "" : "; did you mean '" + hint + "'?"));
    }
    ParamValue value = given;
    // An integer literal where a double is declared is what a C++ user writes for 10.0.
    if (spec->type == ParamType::kDouble && std::holds_alternative<std::int64_t>(value)) {
      value = static_cast<double>(std::get<std::int64_t>(value));
    }
    const std::string problem = spec->check(value);
    if (!problem.empty()) throw Error("PipelineBuilder::" + call + ": " + entry.info.name + "." + key + ": expected " + problem);
    out.set(key, value);
  }
  return out;
}

ComponentConfig PipelineBuilder::component(const std::string& call, const std::string& kind, const std::string& plugin,
                                           const ParamList& params) const {
  const ClassEntry* entry = registry_.find(plugin);
  if (entry == nullptr) throw Error("PipelineBuilder::" + call + ": " + registry_.unknown_class_message(kind, plugin));
  if (kind != entry->info.kind) {
    throw Error("PipelineBuilder::" + call + ": '" + plugin + "' is a " + entry->info.kind + ", not a " + kind);
  }
  ComponentConfig c;
  c.plugin = plugin;
  c.params = checked_params(call, *entry, params);
  c.where = "PipelineBuilder::" + call;
  return c;
}

PipelineBuilder& PipelineBuilder::field(const std::string& plugin, const ParamList& params) {
  config_.field = component("field", "field", plugin, params);
  has_field_ = true;
  return *this;
}

PipelineBuilder& PipelineBuilder::field_teacher(const std::string& plugin, const ParamList& params) {
  config_.field_teacher = component("field_teacher", "field", plugin, params);
  return *this;
}

PipelineBuilder& PipelineBuilder::trajectory(const std::string& plugin, const ParamList& params) {
  config_.trajectory = component("trajectory", "trajectory", plugin, params);
  has_trajectory_ = true;
  return *this;
}

PipelineBuilder& PipelineBuilder::goal_selector(const std::string& plugin, const ParamList& params) {
  config_.goal_selector = component("goal_selector", "goal_selector", plugin, params);
  has_goal_selector_ = true;
  return *this;
}

PipelineBuilder& PipelineBuilder::local_window(const Vec3& size) {
  if (!size.allFinite() || (size.array() <= 0.0).any()) {
    std::ostringstream s;
    s << "PipelineBuilder::local_window: expected three finite sizes > 0 (metres), got [" << size.transpose() << "]";
    throw Error(s.str());
  }
  config_.local_window_size = size;
  return *this;
}

PipelineBuilder& PipelineBuilder::robot_radius(double radius) {
  if (!std::isfinite(radius) || radius < 0.0) {
    throw Error("PipelineBuilder::robot_radius: expected a finite number >= 0 (metres), got " + std::to_string(radius));
  }
  config_.robot_radius = radius;
  return *this;
}

PipelineBuilder& PipelineBuilder::unknown_is_free(bool free) {
  config_.unknown_is_free = free;
  return *this;
}

PipelineBuilder& PipelineBuilder::stage(const std::string& name, const std::string& solver, const ParamList& solver_params) {
  if (name.empty()) throw Error("PipelineBuilder::stage: the stage needs a name");
  StageConfig s;
  s.name = name;
  s.solver = component("stage(" + name + ")", "solver", solver, solver_params);
  config_.stages.push_back(std::move(s));
  return *this;
}

PipelineBuilder& PipelineBuilder::cost(const std::string& term, double weight, const ParamList& params, bool constraint) {
  if (config_.stages.empty()) throw Error("PipelineBuilder::cost(" + term + "): call stage(...) before adding its costs");
  const std::string call = "cost(" + term + ")";
  if (!std::isfinite(weight) || weight <= 0.0) {
    throw Error("PipelineBuilder::" + call + ": expected a finite weight > 0, got " + std::to_string(weight));
  }
  const ComponentConfig c = component(call, "cost_term", term, params);
  CostConfig cost;
  cost.term = term;
  cost.weight = weight;
  cost.constraint = constraint;
  cost.params = c.params;
  cost.where = "PipelineBuilder::" + call + " in stage '" + config_.stages.back().name + "'";
  config_.stages.back().costs.push_back(std::move(cost));
  return *this;
}

PipelineConfig PipelineBuilder::build() const {
  std::string missing;
  if (!has_field_) missing += " field(...)";
  if (!has_trajectory_) missing += " trajectory(...)";
  if (!has_goal_selector_) missing += " goal_selector(...)";
  if (config_.stages.empty()) missing += " stage(...)";
  if (!missing.empty()) throw Error("PipelineBuilder::build: the pipeline has no" + missing);
  for (const StageConfig& s : config_.stages) {
    if (s.costs.empty()) throw Error("PipelineBuilder::build: stage '" + s.name + "' has no cost term (add cost(...))");
  }
  return config_;
}

}  // namespace c3to
