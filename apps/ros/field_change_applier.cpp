#include "field_change_applier.hpp"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <chrono>
#include <utility>

namespace c3to::ros1 {

FieldChangeApplier::FieldChangeApplier(std::shared_ptr<FieldSource> source, std::function<void()> resync)
    : source_(std::move(source)), resync_(std::move(resync)), thread_([this] { loop(); }) {}

FieldChangeApplier::~FieldChangeApplier() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void FieldChangeApplier::push(std_msgs::UInt8MultiArray::ConstPtr msg, const ChangeHeader& header,
                              const ros::Time& stamp) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (header.base == 0 && header.revision > 0) queue_.clear();  // a full export replaces whatever came before it
    queue_.push_back(Pending{std::move(msg), header, stamp.toSec()});
  }
  wake_.notify_all();
}

void FieldChangeApplier::set_region_of_interest(const Aabb& region) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    region_ = region;
  }
  wake_.notify_all();
}

FieldChangeApplier::Counters FieldChangeApplier::counters() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counters_;
}

std::string FieldChangeApplier::take_error() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::exchange(error_, std::string());
}

void FieldChangeApplier::loop() {
  // Below the planning thread: on a loaded machine the plans (and the odometry they start from)
  // must not wait for the CPU behind a change being applied, which may take a while longer.
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 10);
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stop_ || !queue_.empty() || region_; });
    if (stop_) return;
    if (const std::optional<Aabb> region = std::exchange(region_, std::nullopt)) {
      lock.unlock();
      try {
        source_->set_region_of_interest(*region);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> error_lock(mutex_);
        error_ = std::string("cannot move the field's box: ") + e.what();
      }
      lock.lock();
      continue;
    }
    Pending p = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    apply(p);
    lock.lock();
  }
}

void FieldChangeApplier::apply(const Pending& p) {
  const std::uint64_t held = counters().revision;  // only this thread changes it
  if (p.msg->data.empty() && held != 0 && p.header.revision == held) {
    // The mapping node's field is unchanged and reflects newer scans.
    std::lock_guard<std::mutex> lock(mutex_);
    counters_.stamp_s = p.stamp_s;
    return;
  }
  if (p.msg->data.empty() || (p.header.base != 0 && p.header.base != held)) {
    // Changes from a revision this source does not hold (it joined late, missed a message, or
    // the mapping node started again): wait for a full export, and ask for one.
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++counters_.skipped;
    }
    const double now = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    if (now - last_resync_s_ >= 1.0) {
      last_resync_s_ = now;
      ROS_INFO("c3to planner: field changes from revision %llu, this copy holds %llu: asking for a full export",
               static_cast<unsigned long long>(p.header.base), static_cast<unsigned long long>(held));
      resync_();
    }
    return;
  }
  const auto begin = std::chrono::steady_clock::now();
  std::string error;
  std::uint64_t revision = 0;
  try {
    revision = source_->apply_changes(p.msg->data.data(), p.msg->data.size());
  } catch (const std::exception& e) {
    error = std::string("cannot apply the field changes: ") + e.what();
  }
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
  std::lock_guard<std::mutex> lock(mutex_);
  if (!error.empty()) {
    error_ = error;
    return;
  }
  counters_.revision = revision;
  counters_.stamp_s = p.stamp_s;
  ++counters_.applied;
  if (p.header.base == 0) ++counters_.full;
  ROS_INFO("c3to planner: applied %s r%llu -> r%llu (%zu bytes) in %.1f ms", p.header.base == 0 ? "a full export" : "changes",
           static_cast<unsigned long long>(p.header.base), static_cast<unsigned long long>(revision), p.msg->data.size(), ms);
}

}  // namespace c3to::ros1
