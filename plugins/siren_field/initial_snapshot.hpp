#pragma once
// The network a siren_field starts from: a loaded TorchScript model (checked, recognised as a
// SIREN when it is one) or a new SIREN initialised for the map box (or, without bounds, with an
// empty box that the first training round sets).

#include "siren_config.hpp"
#include "siren_snapshot.hpp"

namespace c3to::siren {

/// Revision 1. Throws c3to::Error naming the origin or the file for a model that cannot serve
/// (unreadable, no bounds anywhere, evaluator fused asked of a module that is no SIREN).
SnapshotContent initial_snapshot(const SirenFieldConfig& config);

}  // namespace c3to::siren
