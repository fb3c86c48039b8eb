#pragma once
// The inside half of octomap_field's signed distance: for every obstacle cell of the EDT grid,
// the exact Euclidean distance (in cells) to the centre of the nearest free cell.
//
// DynamicEDT3D measures distances to obstacles only; the same library run a second time with the
// free cells as obstacles spends most of its time on the free cells (nearly all of a map), so the
// inside distance is one separable exact transform (Felzenszwalb & Huttenlocher, "Distance
// Transforms of Sampled Functions", 2012): three 1-D lower-envelope passes, O(cells).

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace c3to::octomap_field {

/// `blocked` has one flag per cell (x fastest, then y, then z; `size` cells per axis), 1 for an
/// obstacle. Returns, per cell, the squared distance in cells to the nearest cell with flag 0
/// (0 for those cells themselves), at most `cap_squared` (also where no free cell exists).
std::vector<float> squared_distance_to_free(const std::vector<std::uint8_t>& blocked, const Eigen::Vector3i& size,
                                            float cap_squared);

}  // namespace c3to::octomap_field
