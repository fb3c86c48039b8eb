#pragma once
// The payload of octomap_field's changes (FieldSource::export_changes), inside the envelope of
// c3to/field_changes.hpp (little-endian):
//
//   float64  the octree's resolution, metres (both ends must have the same)
//   full export (base revision 0):
//     uint64   length L, then L bytes: the whole octree in OctoMap's .ot form (every log-odds)
//   changes:
//     uint64   number of leaves N
//     N times: uint16[3] the leaf's key at the finest level, float32 its log-odds
//
// The leaves of a change are those that appeared or whose occupancy flipped (OctoMap's change
// detection), with their log-odds at export: the receiver holds the exporter's occupancy and
// observed space; leaves that only grew more certain keep their earlier log-odds there.

#include <c3to/field_changes.hpp>

#include <octomap/OcTree.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace c3to::octomap_field {

inline constexpr const char* kChangesClass = "octomap_field";
inline constexpr std::uint32_t kChangesFormatVersion = 1;

struct LeafValue {
  octomap::OcTreeKey key;
  float log_odds = 0.0f;
};

/// The payload of a full export of `tree`.
std::vector<std::uint8_t> full_payload(const octomap::OcTree& tree);
/// The payload of the changes at `keys` (the tree's current log-odds there; keys without a node are skipped).
std::vector<std::uint8_t> leaves_payload(const octomap::OcTree& tree, const std::vector<octomap::OcTreeKey>& keys);

/// A read payload: the whole tree (a full export) or the changed leaves.
struct IncomingOctree {
  std::unique_ptr<octomap::OcTree> tree;
  std::vector<LeafValue> leaves;
};

/// Reads and checks a payload for a tree of `resolution` (c3to::Error naming what is wrong:
/// another resolution, truncated, a corrupt tree, non-finite log-odds, trailing bytes).
IncomingOctree read_payload(ByteReader& r, bool full, double resolution);

}  // namespace c3to::octomap_field
