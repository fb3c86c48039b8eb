#pragma once
// The box of a new network given no bounds_min / bounds_max: its input normalisation and its
// bounds() follow the space it has been shown (bounds_margin), so that one pipeline serves any
// world without a box tuned to it.

#include <c3to/types.hpp>

namespace c3to::siren {

/// The network's box once `observed` (the box of the hits and sensor positions integrated so far)
/// is known: with `current` empty, `observed` grown by `margin` (> 0) on every side; otherwise
/// `current` with each face that `observed` has passed moved to `margin` beyond it. A face moves
/// only when observed space passes it, and then by at least `margin`, so the box grows at most
/// once per `margin` of newly observed space on a face, not on every scan. An empty `observed`
/// leaves `current`.
Aabb network_box(const Aabb& current, const Aabb& observed, double margin);

}  // namespace c3to::siren
