// A flight's result: its status names and the statistics of its series (shared by fly(), the
// replay and FlightRecord, so in c3to_flight beside the loop core).

#include "c3to/flight.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace c3to {

const char* to_string(FlightStatus status) {
  switch (status) {
    case FlightStatus::kReachedGoal: return "reached_goal";
    case FlightStatus::kCollision: return "collision";
    case FlightStatus::kTimeLimit: return "time_limit";
    case FlightStatus::kNoProgress: return "no_progress";
    case FlightStatus::kOscillation: return "oscillation";
    case FlightStatus::kStartInCollision: return "start_in_collision";
    case FlightStatus::kDynamicLimits: return "dynamic_limits_exceeded";
    case FlightStatus::kNoGlobalPath: return "no_global_path";
  }
  return "?";
}

SeriesStats SeriesStats::of(std::vector<double> values) {
  SeriesStats s;
  s.count = static_cast<int>(values.size());
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  auto quantile = [&](double q) {
    const double position = q * static_cast<double>(values.size() - 1);
    const auto below = static_cast<std::size_t>(std::floor(position));
    const std::size_t above = std::min(below + 1, values.size() - 1);
    return values[below] + (position - static_cast<double>(below)) * (values[above] - values[below]);
  };
  s.median = quantile(0.5);
  s.p95 = quantile(0.95);
  s.max = values.back();
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  return s;
}

}  // namespace c3to
