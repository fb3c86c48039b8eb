#pragma once
// Real-time flights: mapping and training on their own thread. The simulation submits each
// scan; the thread integrates the newest one (older ones not yet started are dropped, as a
// busy mapper drops sensor frames) and waits until the field reflects it. The planner reads the
// field's newest snapshot meanwhile, never waiting.
//
// An error of the map updater (a c3to::Error from integrate() or wait_until_current(), e.g. a
// neural field's failed training round) does not end the thread: it is kept and rethrown once,
// on the simulation's thread, by the next submit() or by stop(), as the updaters themselves do
// in lock-step.

#include "c3to/distance_field.hpp"
#include "c3to/sensor_sim.hpp"

#include <condition_variable>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace c3to::flight {

class MappingThread {
 public:
  explicit MappingThread(MapUpdater& updater);
  /// Stops the thread; an unreported error is dropped (destructors do not throw).
  ~MappingThread();
  MappingThread(const MappingThread&) = delete;
  MappingThread& operator=(const MappingThread&) = delete;

  /// Queues `scan` taken at simulated time `t`, replacing a queued scan not yet started.
  /// Throws c3to::Error when an earlier scan failed (once per failure).
  void submit(SensorScan scan, double t);
  /// Simulated time of the newest scan the field reflects (-infinity before the first).
  double completed_scan_time() const;
  /// Blocks until the field reflects the scan of time `t` or a later one; throws an unreported
  /// error like submit() (also when that scan failed).
  void wait_until_completed(double t);
  /// Finishes the scan in progress (a queued one too) and joins the thread. Throws an
  /// unreported error like submit().
  void stop();
  /// Per integrated scan: integrate() and wait_until_current() wall times.
  std::vector<double> integrate_ms() const;
  std::vector<double> wait_ms() const;
  /// Scans replaced in the queue before the thread started them.
  int dropped() const;

 private:
  void run();
  void join();
  void rethrow_unreported();

  MapUpdater& updater_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable completed_;
  std::optional<std::pair<SensorScan, double>> pending_;
  bool stopping_ = false;
  double completed_t_;
  int dropped_ = 0;
  std::string unreported_;
  std::vector<double> integrate_ms_, wait_ms_;
  std::thread thread_;  // last: started once every member above exists
};

}  // namespace c3to::flight
