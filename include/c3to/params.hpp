#pragma once
// Declared, validated parameters: every plugin class states what it accepts, the host checks the
// pipeline YAML against that schema before the class is constructed, and `c3to plugins` prints the
// schema as a reference.

#include "c3to/types.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace c3to {

enum class ParamType {
  kBool,        ///< true / false
  kInt,         ///< 64-bit integer
  kDouble,      ///< real number
  kString,      ///< text, optionally restricted to a list of choices
  kVec3,        ///< three reals, written [x, y, z]
  kDoubleList,  ///< any number of reals, written [a, b, ...]
};

/// "bool", "int", "double", "string", "vec3", "list of double".
const char* to_string(ParamType type);

using ParamValue = std::variant<bool, std::int64_t, double, std::string, std::vector<double>>;

/// One declared parameter. Ranges are inclusive (the lower bound exclusive when set with
/// above()) and apply to kInt, kDouble and to every element of kVec3 and kDoubleList.
struct ParamSpec {
  std::string name;
  ParamType type = ParamType::kDouble;
  ParamValue default_value;
  std::string doc;                   ///< one line, shown by `c3to plugins`
  std::optional<double> min_value;   ///< no lower bound when empty
  std::optional<double> max_value;   ///< no upper bound when empty
  bool min_exclusive = false;        ///< the value must be > min_value (above())
  std::vector<std::string> choices;  ///< kString only; empty means any text
  /// kString only (declared with ParamSchema::path): a file path. A relative value is resolved
  /// against the directory of the file that names it (the pipeline); a value starting with
  /// `${` (a placeholder such as ${scenario} or ${pipeline_dir}) is left for substitution.
  bool is_path = false;
  /// The unit of the value ("m", "deg", "s", "MiB", ...), shown by `c3to plugins`; empty: none
  /// (a count, a factor, a choice).
  std::string unit;

  ParamSpec& min(double v) { min_value = v; min_exclusive = false; return *this; }
  /// An exclusive lower bound: the value must be > v ("> 0", "in (0, 60]" with max()).
  ParamSpec& above(double v) { min_value = v; min_exclusive = true; return *this; }
  ParamSpec& max(double v) { max_value = v; return *this; }
  ParamSpec& range(double lo, double hi) { min_value = lo; min_exclusive = false; max_value = hi; return *this; }
  ParamSpec& one_of(std::vector<std::string> allowed) { choices = std::move(allowed); return *this; }

  /// Empty when `value` satisfies type, range and choices; otherwise what was expected,
  /// e.g. "a double in [0, 10]".
  std::string check(const ParamValue& value) const;
  /// The expectation in words, e.g. "an int in [2, 1000]" or "one of: occupied, free, fixed".
  std::string expectation() const;
};

/// A value as a pipeline would write it: true, 3, 0.25, "text", [1, 2, 3].
std::string to_text(const ParamValue& value);

/// The parameters one plugin class accepts, in declaration order.
class ParamSchema {
 public:
  ParamSpec& flag(const std::string& name, bool default_value, const std::string& doc);
  ParamSpec& integer(const std::string& name, std::int64_t default_value, const std::string& doc);
  ParamSpec& real(const std::string& name, double default_value, const std::string& doc);
  ParamSpec& text(const std::string& name, const std::string& default_value, const std::string& doc);
  /// A file path (a kString with ParamSpec::is_path); empty by default means "none".
  ParamSpec& path(const std::string& name, const std::string& default_value, const std::string& doc);
  ParamSpec& vec3(const std::string& name, const Vec3& default_value, const std::string& doc);
  ParamSpec& reals(const std::string& name, std::vector<double> default_value, const std::string& doc);

  const ParamSpec* find(const std::string& name) const;
  const std::vector<ParamSpec>& specs() const { return specs_; }
  /// The declared name closest to `name` by edit distance, or "" when none is close.
  std::string closest(const std::string& name) const;

 private:
  ParamSpec& add(ParamSpec spec);
  std::vector<ParamSpec> specs_;
};

/// Validated parameter values handed to a plugin factory: every declared parameter is present
/// (given or defaulted), of its declared type and within its range.
class Params {
 public:
  Params() = default;
  /// All parameters at their defaults; `origin` names where the values come from in messages.
  static Params defaults(const ParamSchema& schema, std::string origin = "defaults");

  bool flag(const std::string& name) const;
  std::int64_t integer(const std::string& name) const;
  double real(const std::string& name) const;
  const std::string& text(const std::string& name) const;
  Vec3 vec3(const std::string& name) const;
  const std::vector<double>& reals(const std::string& name) const;

  bool has(const std::string& name) const { return values_.count(name) != 0; }
  void set(const std::string& name, ParamValue value) { values_[name] = std::move(value); }
  const std::map<std::string, ParamValue>& values() const { return values_; }

  /// Where these values come from, e.g. "pipeline.yaml: field.params"; prefixes plugin errors.
  const std::string& origin() const { return origin_; }
  void set_origin(std::string origin) { origin_ = std::move(origin); }

 private:
  const ParamValue& at(const std::string& name) const;
  std::map<std::string, ParamValue> values_;
  std::string origin_;
};

/// Command-line parameters ("key=value", a list as [x,y,z], e.g. from `--param`) of the class
/// `owner` (named in messages) set over `params`, each read as the same value in a pipeline file's params would be: its type and range
/// checked against `schema`, an unknown name refused with the closest known one, a key given
/// twice refused. Throws c3to::Error starting with `flag` (e.g. "--param").
Params params_from_assignments(const ParamSchema& schema, const std::string& owner,
                               const std::vector<std::string>& assignments, Params params, const std::string& flag);

/// Edit distance between two names (case-sensitive), used for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);
/// The candidate closest to `name`, or "" when none is within a third of its length (at least 2).
std::string closest_name(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace c3to
