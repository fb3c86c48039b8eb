#pragma once
// The options of the quintic_polynomial trajectory, each bound once to its parameter in
// quintic_options(): the schema, the copy from parameters and the range check come from it.

#include <c3to/option_table.hpp>

#include <cstdint>

namespace c3to_quintic {

struct QuinticOptions {
  /// Polynomial degree per axis, in [1, 9] (the paper: 5); the constant term is fixed.
  std::int64_t degree = 5;
};

inline const c3to::OptionTable<QuinticOptions>& quintic_options() {
  static const c3to::OptionTable<QuinticOptions> table = [] {
    c3to::OptionTable<QuinticOptions> t;
    t.add("degree", &QuinticOptions::degree, "", "polynomial degree per axis (the paper: 5); the constant term is fixed")
        .range(1, 9);
    return t;
  }();
  return table;
}

}  // namespace c3to_quintic
