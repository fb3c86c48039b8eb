#include "initial_snapshot.hpp"

#include <c3to/error.hpp>

namespace c3to::siren {

SnapshotContent initial_snapshot(const SirenFieldConfig& config) {
  const std::string& origin = config.origin;
  Aabb bounds = config.bounds();
  SnapshotContent content;
  if (!config.model.empty()) {
    auto model = std::make_shared<const TorchModel>(TorchModel::load(config.model));
    if (auto w = model->as_siren()) content.siren = std::make_shared<const FusedSiren>(std::move(*w), config.kernel);
    if (!config.bounds_given()) {
      const auto stored = model->stored_bounds();
      if (!stored) {
        throw Error(origin + ": " + config.model +
                    " stores no bounds_min/bounds_max attributes; give bounds_min and bounds_max");
      }
      bounds = *stored;
    }
    if (config.evaluator == "fused" && !content.siren) {
      throw Error(origin + ": " + config.model +
                  " is not a recognised SIREN MLP (expected parameters alternating [out,in] weight and [out] bias "
                  "from 3 inputs to 1 output, a float attribute omega0, and a forward matching them); use evaluator: "
                  "autograd");
    }
    content.model = model;
    content.observed_everywhere = true;
    content.label = "loaded";
  } else {
    SirenWeights w = init_siren(config.hidden_layers, config.hidden_width, config.omega0_first, config.omega0, config.seed);
    // Without bounds the box is empty until the first round sets it from the observed space (every
    // query reads outside until then) and the normalisation stays the unit box's.
    if (config.bounds_given()) {
      const Aabb norm = config.normalisation_box(bounds);
      normalise_to_box(w, norm.min, norm.max);
    } else {
      bounds = Aabb{};
    }
    content.siren = std::make_shared<const FusedSiren>(std::move(w), config.kernel);
    content.label = "untrained";
  }
  content.bounds = bounds;
  content.unknown_space = config.unknown_space;
  content.unknown_distance = config.unknown_distance;
  content.evaluator = config.evaluator == "auto" ? (content.siren ? Evaluator::kFused : Evaluator::kAutograd)
                                                 : parse_evaluator(config.evaluator);
  if (content.evaluator != Evaluator::kFused && !content.model) {
    content.model = std::make_shared<const TorchModel>(TorchModel::from_siren(content.siren->weights(), bounds));
  }
  content.revision = 1;
  return content;
}

}  // namespace c3to::siren
