#include "c3to/error.hpp"
#include "c3to/global_planner.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace c3to {

const char* to_string(GlobalPlanStatus status) {
  switch (status) {
    case GlobalPlanStatus::kFound: return "found";
    case GlobalPlanStatus::kNoPath: return "no_path";
    case GlobalPlanStatus::kStartBlocked: return "start_blocked";
    case GlobalPlanStatus::kGoalBlocked: return "goal_blocked";
    case GlobalPlanStatus::kExpansionLimit: return "expansion_limit";
    case GlobalPlanStatus::kInvalidInput: return "invalid_input";
  }
  return "?";
}

DistanceGrid sample_distance_grid(const DistanceField& field, const Aabb& bounds, double resolution,
                                  std::size_t max_cells) {
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw Error("distance grid: resolution must be a finite number > 0, got " + std::to_string(resolution));
  }
  if (bounds.empty() || !bounds.min.allFinite() || !bounds.max.allFinite()) {
    throw Error("distance grid: the bounds are empty or not finite");
  }
  DistanceGrid grid;
  grid.resolution = resolution;
  // Cell centres from bounds.min at spacing `resolution`, up to and including bounds.max.
  grid.origin = bounds.min;
  double cells = 1.0;
  for (int a = 0; a < 3; ++a) {
    const double n = std::floor((bounds.max[a] - bounds.min[a]) / resolution + 1e-9) + 1.0;
    cells *= n;
    grid.size[a] = static_cast<int>(std::min(n, 2e9));
  }
  if (cells > static_cast<double>(max_cells)) {
    throw Error("distance grid: " + std::to_string(static_cast<long long>(cells)) + " cells at resolution " +
                std::to_string(resolution) + " m exceed the limit of " + std::to_string(max_cells) +
                "; use a coarser resolution or smaller bounds");
  }
  const auto total = static_cast<std::size_t>(cells);
  grid.distance.resize(total);
  grid.status.resize(total);
  // Batches of one x-row times enough rows to amortise the virtual call.
  constexpr std::size_t kBatch = 4096;
  Points batch(3, static_cast<Eigen::Index>(std::min(kBatch, total)));
  FieldSamples samples;
  for (std::size_t start = 0; start < total; start += kBatch) {
    const std::size_t m = std::min(kBatch, total - start);
    if (static_cast<std::size_t>(batch.cols()) != m) batch.resize(3, static_cast<Eigen::Index>(m));
    for (std::size_t k = 0; k < m; ++k) batch.col(static_cast<Eigen::Index>(k)) = grid.centre(grid.cell(start + k));
    field.evaluate(batch, samples, false);
    for (std::size_t k = 0; k < m; ++k) {
      grid.distance[start + k] = static_cast<float>(samples.distance[static_cast<Eigen::Index>(k)]);
      grid.status[start + k] = samples.status[k];
    }
  }
  return grid;
}

}  // namespace c3to
