#pragma once
// One immutable snapshot of the neural field: a network (fused SIREN weights and/or a
// TorchScript module) plus its bounds and the region observed when it was trained.

#include "observed_cells.hpp"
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

/// What unknown points (and points outside bounds) read; docs/fields.md has the table.
enum class UnknownSpace {
  kOccupied,  ///< minus the distance to the observed box (0 on its faces), gradient towards it
  kFree,      ///< the network's own (extrapolated) value and gradient
  kFixed,     ///< `unknown_distance`, zero gradient
};

struct SnapshotContent {
  std::shared_ptr<const FusedSiren> siren;      ///< needed by kFused
  std::shared_ptr<const TorchModel> model;      ///< needed by the autograd evaluators
  Evaluator evaluator = Evaluator::kFused;
  Aabb bounds;                 ///< queries outside get kOutside
  Aabb observed;               ///< inside bounds but outside this box: kUnknown
  bool observed_everywhere = false;  ///< a loaded model: everything inside bounds is observed
  /// Null, or the cells of `observed` the teacher observed: inside the box but in another cell is
  /// kUnknown too (teacher_observed_cell).
  std::shared_ptr<const ObservedCells> observed_cells;
  UnknownSpace unknown_space = UnknownSpace::kFree;
  double unknown_distance = 0.0;     ///< under UnknownSpace::kFixed
  std::uint64_t revision = 0;
  std::string label;           ///< for describe(), e.g. "trained 12 rounds"
  std::string trainer;         ///< for describe(): the trainer and BLAS that made it; empty: none
  std::string stale;           ///< empty, or why training stopped updating this network
};

/// Points inside bounds but outside the observed box (or, with observed_cells, in a cell the
/// teacher has not observed) get status kUnknown, points outside bounds
/// kOutside; both read the value `unknown_space` gives them. Non-finite points get kOutside and
/// the policy's value without the network (0 under kFree), gradient 0.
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
