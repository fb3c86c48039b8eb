// The real-time mapping thread on a scripted map updater: it integrates the newest scan, drops
// older ones it never started, reports the time of the scan the field reflects, and hands an
// updater's error to the simulation's thread once instead of ending the process.

#include "flight/mapping_thread.hpp"

#include "c3to/error.hpp"

#include <gtest/gtest.h>

#include <condition_variable>
#include <mutex>

namespace c3to {
namespace {

// integrate() blocks until the test opens the gate for it; each scan is tagged by its size.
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
  void open_one() {
    std::lock_guard<std::mutex> lock(mutex_);
    ++opened_;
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
  static constexpr std::size_t kFailing = 99;

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::size_t> started_;
  std::size_t opened_ = 0;
};

SensorScan scan_of(std::size_t points) {
  SensorScan s;
  s.cloud.points.assign(points, Vec3::Zero());
  return s;
}

TEST(MappingThread, IntegratesTheNewestScanAndDropsStaleOnes) {
  GatedUpdater updater;
  flight::MappingThread mapping(updater);
  EXPECT_EQ(mapping.completed_scan_time(), -std::numeric_limits<double>::infinity());
  mapping.submit(scan_of(1), 0.1);
  updater.wait_started(1);  // busy with the first scan
  mapping.submit(scan_of(2), 0.2);
  mapping.submit(scan_of(3), 0.3);  // replaces the second, never started
  mapping.submit(scan_of(4), 0.4);  // replaces the third
  EXPECT_EQ(mapping.completed_scan_time(), -std::numeric_limits<double>::infinity());
  updater.open_one();
  updater.wait_started(2);
  EXPECT_EQ(mapping.completed_scan_time(), 0.1);
  updater.open_one();
  mapping.stop();
  EXPECT_EQ(mapping.completed_scan_time(), 0.4);
  EXPECT_EQ(updater.started(), (std::vector<std::size_t>{1, 4}));
  EXPECT_EQ(mapping.dropped(), 2);
  EXPECT_EQ(mapping.integrate_ms().size(), 2u);
  EXPECT_EQ(mapping.wait_ms().size(), 2u);
}

TEST(MappingThread, AnUpdatersErrorIsReportedOnceAndMappingGoesOn) {
  GatedUpdater updater;
  flight::MappingThread mapping(updater);
  mapping.submit(scan_of(GatedUpdater::kFailing), 0.1);
  updater.wait_started(1);
  mapping.submit(scan_of(5), 0.2);  // queued while the failing scan is still held at the gate
  updater.open_one();               // the first scan fails ...
  updater.wait_started(2);          // ... and is recorded before the thread starts the next
  try {
    mapping.submit(scan_of(6), 0.3);  // not queued: the error comes first
    FAIL() << "the failed scan was not reported";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("scripted failure"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("t = 0.1"), std::string::npos) << e.what();
  }
  updater.open_one();
  EXPECT_NO_THROW(mapping.stop());  // reported once only
  EXPECT_EQ(mapping.completed_scan_time(), 0.2);
  EXPECT_EQ(updater.started(), (std::vector<std::size_t>{GatedUpdater::kFailing, 5}));
}

}  // namespace
}  // namespace c3to
