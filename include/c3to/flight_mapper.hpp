#pragma once
// A closed loop's mapping: each scan goes to the field's map updater, either in lock-step on the
// caller's thread (integrate, then wait until the field reflects it: a simulation or a replay
// that must not depend on the machine's speed) or in real time on a mapping thread of its own
// (the newest scan integrated, older ones not yet started dropped, as a busy mapper drops
// sensor frames; the planner meanwhile reads the newest snapshot). c3to::fly and `c3to replay`
// map through it.

#include "c3to/distance_field.hpp"
#include "c3to/sensor_sim.hpp"

#include <memory>
#include <vector>

namespace c3to::flight {

class FlightRecord;
class MappingThread;  // c3to/mapping_thread.hpp

class Mapper {
 public:
  /// `updater` null: a field that takes no scans (submit() does nothing). `realtime`: on a
  /// thread of its own.
  Mapper(MapUpdater* updater, bool realtime);
  ~Mapper();
  Mapper(const Mapper&) = delete;
  Mapper& operator=(const Mapper&) = delete;

  bool maps() const { return updater_ != nullptr; }
  bool realtime() const { return thread_ != nullptr; }
  /// Integrates `scan`, taken at time `t` (seconds on the caller's clock). Throws the map
  /// updater's c3to::Error (in real time: an earlier scan's, once).
  void submit(SensorScan scan, double t);
  /// The time of the newest scan the field reflects (-infinity before the first).
  double reflected_time() const;
  /// Blocks until the field reflects the scan of time `t` or a later one (lock-step: it does).
  void wait_until_reflected(double t);
  /// Finishes the scan in progress (real time), then writes into `record`'s result the scans
  /// submitted and dropped, and into `record` the integrate and wait times per scan.
  void finish(FlightRecord& record);

 private:
  MapUpdater* updater_;
  std::unique_ptr<MappingThread> thread_;
  int scans_ = 0;
  double reflected_t_;
  std::vector<double> integrate_ms_, wait_ms_;  // lock-step
};

}  // namespace c3to::flight
