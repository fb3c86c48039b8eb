#include "mapping_thread.hpp"
#include "c3to/timing.hpp"

#include "c3to/error.hpp"

#include <chrono>
#include <limits>

namespace c3to::flight {


MappingThread::MappingThread(MapUpdater& updater)
    : updater_(updater), completed_t_(-std::numeric_limits<double>::infinity()), thread_([this] { run(); }) {}

MappingThread::~MappingThread() { join(); }

void MappingThread::submit(SensorScan scan, double t) {
  rethrow_unreported();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (pending_) ++dropped_;
    pending_.emplace(std::move(scan), t);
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
    completed_.wait(lock, [&] { return completed_t_ >= t || !unreported_.empty() || !thread_.joinable(); });
  }
  rethrow_unreported();
}

void MappingThread::stop() {
  join();
  rethrow_unreported();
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

int MappingThread::dropped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return dropped_;
}

void MappingThread::run() {
  for (;;) {
    std::pair<SensorScan, double> job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || pending_.has_value(); });
      if (!pending_) return;  // stopping with nothing left
      job = std::move(*pending_);
      pending_.reset();
    }
    double integrate = 0.0, wait = 0.0;
    std::string failed;
    try {
      const auto begin = std::chrono::steady_clock::now();
      updater_.integrate_with_free_rays(job.first.cloud, job.first.free_ray_ends, job.first.sensor);
      integrate = ms_since(begin);
      const auto wait_begin = std::chrono::steady_clock::now();
      updater_.wait_until_current();
      wait = ms_since(wait_begin);
    } catch (const std::exception& e) {
      failed = e.what();
    }
    std::unique_lock<std::mutex> lock(mutex_);
    if (failed.empty()) {
      integrate_ms_.push_back(integrate);
      wait_ms_.push_back(wait);
      completed_t_ = job.second;
    } else if (unreported_.empty()) {
      unreported_ = "the scan of t = " + std::to_string(job.second) + " s: " + failed;
    }
    const bool done = stopping_ && !pending_;
    lock.unlock();
    completed_.notify_all();
    if (done) return;
  }
}

}  // namespace c3to::flight
