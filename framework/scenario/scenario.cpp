// A scenario's ground truth and prior map, in memory (the file reader is c3to_sim's
// sim/scenario_file.cpp).

#include "c3to/scenario.hpp"

#include "c3to/ground_truth.hpp"

#include <memory>
#include <utility>
#include <vector>

namespace c3to {

namespace {

GroundTruthPtr with_primitives(const GroundTruthPtr& file_truth, World primitives) {
  if (primitives.primitives().empty() && file_truth) return file_truth;
  auto analytic = std::make_shared<AnalyticGroundTruth>(std::move(primitives));
  if (!file_truth) return analytic;
  return std::make_shared<UnionGroundTruth>(std::vector<GroundTruthPtr>{file_truth, analytic});
}

}  // namespace

GroundTruthPtr Scenario::truth() const { return with_primitives(file_truth, world); }

GroundTruthPtr Scenario::prior_map() const { return with_primitives(file_truth, world.prior_map()); }

}  // namespace c3to
