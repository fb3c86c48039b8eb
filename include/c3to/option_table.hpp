#pragma once
// One table per plugin options struct: each option is written once, and the parameter schema,
// the copy from Params into the struct and the range check of a struct's values all come from
// that table.
//
// A plugin keeps its options in a plain struct whose members carry the defaults (documented
// there, as Ceres Solver's Solver::Options is) and binds each member once:
//
//   struct MyOptions {
//     double resolution = 0.2;            ///< metres: edge of the grid cells
//     Mode mode = Mode::kFast;            ///< how it searches
//   };
//
//   const c3to::OptionTable<MyOptions>& my_options() {
//     static const c3to::OptionTable<MyOptions> table = [] {
//       c3to::OptionTable<MyOptions> t;
//       t.add("resolution", &MyOptions::resolution, "m", "edge of the grid cells").min(0.01);
//       t.choice("mode", &MyOptions::mode, {{"fast", Mode::kFast}, {"exact", Mode::kExact}}, "how it searches");
//       return t;
//     }();
//     return table;
//   }
//
// and then declare(schema) lists the options with the struct's defaults, read(params) fills a
// struct from the parameters (which the host checked against that schema), and
// check(options, origin) refuses a struct (however it was made) whose values the schema would
// refuse: the schema's ranges are the one validation. Checks between options (min <= max) are the
// plugin's own code after read() or check().
//
// Members may be bool, any integer type, float or double, std::string, Vec3, std::vector<double>,
// or (with choice) any type compared with ==, such as an enum; a member of a member struct is
// bound with nested(&Options::part, &Part::member).

#include "c3to/error.hpp"
#include "c3to/params.hpp"

#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace c3to {

/// A member of a member struct of Options: (options.*outer).*inner.
template <class Options, class Part, class T>
struct NestedMember {
  Part Options::*outer;
  T Part::*inner;
};

template <class Options, class Part, class T>
NestedMember<Options, Part, T> nested(Part Options::*outer, T Part::*inner) {
  return {outer, inner};
}

namespace option_detail {

template <class Options, class T>
T& access(T Options::*member, Options& o) { return o.*member; }
template <class Options, class T>
const T& access(T Options::*member, const Options& o) { return o.*member; }
template <class Options, class Part, class T>
T& access(const NestedMember<Options, Part, T>& member, Options& o) { return (o.*member.outer).*member.inner; }
template <class Options, class Part, class T>
const T& access(const NestedMember<Options, Part, T>& member, const Options& o) {
  return (o.*member.outer).*member.inner;
}

/// The type of the member `Member` (T Options::* or NestedMember) points to.
template <class Options, class Member>
using member_t = std::decay_t<decltype(access(std::declval<Member>(), std::declval<Options&>()))>;

/// How a member type is written as a parameter value.
template <class T, class Enable = void>
struct Codec;

template <>
struct Codec<bool> {
  static constexpr ParamType type = ParamType::kBool;
  static ParamValue to(bool v) { return v; }
  static bool from(const ParamValue& v) { return std::get<bool>(v); }
};

template <class T>
struct Codec<T, std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool>>> {
  static constexpr ParamType type = ParamType::kInt;
  static ParamValue to(T v) { return static_cast<std::int64_t>(v); }
  static T from(const ParamValue& v) { return static_cast<T>(std::get<std::int64_t>(v)); }
};

template <class T>
struct Codec<T, std::enable_if_t<std::is_floating_point_v<T>>> {
  static constexpr ParamType type = ParamType::kDouble;
  static ParamValue to(T v) { return static_cast<double>(v); }
  static T from(const ParamValue& v) { return static_cast<T>(std::get<double>(v)); }
};

template <>
struct Codec<std::string> {
  static constexpr ParamType type = ParamType::kString;
  static ParamValue to(const std::string& v) { return v; }
  static std::string from(const ParamValue& v) { return std::get<std::string>(v); }
};

template <>
struct Codec<Vec3> {
  static constexpr ParamType type = ParamType::kVec3;
  static ParamValue to(const Vec3& v) { return std::vector<double>{v.x(), v.y(), v.z()}; }
  static Vec3 from(const ParamValue& v) {
    const auto& list = std::get<std::vector<double>>(v);
    return Vec3(list.at(0), list.at(1), list.at(2));
  }
};

template <>
struct Codec<std::vector<double>> {
  static constexpr ParamType type = ParamType::kDoubleList;
  static ParamValue to(const std::vector<double>& v) { return v; }
  static std::vector<double> from(const ParamValue& v) { return std::get<std::vector<double>>(v); }
};

}  // namespace option_detail

