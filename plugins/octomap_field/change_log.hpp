#pragma once
// The octree keys each map revision changed (leaves that appeared or whose occupancy flipped),
// for octomap_field's export_changes: the newest revisions' keys, at most a bounded number of
// keys in all; changes since an older revision than it holds need a full export.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <utility>
#include <vector>
// After the standard headers: OcTreeKey.h uses std::size_t, std::uint16_t and std::vector
// without including them.
#include <octomap/OcTreeKey.h>

namespace c3to::octomap_field {

class ChangeLog {
 public:
  /// `max_keys`: the most keys kept over all revisions (the oldest revisions go first).
  explicit ChangeLog(std::size_t max_keys = std::size_t(1) << 22) : max_keys_(max_keys) {}

  /// The keys revision `revision` (larger than every earlier one) changed.
  void record(std::uint64_t revision, std::vector<octomap::OcTreeKey> keys);
  /// Forgets everything: changes since any revision before `revision` need a full export.
  void reset(std::uint64_t revision);
  /// Whether every change after revision `since` is held (since >= the oldest complete base).
  bool covers(std::uint64_t since) const { return since >= floor_; }
  /// The keys changed after revision `since`, sorted, each once (covers(since) must hold).
  std::vector<octomap::OcTreeKey> keys_since(std::uint64_t since) const;

 private:
  std::size_t max_keys_;
  std::size_t keys_ = 0;
  std::uint64_t floor_ = 0;  ///< the oldest revision whose later changes are all held
  std::deque<std::pair<std::uint64_t, std::vector<octomap::OcTreeKey>>> entries_;
};

}  // namespace c3to::octomap_field
