#pragma once
// The options of the analytic_field class, each bound once to its parameter in
// analytic_options(): the schema, the copy from parameters and the range check come from that
// table.

#include <c3to/option_table.hpp>

#include <string>

namespace c3to::analytic_field {

struct AnalyticOptions {
  /// YAML file with a 'world:' list of primitives; empty with `world` empty too (the default):
  /// the ground truth of the scenario planned, flown or benchmarked.
  std::string world_file;
  std::string world;               ///< the same list as inline YAML text, used when world_file is empty
  /// Metres: the field's bounds, outside which points read kOutside; bounds_max == bounds_min
  /// (the default): unbounded, every finite point reads kObserved.
  Vec3 bounds_min = Vec3::Zero();
  Vec3 bounds_max = Vec3::Zero();
};

inline const OptionTable<AnalyticOptions>& analytic_options() {
  using O = AnalyticOptions;
  static const OptionTable<O> table = [] {
    OptionTable<O> t;
    t.path("world_file", &O::world_file,
           "YAML file with a 'world:' list of primitives (a scenario file listing them works); empty (the default) "
           "with `world` empty too: the ground truth of the scenario planned, flown or benchmarked");
    t.add("world", &O::world, "", "the same list as inline YAML text, used when world_file is empty");
    t.add("bounds_min", &O::bounds_min, "m",
          "lower corner of the field's bounds, outside which points read status outside (with the exact distance); "
          "with bounds_max = bounds_min (the default) the field is unbounded: every finite point reads observed, and "
          "bounds() reports the primitives' box (planes clipped to +-50 m) for sizing grids and slices");
    t.add("bounds_max", &O::bounds_max, "m", "upper corner of the field's bounds (see bounds_min)");
    return t;
  }();
  return table;
}

}  // namespace c3to::analytic_field
