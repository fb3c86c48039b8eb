// The mapping thread (c3to/mapping_thread.hpp) on a scripted map updater: the queue policy
// (only the newest, or the newest two, wait; the others are dropped and counted), the time of
// the scan the field reflects, an updater's error handed to the caller's thread once (or to
// on_error), the periodic hook, and how stop() and detach() end the thread. Run under
// ThreadSanitizer too (C3TO_SANITIZE=thread). No timing asserts: the gate decides the order.

#include "c3to/mapping_thread.hpp"

#include "c3to/error.hpp"

#include <gtest/gtest.h>

#include <condition_variable>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

namespace c3to {
namespace {

constexpr double kNone = -std::numeric_limits<double>::infinity();

// integrate() blocks until the test opens the gate for it; each scan is tagged by its size.
// wait_until_current() counts the scans it was called after.
class GatedUpdater final : public MapUpdater {
 public:
  IntegrationReport integrate(const PointCloud& cloud, const Pose&) override {
    std::unique_lock<std::mutex> lock(mutex_);
    started_.push_back(cloud.size());
    changed_.notify_all();
    changed_.wait(lock, [&] { return opened_ >= started_.size(); });
    if (cloud.size() == kFailing) throw Error("scripted failure");
    return {};
  }
  void wait_until_current() override {
    std::lock_guard<std::mutex> lock(mutex_);
    ++waited_;
  }
  void open(std::size_t n = 1) {
    std::lock_guard<std::mutex> lock(mutex_);
    opened_ += n;
    changed_.notify_all();
  }
  void wait_started(std::size_t n) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return started_.size() >= n; });
  }
  std::vector<std::size_t> started() {
    std::lock_guard<std::mutex> lock(mutex_);
    return started_;
  }
  std::size_t waited() {
    std::lock_guard<std::mutex> lock(mutex_);
    return waited_;
  }
  static constexpr std::size_t kFailing = 99;

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::size_t> started_;
  std::size_t opened_ = 0, waited_ = 0;
};

SensorScan scan_of(std::size_t points) {
  SensorScan s;
  s.cloud.points.assign(points, Vec3::Zero());
  return s;
}

TEST(MappingThread, IntegratesTheNewestScanAndDropsStaleOnes) {
  GatedUpdater updater;
  flight::MappingThread mapping(updater);
  EXPECT_EQ(mapping.completed_scan_time(), kNone);
  mapping.submit(scan_of(1), 0.1);
  updater.wait_started(1);  // busy with the first scan
  mapping.submit(scan_of(2), 0.2);
  mapping.submit(scan_of(3), 0.3);  // replaces the second, never started
  mapping.submit(scan_of(4), 0.4);  // replaces the third
  EXPECT_EQ(mapping.completed_scan_time(), kNone);
  updater.open();
  updater.wait_started(2);
  EXPECT_EQ(mapping.completed_scan_time(), 0.1);
  updater.open();
  mapping.stop();
  EXPECT_EQ(mapping.completed_scan_time(), 0.4);
  EXPECT_EQ(updater.started(), (std::vector<std::size_t>{1, 4}));
  EXPECT_EQ(updater.waited(), 2u) << "each scan is waited for until the field reflects it";
  EXPECT_EQ(mapping.dropped(), 2);
  EXPECT_EQ(mapping.integrated(), 2);
  EXPECT_EQ(mapping.integrate_ms().size(), 2u);
  EXPECT_EQ(mapping.wait_ms().size(), 2u);
}

TEST(MappingThread, ALongerQueueKeepsTheNewestScansInOrder) {
  GatedUpdater updater;
  flight::MappingThreadOptions options;
  options.queue_length = 2;
  options.record_times = false;
  flight::MappingThread mapping(updater, options);
  mapping.submit(scan_of(1), 0.1);
  updater.wait_started(1);
  for (std::size_t i = 2; i <= 5; ++i) mapping.submit(scan_of(i), 0.1 * static_cast<double>(i));  // 2 and 3 pushed out
  updater.open(3);
  mapping.stop();
  EXPECT_EQ(updater.started(), (std::vector<std::size_t>{1, 4, 5}));
  EXPECT_EQ(mapping.dropped(), 2);
  EXPECT_EQ(mapping.integrated(), 3);
  EXPECT_EQ(mapping.completed_scan_time(), 0.5);
  EXPECT_TRUE(mapping.integrate_ms().empty()) << "record_times: false keeps no times";
  EXPECT_TRUE(mapping.wait_ms().empty());
}

TEST(MappingThread, RefusesAnEmptyQueue) {
  GatedUpdater updater;
  flight::MappingThreadOptions options;
  options.queue_length = 0;
  try {
    flight::MappingThread mapping(updater, options);
    FAIL() << "a queue of 0 scans was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("queue_length must be >= 1"), std::string::npos) << e.what();
  }
}

TEST(MappingThread, AnUpdatersErrorIsReportedOnceAndMappingGoesOn) {
  GatedUpdater updater;
  flight::MappingThread mapping(updater);
  mapping.submit(scan_of(GatedUpdater::kFailing), 0.1);
  updater.wait_started(1);
  mapping.submit(scan_of(5), 0.2);  // queued while the failing scan is still held at the gate
  updater.open();                   // the first scan fails ...
  updater.wait_started(2);          // ... and is recorded before the thread starts the next
  try {
    mapping.submit(scan_of(6), 0.3);  // not queued: the error comes first
    FAIL() << "the failed scan was not reported";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("scripted failure"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("t = 0.1"), std::string::npos) << e.what();
  }
  updater.open();
  EXPECT_NO_THROW(mapping.stop());  // reported once only
  EXPECT_EQ(mapping.completed_scan_time(), 0.2);
  EXPECT_EQ(mapping.integrated(), 1);
  EXPECT_EQ(updater.started(), (std::vector<std::size_t>{GatedUpdater::kFailing, 5}));
}

