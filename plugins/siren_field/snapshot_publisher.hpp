#pragma once
// Publishing snapshots: the newest one behind an atomic shared_ptr (readers never block), the
// optional TorchScript file written atomically, and the listener told after each.

#include "siren_snapshot.hpp"

#include <memory>
#include <mutex>
#include <string>

namespace c3to::siren {

class SnapshotPublisher {
 public:
  /// `snapshot_file`: written after every publish(); empty: none.
  explicit SnapshotPublisher(std::string snapshot_file);

  /// The newest snapshot; null before the first publish(). Any thread, never blocks.
  std::shared_ptr<const SirenSnapshot> current() const { return std::atomic_load(&current_); }

  /// Makes `content` the first snapshot (no file, no notice: nothing was trained yet).
  void publish_initial(SnapshotContent content);

  /// Makes `content` the newest snapshot, writes the file (throws c3to::Error naming it when it
  /// cannot), then calls the listener.
  void publish(SnapshotContent content);

  /// Republishes the newest snapshot's network marked stale with `cause` (same revision, no
  /// file, no notice): planners keep a valid field and can see it is no longer updated.
  void mark_stale(const std::string& cause);

  void set_listener(SnapshotListener listener);

 private:
  std::string file_;
  std::shared_ptr<const SirenSnapshot> current_;  // only through std::atomic_load / std::atomic_store
  std::mutex listener_mutex_;
  SnapshotListener listener_;
};

}  // namespace c3to::siren
