#include "octree_changes.hpp"

#include "octree_io/octree_file.hpp"

#include <c3to/error.hpp>

#include <cmath>
#include <string>

namespace c3to::octomap_field {

std::vector<std::uint8_t> full_payload(const octomap::OcTree& tree) {
  const std::string ot = octree_io::octree_bytes(tree);
  ByteWriter w;
  w.reserve(16 + ot.size());
  w.put(tree.getResolution());
  w.put(static_cast<std::uint64_t>(ot.size()));
  w.put_bytes(ot.data(), ot.size());
  return std::move(w.bytes());
}

std::vector<std::uint8_t> leaves_payload(const octomap::OcTree& tree, const std::vector<octomap::OcTreeKey>& keys) {
  ByteWriter w;
  w.reserve(16 + keys.size() * 10);
  w.put(tree.getResolution());
  std::vector<LeafValue> leaves;
  leaves.reserve(keys.size());
  for (const octomap::OcTreeKey& key : keys) {
    // search() finds the leaf or the pruned node that holds it: the same value either way.
    if (const octomap::OcTreeNode* node = tree.search(key)) leaves.push_back(LeafValue{key, node->getLogOdds()});
  }
  w.put(static_cast<std::uint64_t>(leaves.size()));
  for (const LeafValue& leaf : leaves) {
    for (int a = 0; a < 3; ++a) w.put(static_cast<std::uint16_t>(leaf.key[a]));
    w.put(leaf.log_odds);
  }
  return std::move(w.bytes());
}

IncomingOctree read_payload(ByteReader& r, bool full, double resolution) {
  const auto their_resolution = r.get<double>("the resolution");
  if (their_resolution != resolution) {
    throw Error(r.what() + ": they come from an octree of " + std::to_string(their_resolution) +
                " m, this one has " + std::to_string(resolution) + " m (both ends need the same resolution)");
  }
  IncomingOctree in;
  if (full) {
    const auto size = r.get<std::uint64_t>("the octree's length");
    if (size != r.remaining()) {
      throw Error(r.what() + ": " + (size > r.remaining() ? "truncated" : "trailing bytes") + ": the octree announces " +
                  std::to_string(size) + " bytes, " + std::to_string(r.remaining()) + " follow");
    }
    const std::uint8_t* bytes = r.take(static_cast<std::size_t>(size), "the octree");
    in.tree = octree_io::octree_from_bytes(std::string(reinterpret_cast<const char*>(bytes), size), r.what());
    if (in.tree->getResolution() != resolution) {
      throw Error(r.what() + ": the octree inside has " + std::to_string(in.tree->getResolution()) + " m, expected " +
                  std::to_string(resolution) + " m");
    }
  } else {
    const auto count = r.get<std::uint64_t>("the number of leaves");
    constexpr std::size_t kLeafBytes = 3 * sizeof(std::uint16_t) + sizeof(float);
    if (count > r.remaining() / kLeafBytes || count * kLeafBytes != r.remaining()) {
      throw Error(r.what() + ": " + (count * kLeafBytes > r.remaining() ? "truncated" : "trailing bytes") +
                  ": the payload announces " + std::to_string(count) + " leaves (" + std::to_string(count * kLeafBytes) +
                  " bytes), " + std::to_string(r.remaining()) + " bytes follow");
    }
    in.leaves.resize(static_cast<std::size_t>(count));
    for (std::size_t k = 0; k < in.leaves.size(); ++k) {
      LeafValue& leaf = in.leaves[k];
      for (int a = 0; a < 3; ++a) leaf.key[a] = r.get<std::uint16_t>("a leaf's key");
      leaf.log_odds = r.get<float>("a leaf's log-odds");
      if (!std::isfinite(leaf.log_odds)) {
        throw Error(r.what() + ": corrupt: leaf " + std::to_string(k) + " has a non-finite log-odds");
      }
    }
  }
  r.expect_end();
  return in;
}

}  // namespace c3to::octomap_field
