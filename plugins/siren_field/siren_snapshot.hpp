#pragma once
// One immutable snapshot of the neural field: a network (fused SIREN weights and/or a
// TorchScript module) plus its bounds and the region observed when it was trained.

#include "siren_weights.hpp"
#include "torch_model.hpp"

#include <c3to/distance_field.hpp>

#include <memory>
#include <string>

namespace c3to::siren {

/// How queries are evaluated.
enum class Evaluator {
  kFused,              ///< hand-written forward + backward in float32 (recognised SIRENs only)
  kAutograd,           ///< one batched libtorch forward + autograd pass
  kAutogradPointwise,  ///< libtorch, one point at a time (the paper authors' way; for comparison)
};

struct SnapshotContent {
  std::shared_ptr<const FusedSiren> siren;      ///< needed by kFused
  std::shared_ptr<const TorchModel> model;      ///< needed by the autograd evaluators
  Evaluator evaluator = Evaluator::kFused;
  Aabb bounds;                 ///< queries outside get kOutside
  Aabb observed;               ///< inside bounds but outside this box: kUnknown
  bool observed_everywhere = false;  ///< a loaded model: everything inside bounds is observed
  std::uint64_t revision = 0;
  std::string label;           ///< for describe(), e.g. "trained 12 rounds"
  std::string trainer;         ///< for describe(): the trainer and BLAS that made it; empty: none
  std::string stale;           ///< empty, or why training stopped updating this network
};

/// Unknown-space policy: points inside bounds but outside the observed box, and points outside
/// bounds, get the network's (extrapolated) value with status kUnknown / kOutside; non-finite
/// points get distance 0, gradient 0 and kOutside.
class SirenSnapshot final : public DistanceField {
 public:
  explicit SirenSnapshot(SnapshotContent content);

  Aabb bounds() const override { return content_.bounds; }
  std::uint64_t revision() const override { return content_.revision; }
  std::string describe() const override;
  const SnapshotContent& content() const { return content_; }

 protected:
  void evaluate_batch(const Points& points, FieldSamples& out, bool with_gradients) const override;

 private:
  SnapshotContent content_;
};

}  // namespace c3to::siren
