#include "training_worker.hpp"

#include <c3to/error.hpp>

namespace c3to::siren {

TrainingWorker::TrainingWorker(std::string origin, Round round, Failure failure)
    : origin_(std::move(origin)), round_(std::move(round)), failure_(std::move(failure)) {}

TrainingWorker::~TrainingWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void TrainingWorker::push(Scan scan) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.push_back(std::move(scan));
    if (!thread_.joinable()) thread_ = std::thread([this] { run(); });
  }
  wake_.notify_all();
}

void TrainingWorker::wait_until_current() {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    idle_.wait(lock, [this] { return pending_.empty() && !training_; });
  }
  check();
}

void TrainingWorker::check() {
  std::string cause;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    cause.swap(unreported_);
  }
  if (!cause.empty()) throw Error(cause);
}

bool TrainingWorker::started() {
  std::lock_guard<std::mutex> lock(mutex_);
  return thread_.joinable();
}

bool TrainingWorker::stopping() {
  std::lock_guard<std::mutex> lock(mutex_);
  return stopping_;
}

void TrainingWorker::run() {
  for (;;) {
    std::deque<Scan> scans;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !pending_.empty(); });
      if (stopping_) return;
      scans.swap(pending_);
      training_ = true;
    }
    std::string failed;
    try {
      round_(scans);
    } catch (const std::exception& e) {
      failed = origin_ + ": training failed: " + e.what();
    }
    if (!failed.empty()) {
      try {
        failure_(failed);
      } catch (const std::exception& e) {
        failed += "; and then: " + std::string(e.what());
      }
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!failed.empty()) unreported_ = failed;
      training_ = false;
    }
    idle_.notify_all();
  }
}

}  // namespace c3to::siren
