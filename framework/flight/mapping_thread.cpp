#include "c3to/mapping_thread.hpp"

#include "c3to/error.hpp"
#include "c3to/timing.hpp"

#include <chrono>
#include <limits>

namespace c3to::flight {

MappingThread::MappingThread(MapUpdater& updater, MappingThreadOptions options)
    : updater_(updater), options_(std::move(options)), completed_t_(-std::numeric_limits<double>::infinity()) {
  if (options_.queue_length < 1) {
    throw Error("mapping thread: queue_length must be >= 1, got " + std::to_string(options_.queue_length));
  }
  thread_ = std::thread([this] { run(); });
}

MappingThread::~MappingThread() { join(); }

void MappingThread::submit(SensorScan scan, double t) {
  rethrow_unreported();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (static_cast<int>(queue_.size()) >= options_.queue_length) {
      queue_.pop_front();  // the mapper is behind: the newest count
      ++dropped_;
    }
    queue_.push_back({std::move(scan), t});
  }
  wake_.notify_one();
}

double MappingThread::completed_scan_time() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return completed_t_;
}

void MappingThread::wait_until_completed(double t) {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    completed_.wait(lock, [&] { return completed_t_ >= t || !unreported_.empty() || finished_; });
  }
  rethrow_unreported();
}

void MappingThread::stop() {
  join();
  rethrow_unreported();
}

void MappingThread::detach() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    detached_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.detach();
}

void MappingThread::join() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
}

void MappingThread::rethrow_unreported() {
  std::string cause;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    cause.swap(unreported_);
  }
  if (!cause.empty()) throw Error("mapping thread: " + cause);
}

std::vector<double> MappingThread::integrate_ms() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return integrate_ms_;
}

std::vector<double> MappingThread::wait_ms() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return wait_ms_;
}

long MappingThread::integrated() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return integrated_;
}

int MappingThread::dropped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return dropped_;
}

void MappingThread::run() {
  using Clock = std::chrono::steady_clock;
  const bool periodic = options_.every_period && options_.period_s > 0.0;
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options_.period_s));
  auto next = Clock::now() + period;
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    const auto ready = [this] { return detached_ || stopping_ || !queue_.empty(); };
    if (periodic) {
      wake_.wait_until(lock, next, ready);
    } else {
      wake_.wait(lock, ready);
    }
    if (detached_ || (stopping_ && queue_.empty())) break;
    if (!queue_.empty()) {
      const Job job = std::move(queue_.front());
      queue_.pop_front();
      lock.unlock();
      integrate(job);  // takes the lock for what it records
      lock.lock();
    }
    if (periodic && !stopping_ && !detached_ && Clock::now() >= next) {
      const long integrated = integrated_;
      const double newest = completed_t_;
      lock.unlock();
      options_.every_period(integrated, newest);
      next = Clock::now() + period;
      lock.lock();
    }
  }
  finished_ = true;
  lock.unlock();
  completed_.notify_all();
}

void MappingThread::integrate(const Job& job) {
  double integrate = 0.0, wait = 0.0;
  std::string failed;
  try {
    const auto begin = std::chrono::steady_clock::now();
    updater_.integrate_with_free_rays(job.scan.cloud, job.scan.free_ray_ends, job.scan.sensor);
    integrate = ms_since(begin);
    const auto wait_begin = std::chrono::steady_clock::now();
    updater_.wait_until_current();
    wait = ms_since(wait_begin);
  } catch (const std::exception& e) {
    failed = e.what();
  }
  if (!failed.empty() && options_.on_error) options_.on_error(failed);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (failed.empty()) {
      if (options_.record_times) {
        integrate_ms_.push_back(integrate);
        wait_ms_.push_back(wait);
      }
      ++integrated_;
      completed_t_ = job.t;
    } else if (!options_.on_error && unreported_.empty()) {
      unreported_ = "the scan of t = " + std::to_string(job.t) + " s: " + failed;
    }
  }
  completed_.notify_all();
}

}  // namespace c3to::flight
