#include "c3to/params.hpp"

#include "c3to/error.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <type_traits>

namespace c3to {

const char* to_string(ParamType type) {
  switch (type) {
    case ParamType::kBool: return "bool";
    case ParamType::kInt: return "int";
    case ParamType::kDouble: return "double";
    case ParamType::kString: return "string";
    case ParamType::kVec3: return "vec3";
    case ParamType::kDoubleList: return "list of double";
  }
  return "?";
}

namespace {

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

bool in_range(const ParamSpec& spec, double v) {
  if (!std::isfinite(v)) return false;
  if (spec.min_value && (spec.min_exclusive ? v <= *spec.min_value : v < *spec.min_value)) return false;
  if (spec.max_value && v > *spec.max_value) return false;
  return true;
}

}  // namespace

std::string to_text(const ParamValue& value) {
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

std::string ParamSpec::expectation() const {
  std::string text;
  switch (type) {
    case ParamType::kBool: return "a bool (true or false)";
    case ParamType::kInt: text = "an int"; break;
    case ParamType::kDouble: text = "a finite double"; break;
    case ParamType::kString:
      if (choices.empty()) return is_path ? "a file path (relative to the file that names it)" : "a string";
      text = "one of:";
      for (std::size_t i = 0; i < choices.size(); ++i) text += (i ? ", " : " ") + choices[i];
      return text;
    case ParamType::kVec3: text = "three doubles [x, y, z]"; break;
    case ParamType::kDoubleList: text = "a list of doubles"; break;
  }
  if (min_value && max_value) {
    text += std::string(" in ") + (min_exclusive ? "(" : "[") + number_text(*min_value) + ", " +
            number_text(*max_value) + "]";
  } else if (min_value) {
    text += (min_exclusive ? " > " : " >= ") + number_text(*min_value);
  } else if (max_value) {
    text += " <= " + number_text(*max_value);
  }
  return text;
}

std::string ParamSpec::check(const ParamValue& value) const {
  bool ok = false;
  switch (type) {
    case ParamType::kBool: ok = std::holds_alternative<bool>(value); break;
    case ParamType::kInt:
      ok = std::holds_alternative<std::int64_t>(value) &&
           in_range(*this, static_cast<double>(std::get<std::int64_t>(value)));
      break;
    case ParamType::kDouble:
      ok = std::holds_alternative<double>(value) && in_range(*this, std::get<double>(value));
      break;
    case ParamType::kString:
      ok = std::holds_alternative<std::string>(value) &&
           (choices.empty() ||
            std::find(choices.begin(), choices.end(), std::get<std::string>(value)) != choices.end());
      break;
    case ParamType::kVec3:
    case ParamType::kDoubleList: {
      const auto* list = std::get_if<std::vector<double>>(&value);
      ok = list != nullptr && (type == ParamType::kDoubleList || list->size() == 3) &&
           std::all_of(list->begin(), list->end(), [this](double v) { return in_range(*this, v); });
      break;
    }
  }
  return ok ? std::string() : expectation();
}

ParamSpec& ParamSchema::add(ParamSpec spec) {
  if (find(spec.name) != nullptr) {
    throw Error("parameter '" + spec.name + "' declared twice");
  }
  specs_.push_back(std::move(spec));
  return specs_.back();
}

namespace {

ParamSpec make_spec(const std::string& name, ParamType type, ParamValue default_value, const std::string& doc) {
  ParamSpec spec;
  spec.name = name;
  spec.type = type;
  spec.default_value = std::move(default_value);
  spec.doc = doc;
  return spec;
}

}  // namespace

ParamSpec& ParamSchema::flag(const std::string& name, bool default_value, const std::string& doc) {
  return add(make_spec(name, ParamType::kBool, default_value, doc));
}
ParamSpec& ParamSchema::integer(const std::string& name, std::int64_t default_value, const std::string& doc) {
  return add(make_spec(name, ParamType::kInt, default_value, doc));
}
ParamSpec& ParamSchema::real(const std::string& name, double default_value, const std::string& doc) {
  return add(make_spec(name, ParamType::kDouble, default_value, doc));
}
ParamSpec& ParamSchema::text(const std::string& name, const std::string& default_value, const std::string& doc) {
  return add(make_spec(name, ParamType::kString, default_value, doc));
}
ParamSpec& ParamSchema::path(const std::string& name, const std::string& default_value, const std::string& doc) {
  ParamSpec& spec = text(name, default_value, doc);
  spec.is_path = true;
  return spec;
}
ParamSpec& ParamSchema::vec3(const std::string& name, const Vec3& default_value, const std::string& doc) {
  return add(make_spec(name, ParamType::kVec3,
                       std::vector<double>{default_value.x(), default_value.y(), default_value.z()}, doc));
}
ParamSpec& ParamSchema::reals(const std::string& name, std::vector<double> default_value, const std::string& doc) {
  return add(make_spec(name, ParamType::kDoubleList, std::move(default_value), doc));
}

const ParamSpec* ParamSchema::find(const std::string& name) const {
  for (const auto& spec : specs_) {
    if (spec.name == name) return &spec;
  }
  return nullptr;
}

std::string ParamSchema::closest(const std::string& name) const {
  std::vector<std::string> names;
  for (const auto& spec : specs_) names.push_back(spec.name);
  return closest_name(name, names);
}

Params Params::defaults(const ParamSchema& schema, std::string origin) {
  Params params;
  for (const auto& spec : schema.specs()) params.set(spec.name, spec.default_value);
  params.set_origin(std::move(origin));
  return params;
}

const ParamValue& Params::at(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) {
    throw Error(origin_ + ": parameter '" + name + "' was read but never declared by the plugin");
  }
  return it->second;
}

namespace {
template <class T>
const T& typed(const ParamValue& value, const std::string& origin, const std::string& name, const char* type) {
  if (const T* v = std::get_if<T>(&value)) return *v;
  throw Error(origin + ": parameter '" + name + "' is not a " + type);
}
}  // namespace

bool Params::flag(const std::string& name) const { return typed<bool>(at(name), origin_, name, "bool"); }
std::int64_t Params::integer(const std::string& name) const {
  return typed<std::int64_t>(at(name), origin_, name, "int");
}
double Params::real(const std::string& name) const {
  const ParamValue& v = at(name);
  if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  return typed<double>(v, origin_, name, "double");
}
const std::string& Params::text(const std::string& name) const {
  return typed<std::string>(at(name), origin_, name, "string");
}
const std::vector<double>& Params::reals(const std::string& name) const {
  return typed<std::vector<double>>(at(name), origin_, name, "list of double");
}
Vec3 Params::vec3(const std::string& name) const {
  const auto& list = reals(name);
  if (list.size() != 3) throw Error(origin_ + ": parameter '" + name + "' is not a vec3");
  return Vec3(list[0], list[1], list[2]);
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string closest_name(const std::string& name, const std::vector<std::string>& candidates) {
  const std::size_t limit = std::max<std::size_t>(2, name.size() / 3);
  std::string best;
  std::size_t best_distance = limit + 1;
  for (const auto& candidate : candidates) {
    const std::size_t d = edit_distance(name, candidate);
    if (d < best_distance) {
      best_distance = d;
      best = candidate;
    }
  }
  return best;
}

}  // namespace c3to
