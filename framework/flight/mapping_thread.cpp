#include "mapping_thread.hpp"

#include <chrono>
#include <limits>

namespace c3to::flight {

namespace {
double ms_since(std::chrono::steady_clock::time_point begin) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
}
}  // namespace

MappingThread::MappingThread(MapUpdater& updater)
    : updater_(updater), completed_t_(-std::numeric_limits<double>::infinity()), thread_([this] { run(); }) {}

MappingThread::~MappingThread() { stop(); }

void MappingThread::submit(SensorScan scan, double t) {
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

void MappingThread::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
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
    const auto begin = std::chrono::steady_clock::now();
    updater_.integrate(job.first.cloud, job.first.sensor);
    const double integrate = ms_since(begin);
    const auto wait_begin = std::chrono::steady_clock::now();
    updater_.wait_until_current();
    const double wait = ms_since(wait_begin);
    std::lock_guard<std::mutex> lock(mutex_);
    integrate_ms_.push_back(integrate);
    wait_ms_.push_back(wait);
    completed_t_ = job.second;
    if (stopping_) return;
  }
}

}  // namespace c3to::flight
