#pragma once
// The payload of siren_field's changes (FieldSource::export_changes): the whole network, which
// is small (tens to hundreds of kB), so every export is a full one (base revision 0). Inside the
// envelope of c3to/field_changes.hpp, little-endian:
//
//   float32[2]   omega0_first, omega0
//   float32[3]   input_offset, float32[3] input_scale
//   uint32       number of layers L (sine layers, then the linear output layer)
//   L times:     uint32 rows R, uint32 columns C, R*C float32 weights (column-major), R float32 biases
//   float64[6]   bounds min, max; float64[6] observed box min, max
//   uint8        observed everywhere (a loaded model) 1, else 0
//
// The teacher's observed cells (teacher_observed_cell) are not sent: the receiver's status
// follows the observed box.

#include "siren_snapshot.hpp"

#include <c3to/field_changes.hpp>

#include <cstdint>
#include <vector>

namespace c3to::siren {

inline constexpr const char* kChangesClass = "siren_field";
inline constexpr std::uint32_t kChangesFormatVersion = 1;

/// What a receiver publishes: the network and its boxes.
struct NetworkChange {
  SirenWeights weights;
  Aabb bounds;
  Aabb observed;
  bool observed_everywhere = false;
};

std::vector<std::uint8_t> network_payload(const SirenWeights& weights, const SnapshotContent& content);
/// Reads and checks a payload (c3to::Error naming what is wrong: shapes that form no SIREN,
/// non-finite values, truncated, trailing bytes).
NetworkChange read_network_payload(ByteReader& r);

}  // namespace c3to::siren