TEST(MappingThread, WaitingForAFailedScanRethrowsItsError) {
  GatedUpdater updater;
  flight::MappingThread mapping(updater);
  mapping.submit(scan_of(GatedUpdater::kFailing), 0.1);
  updater.open();
  EXPECT_THROW(mapping.wait_until_completed(0.1), Error);
  EXPECT_EQ(mapping.completed_scan_time(), kNone);
  EXPECT_NO_THROW(mapping.stop());
}

TEST(MappingThread, WaitUntilCompletedReturnsOnceTheFieldReflectsTheScan) {
  GatedUpdater updater;
  flight::MappingThread mapping(updater);
  mapping.submit(scan_of(1), 0.1);
  mapping.submit(scan_of(2), 0.2);  // waits (or replaces nothing: the first may not have started)
  updater.open(2);
  mapping.wait_until_completed(0.2);
  EXPECT_EQ(mapping.completed_scan_time(), 0.2);
  mapping.wait_until_completed(0.15);  // an earlier time: reflected already
  mapping.stop();
  mapping.wait_until_completed(1.0);  // the thread ended: nothing to wait for
  EXPECT_EQ(mapping.completed_scan_time(), 0.2);
}

TEST(MappingThread, OnErrorTakesTheErrorsOnTheMappingThread) {
  GatedUpdater updater;
  std::mutex mutex;
  std::vector<std::string> errors;
  flight::MappingThreadOptions options;
  options.on_error = [&](const std::string& what) {
    std::lock_guard<std::mutex> lock(mutex);
    errors.push_back(what);
  };
  flight::MappingThread mapping(updater, options);
  mapping.submit(scan_of(GatedUpdater::kFailing), 0.1);
  updater.open();
  updater.wait_started(1);
  mapping.submit(scan_of(2), 0.2);
  updater.open();
  mapping.wait_until_completed(0.2);  // no rethrow: on_error had it
  mapping.submit(scan_of(GatedUpdater::kFailing), 0.3);
  updater.open();
  EXPECT_NO_THROW(mapping.stop());
  EXPECT_EQ(errors, (std::vector<std::string>{"scripted failure", "scripted failure"}));
  EXPECT_EQ(mapping.integrated(), 1);
  EXPECT_EQ(mapping.completed_scan_time(), 0.2);
}

TEST(MappingThread, ThePeriodicHookSeesTheScansIntegratedSoFar) {
  GatedUpdater updater;
  std::mutex mutex;
  std::condition_variable called;
  std::vector<std::pair<long, double>> calls;  // (integrated, newest_t) per call
  flight::MappingThreadOptions options;
  options.period_s = 0.001;
  options.every_period = [&](long integrated, double newest_t) {
    std::lock_guard<std::mutex> lock(mutex);
    calls.emplace_back(integrated, newest_t);
    called.notify_all();
  };
  const auto wait_for = [&](auto done) {
    std::unique_lock<std::mutex> lock(mutex);
    called.wait(lock, [&] { return done(calls); });
  };
  flight::MappingThread mapping(updater, options);
  wait_for([](const auto& c) { return !c.empty(); });  // called while no scan came
  mapping.submit(scan_of(3), 12.5);
  updater.open();
  mapping.wait_until_completed(12.5);
  wait_for([](const auto& c) { return c.back().first == 1; });  // the hook runs after the scan
  mapping.stop();
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_EQ(calls.front(), (std::pair<long, double>(0, kNone)));
  EXPECT_EQ(calls.back(), (std::pair<long, double>(1, 12.5)));
}

TEST(MappingThread, StopIntegratesTheWaitingScans) {
  GatedUpdater updater;
  flight::MappingThreadOptions options;
  options.queue_length = 2;
  flight::MappingThread mapping(updater, options);
  mapping.submit(scan_of(1), 0.1);
  updater.wait_started(1);
  mapping.submit(scan_of(2), 0.2);
  mapping.submit(scan_of(3), 0.3);
  updater.open(3);
  mapping.stop();
  EXPECT_EQ(updater.started(), (std::vector<std::size_t>{1, 2, 3}));
  EXPECT_EQ(mapping.completed_scan_time(), 0.3);
}

// detach() leaves the thread running its current operation on the object and the updater, which
// must outlive it, as they do in a process that exits next: here they are never destroyed.
TEST(MappingThread, DetachEndsAfterTheCurrentScanAndDropsTheWaitingOnes) {
  static GatedUpdater* updater = new GatedUpdater;
  static flight::MappingThread* mapping = new flight::MappingThread(*updater);
  mapping->submit(scan_of(1), 0.1);
  updater->wait_started(1);
  mapping->submit(scan_of(2), 0.2);  // waits behind the first
  mapping->detach();                 // returns at once, the first still at the gate
  updater->open(2);
  mapping->wait_until_completed(1.0);  // returns when the thread has ended
  EXPECT_EQ(updater->started(), (std::vector<std::size_t>{1})) << "the waiting scan is not started";
  EXPECT_EQ(mapping->completed_scan_time(), 0.1);
  EXPECT_NO_THROW(mapping->stop()) << "nothing left to join";
}

}  // namespace
}  // namespace c3to
