#pragma once
// Real-time flights: mapping and training on their own thread. The simulation submits each
// scan; the thread integrates the newest one (older ones not yet started are dropped, as a
// busy mapper drops sensor frames) and waits until the field reflects it. The planner reads the
// field's newest snapshot meanwhile, never waiting.

#include "c3to/distance_field.hpp"
#include "c3to/sensor_sim.hpp"

#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace c3to::flight {

class MappingThread {
 public:
  explicit MappingThread(MapUpdater& updater);
  ~MappingThread();
  MappingThread(const MappingThread&) = delete;
  MappingThread& operator=(const MappingThread&) = delete;

  /// Queues `scan` taken at simulated time `t`, replacing a queued scan not yet started.
  void submit(SensorScan scan, double t);
  /// Simulated time of the newest scan the field reflects (-infinity before the first).
  double completed_scan_time() const;
  /// Finishes the scan in progress and joins the thread.
  void stop();
  /// Per integrated scan: integrate() and wait_until_current() wall times (after stop()).
  std::vector<double> integrate_ms() const;
  std::vector<double> wait_ms() const;
  int dropped() const;

 private:
  void run();

  MapUpdater& updater_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<std::pair<SensorScan, double>> pending_;
  bool stopping_ = false;
  double completed_t_;
  int dropped_ = 0;
  std::vector<double> integrate_ms_, wait_ms_;
  std::thread thread_;
};

}  // namespace c3to::flight
