#include "change_log.hpp"

#include <algorithm>
#include <tuple>

namespace c3to::octomap_field {

void ChangeLog::record(std::uint64_t revision, std::vector<octomap::OcTreeKey> keys) {
  keys_ += keys.size();
  entries_.emplace_back(revision, std::move(keys));
  while (keys_ > max_keys_ && !entries_.empty()) {
    floor_ = entries_.front().first;  // its changes are gone: only those after it are complete
    keys_ -= entries_.front().second.size();
    entries_.pop_front();
  }
}

void ChangeLog::reset(std::uint64_t revision) {
  entries_.clear();
  keys_ = 0;
  floor_ = revision;
}

std::vector<octomap::OcTreeKey> ChangeLog::keys_since(std::uint64_t since) const {
  std::vector<octomap::OcTreeKey> keys;
  for (const auto& [revision, changed] : entries_) {
    if (revision > since) keys.insert(keys.end(), changed.begin(), changed.end());
  }
  auto tie = [](const octomap::OcTreeKey& k) { return std::make_tuple(k[0], k[1], k[2]); };
  std::sort(keys.begin(), keys.end(), [&](const auto& a, const auto& b) { return tie(a) < tie(b); });
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return keys;
}

}  // namespace c3to::octomap_field