template <class Options>
class OptionTable {
 public:
  /// `defaults` gives every option's default (normally the struct's own initializers).
  explicit OptionTable(Options defaults = Options{}) : defaults_(std::move(defaults)) {}

  /// Binds `member` (T Options::* or nested(...)) to the parameter `name`, in `unit` (e.g. "m",
  /// "deg", "" for none), documented by the one line `doc`. Returns the parameter's spec, for
  /// .min(), .max(), .range() and .one_of().
  template <class Member>
  ParamSpec& add(const std::string& name, Member member, const std::string& unit, const std::string& doc) {
    using C = option_detail::Codec<option_detail::member_t<Options, Member>>;
    return bind(name, C::type, unit, doc, [member](const Options& o) { return C::to(option_detail::access(member, o)); },
                [member](Options& o, const ParamValue& v) {
                  option_detail::access(member, o) = C::from(v);
                  return true;
                });
  }

  /// As add(), for a floating-point member whose value `none` (e.g. infinity: no limit) is
  /// written as the parameter value `param_none` (e.g. 0), which the schema can check.
  template <class Member>
  ParamSpec& add_none(const std::string& name, Member member, const std::string& unit, const std::string& doc,
                      double param_none, option_detail::member_t<Options, Member> none) {
    using M = option_detail::member_t<Options, Member>;
    using C = option_detail::Codec<M>;
    return bind(
        name, C::type, unit, doc,
        [member, none, param_none](const Options& o) {
          const M& v = option_detail::access(member, o);
          return v == none ? ParamValue(param_none) : C::to(v);
        },
        [member, none, param_none](Options& o, const ParamValue& v) {
          option_detail::access(member, o) = std::get<double>(v) == param_none ? none : C::from(v);
          return true;
        });
  }

  /// A string parameter whose values name values of `member` (an enum, a bool, ...); the schema's
  /// choices are the names in this order.
  template <class Member>
  ParamSpec& choice(const std::string& name, Member member,
                    std::vector<std::pair<std::string, option_detail::member_t<Options, Member>>> values,
                    const std::string& doc) {
    std::vector<std::string> names;
    for (const auto& entry : values) names.push_back(entry.first);
    ParamSpec& spec = bind(
        name, ParamType::kString, "", doc,
        [member, values](const Options& o) -> ParamValue {
          for (const auto& entry : values) {
            if (option_detail::access(member, o) == entry.second) return entry.first;
          }
          return std::string("(a value without a name)");  // refused by the choices
        },
        [member, values](Options& o, const ParamValue& v) {
          for (const auto& entry : values) {
            if (std::get<std::string>(v) != entry.first) continue;
            option_detail::access(member, o) = entry.second;
            return true;
          }
          return false;  // no such name
        });
    spec.one_of(std::move(names));
    return spec;
  }

  /// A file path (ParamSpec::is_path) held in a std::string member; empty means none.
  template <class Member>
  ParamSpec& path(const std::string& name, Member member, const std::string& doc) {
    ParamSpec& spec = add(name, member, "", doc);
    spec.is_path = true;
    return spec;
  }

