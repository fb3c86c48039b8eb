#include "c3to/flight_record.hpp"

#include "c3to/error.hpp"

#include <algorithm>
#include <limits>

namespace c3to::flight {

FlightRecord::FlightRecord(FlightResult& result) : result_(result) {
  result_.min_clearance_m = std::numeric_limits<double>::infinity();
}

void FlightRecord::add(const FlightSample& sample) {
  FlightResult& r = result_;
  if (sample.field_status != PointStatus::kObserved) ++unknown_samples_;
  clearance_sum_ += sample.clearance_m;
  r.min_clearance_m = std::min(r.min_clearance_m, sample.clearance_m);
  const double speed = sample.state.velocity.norm();
  const double acceleration = sample.state.acceleration.norm();
  r.max_velocity = std::max(r.max_velocity, speed);
  r.max_acceleration = std::max(r.max_acceleration, acceleration);
  if (speed > r.v_max * (1.0 + 1e-6) || acceleration > r.a_max * (1.0 + 1e-6)) ++r.dynamic_limit_violations;
  r.time_s = sample.t;
  r.samples.push_back(sample);
}

void FlightRecord::finish(std::chrono::steady_clock::time_point wall_begin) {
  FlightResult& r = result_;
  if (r.samples.empty()) throw Error("a flight record without samples has no figures");
  const double n = static_cast<double>(r.samples.size());
  r.mean_clearance_m = clearance_sum_ / n;
  r.unknown_share = static_cast<double>(unknown_samples_) / n;
  r.loop_time_ms = SeriesStats::of(loop_ms);
  r.map_update_ms = SeriesStats::of(map_update_ms);
  r.training_ms = SeriesStats::of(training_ms);
  r.snapshot_age_s = SeriesStats::of(snapshot_age_s);
  r.region_update_ms = SeriesStats::of(region_update_ms);
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_begin).count();
}

}  // namespace c3to::flight
