#pragma once
// Mapping on a thread of its own: scans are submitted from the caller's thread (the simulation of
// a real-time flight, a ROS node's spin loop) and integrated into a field's map updater on the
// mapping thread, each until the field reflects it (MapUpdater::wait_until_current: a SIREN's
// training round). The planner reads the field's newest snapshot meanwhile, never waiting.
// c3to::fly (FlightOptions::realtime) and the ROS mapping and planner nodes map through it.
//
// Queue policy: at most `queue_length` scans wait while one is integrated; a scan submitted to a
// full queue pushes out the oldest waiting one, which is never integrated (counted by dropped()),
// as a busy mapper drops sensor frames. The default, 1, keeps only the newest: a field slower
// than its sensor then lags by one integration, not by a queue that grows for as long as it is
// slower (integrating every scan would map ever older data). The ROS nodes wait for 2, as their
// cloud queue does: two clouds that arrive in one spin are both mapped, a lasting lag still drops.
//
// Errors: an error of the map updater (an exception from integrate() or wait_until_current(),
// e.g. a neural field's failed training round) does not end the thread. Without `on_error` the
// first one is kept and rethrown once as c3to::Error on the caller's thread, by the next
// submit(), wait_until_completed() or stop() (as the updaters themselves do in lock-step); with
// it, each is handed to on_error on the mapping thread (a node logs it and maps on).
//
//   flight::MappingThread mapping(updater);        // only the newest scan waits
//   mapping.submit(std::move(scan), t);            // from the simulation's thread
//   mapping.wait_until_completed(t);               // until the field reflects it
//   mapping.stop();                                // finishes the queue, rethrows an error

#include "c3to/distance_field.hpp"
#include "c3to/sensor_sim.hpp"

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace c3to::flight {

struct MappingThreadOptions {
  /// Scans that wait while one is integrated (default 1: only the newest), >= 1. See the queue
  /// policy above.
  int queue_length = 1;
  /// Called on the mapping thread with an updater's error message (exception::what()) instead
  /// of keeping it for the caller (default: none, the error is rethrown). Must not throw.
  std::function<void(const std::string& what)> on_error;
  /// Called on the mapping thread every `period_s` seconds of wall time (default 0: never),
  /// between map updates (so the field reflects exactly the scans integrated), with the number
  /// of scans integrated so far and the time of the newest (-infinity before the first). Not
  /// called once stop() or detach() began. Must not throw.
  double period_s = 0.0;
  std::function<void(long integrated, double newest_t)> every_period;
  /// Keep each integrated scan's wall times (integrate_ms(), wait_ms(); default true). A node
  /// that maps for hours sets false: the lists would grow for as long as it runs.
  bool record_times = true;
};

class MappingThread {
 public:
  explicit MappingThread(MapUpdater& updater, MappingThreadOptions options = {});
  /// Stops as stop() does; an unreported error is dropped (destructors do not throw).
  ~MappingThread();
  MappingThread(const MappingThread&) = delete;
  MappingThread& operator=(const MappingThread&) = delete;

  /// Queues `scan` taken at time `t` (simulated seconds, a ROS stamp), pushing out the oldest
  /// waiting scan when queue_length wait already. Throws c3to::Error when an earlier scan failed
  /// (once per failure; the scan is not queued then).
  void submit(SensorScan scan, double t);
  /// Time of the newest scan the field reflects (-infinity before the first).
  double completed_scan_time() const;
  /// Blocks until the field reflects the scan of time `t` or a later one, or the thread ended;
  /// throws an unreported error like submit() (also when that scan failed).
  void wait_until_completed(double t);
  /// Integrates the scan in progress and the waiting ones, then joins the thread. Throws an
  /// unreported error like submit().
  void stop();
  /// Lets the thread end after its current operation without waiting for it, and drops the
  /// waiting scans: for a process that exits next (a ROS node on SIGINT, which must not wait
  /// out a training round). That operation still uses this object and the updater, so both
  /// must outlive it: the process exits instead of destroying them.
  void detach();

  /// Per integrated scan: integrate() and wait_until_current() wall times (record_times).
  std::vector<double> integrate_ms() const;
  std::vector<double> wait_ms() const;
  /// Scans integrated, without error.
  long integrated() const;
  /// Scans pushed out of the queue before the thread started them.
  int dropped() const;

 private:
  struct Job {
    SensorScan scan;
    double t;
  };
  void run();
  void integrate(const Job& job);
  void join();
  void rethrow_unreported();

  MapUpdater& updater_;
  const MappingThreadOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable completed_;
  std::deque<Job> queue_;
  bool stopping_ = false;  // stop(): finish the queue, then end
  bool detached_ = false;  // detach(): end after the current operation
  bool finished_ = false;  // the thread left run()
  double completed_t_;
  long integrated_ = 0;
  int dropped_ = 0;
  std::string unreported_;
  std::vector<double> integrate_ms_, wait_ms_;
  std::thread thread_;  // last: started once every member above exists
};

}  // namespace c3to::flight