  /// Lists every option, in binding order, with the defaults' values.
  void declare(ParamSchema& schema) const {
    for (const Binding& b : bindings_) {
      ParamSpec& spec = add_to(schema, b.spec);
      spec.min_value = b.spec.min_value;
      spec.max_value = b.spec.max_value;
      spec.min_exclusive = b.spec.min_exclusive;
      spec.choices = b.spec.choices;
      spec.is_path = b.spec.is_path;
      spec.unit = b.spec.unit;
    }
  }

  /// The defaults with every option set from `params`. The host has checked them against
  /// declare()'s schema; values set past it (in code) are copied as they are, and check() is
  /// what refuses them.
  Options read(const Params& params) const {
    Options o = defaults_;
    for (const Binding& b : bindings_) {
      const auto it = params.values().find(b.spec.name);
      if (it == params.values().end()) {
        throw Error(params.origin() + ": parameter '" + b.spec.name + "' missing (the schema declares it)");
      }
      ParamValue value = it->second;
      // As Params::real() does, an int stands for a double.
      if (const auto* i = std::get_if<std::int64_t>(&value); i && b.spec.type == ParamType::kDouble) {
        value = static_cast<double>(*i);
      }
      bool ok = false;
      try {
        ok = b.set(o, value);
      } catch (const std::exception&) {
        ok = false;  // a value of another type (bad_variant_access), a vec3 of another length
      }
      if (!ok) {
        throw Error(params.origin() + ": '" + b.spec.name + "' must be " + b.spec.expectation() + ", got " +
                    to_text(value));
      }
    }
    return o;
  }

  /// Throws c3to::Error "<origin>: '<name>' must be <what the schema accepts>, got <value>" for
  /// the first option whose value the schema refuses.
  void check(const Options& o, const std::string& origin) const {
    for (const Binding& b : bindings_) {
      const ParamValue value = b.get(o);
      const std::string problem = b.spec.check(value);
      if (!problem.empty()) {
        throw Error(origin + ": '" + b.spec.name + "' must be " + problem + ", got " + to_text(value));
      }
    }
  }

  const Options& defaults() const { return defaults_; }

 private:
  struct Binding {
    ParamSpec spec;
    std::function<ParamValue(const Options&)> get;
    /// false when the value is of another type or names no choice
    std::function<bool(Options&, const ParamValue&)> set;
  };

  ParamSpec& bind(const std::string& name, ParamType type, const std::string& unit, const std::string& doc,
                  std::function<ParamValue(const Options&)> get, std::function<bool(Options&, const ParamValue&)> set) {
    for (const Binding& b : bindings_) {
      if (b.spec.name == name) throw Error("option '" + name + "' bound twice");
    }
    Binding b{ParamSpec{}, std::move(get), std::move(set)};
    b.spec.name = name;
    b.spec.type = type;
    b.spec.default_value = b.get(defaults_);
    b.spec.doc = doc;
    b.spec.unit = unit;
    bindings_.push_back(std::move(b));
    return bindings_.back().spec;
  }

  static ParamSpec& add_to(ParamSchema& schema, const ParamSpec& spec) {
    const ParamValue& v = spec.default_value;
    switch (spec.type) {
      case ParamType::kBool: return schema.flag(spec.name, std::get<bool>(v), spec.doc);
      case ParamType::kInt: return schema.integer(spec.name, std::get<std::int64_t>(v), spec.doc);
      case ParamType::kDouble: return schema.real(spec.name, std::get<double>(v), spec.doc);
      case ParamType::kString: return schema.text(spec.name, std::get<std::string>(v), spec.doc);
      case ParamType::kVec3: return schema.vec3(spec.name, option_detail::Codec<Vec3>::from(v), spec.doc);
      case ParamType::kDoubleList: return schema.reals(spec.name, std::get<std::vector<double>>(v), spec.doc);
    }
    throw Error("option '" + spec.name + "': unknown type");
  }

  Options defaults_;
  std::deque<Binding> bindings_;  // a deque: the specs add() returns stay where they are
};

}  // namespace c3to
