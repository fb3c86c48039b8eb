#pragma once
// Wall-clock intervals for the timings c3to reports (loop, map update, training), header-only so
// that plugins use the same clock and unit.

#include <chrono>

namespace c3to {

/// Milliseconds of std::chrono::steady_clock since `begin`.
inline double ms_since(std::chrono::steady_clock::time_point begin) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
}

}  // namespace c3to
