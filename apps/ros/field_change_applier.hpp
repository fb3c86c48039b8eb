#pragma once
// The planner node's copy of the mapping node's field (~field: changes): the "field changes"
// messages applied in order to one field source on a thread of their own, so that planning goes
// on on the previous snapshot while a change is applied. docs/ros.md.

#include "ros_convert.hpp"

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace c3to::ros1 {

class FieldChangeApplier {
 public:
  /// Applies to `source`. `resync` asks the mapping node for a full export (it publishes on
  /// ~field_resync_topic); it is called on the applier's thread, at most once a second, while
  /// the changes that arrive do not apply to what the source holds.
  FieldChangeApplier(std::shared_ptr<FieldSource> source, std::function<void()> resync);
  ~FieldChangeApplier();
  FieldChangeApplier(const FieldChangeApplier&) = delete;
  FieldChangeApplier& operator=(const FieldChangeApplier&) = delete;

  /// Queues one message (read_field_changes accepted it). A full export supersedes everything
  /// queued before it; a message without bytes at the revision the source holds only updates
  /// the stamp it reflects.
  void push(std_msgs::UInt8MultiArray::ConstPtr msg, const ChangeHeader& header, const ros::Time& stamp);

  /// Asks for the source's region of interest (FieldSource::set_region_of_interest) to become
  /// `region`: set on the applier's thread before the next change, or at once when none waits.
  void set_region_of_interest(const Aabb& region);

  struct Counters {
    long applied = 0;            ///< messages applied (full exports included)
    long full = 0;               ///< full exports applied
    long skipped = 0;            ///< changes whose base revision the source did not hold
    std::uint64_t revision = 0;  ///< the mapping node's revision the source holds (0: none yet)
    double stamp_s = 0.0;        ///< the stamp of the newest scan it reflects; 0 for none
  };
  Counters counters() const;
  /// The last failure to apply a message (empty: none since the last call).
  std::string take_error();

 private:
  struct Pending {
    std_msgs::UInt8MultiArray::ConstPtr msg;
    ChangeHeader header;
    double stamp_s = 0.0;
  };
  void loop();
  void apply(const Pending& p);

  std::shared_ptr<FieldSource> source_;
  std::function<void()> resync_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Pending> queue_;
  std::optional<Aabb> region_;  // asked for and not yet set
  Counters counters_;
  std::string error_;
  double last_resync_s_ = -1e9;  // wall clock of the last resync request (the applier's thread)
  bool stop_ = false;
  std::thread thread_;  // last: starts after the members it uses
};

}  // namespace c3to::ros1
