#pragma once
// The training thread and its queue: scans are pushed from any thread, the worker takes every
// pending scan per round and runs the round function on them. A round that throws does not end
// training: its cause is handed to the failure function (which marks the published snapshot
// stale) and reported once, by the next wait_until_current() or check(); later scans train again.

#include "sample_source.hpp"

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace c3to::siren {

class TrainingWorker {
 public:
  using Round = std::function<void(const std::deque<Scan>&)>;
  using Failure = std::function<void(const std::string& cause)>;

  /// Both functions run on the training thread. `origin` prefixes the reported errors.
  TrainingWorker(std::string origin, Round round, Failure failure);
  /// Stops after the running round (which may poll stopping()) and joins.
  ~TrainingWorker();
  TrainingWorker(const TrainingWorker&) = delete;
  TrainingWorker& operator=(const TrainingWorker&) = delete;

  /// Queues a scan; the first call starts the thread.
  void push(Scan scan);
  /// Blocks until every pushed scan has been trained on, then check().
  void wait_until_current();
  /// Throws c3to::Error "<origin>: training failed: <cause>" for a failed round not yet reported
  /// (once per failure).
  void check();
  /// True once the thread runs (the first push).
  bool started();
  /// True when the destructor asks the round to end early.
  bool stopping();

 private:
  void run();

  std::string origin_;
  Round round_;
  Failure failure_;
  std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::deque<Scan> pending_;
  bool training_ = false, stopping_ = false;
  std::string unreported_;  // the newest failure nobody has been told of yet
  std::thread thread_;
};

}  // namespace c3to::siren
