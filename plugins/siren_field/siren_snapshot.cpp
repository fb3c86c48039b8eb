#include "siren_snapshot.hpp"

#include <c3to/error.hpp>

#include <sstream>

namespace c3to::siren {

namespace {
const char* evaluator_name(Evaluator e) {
  switch (e) {
    case Evaluator::kFused: return "fused float32";
    case Evaluator::kAutograd: return "libtorch batched autograd";
    case Evaluator::kAutogradPointwise: return "libtorch point-by-point autograd";
  }
  return "?";
}
}  // namespace

SirenSnapshot::SirenSnapshot(SnapshotContent content) : content_(std::move(content)) {
  if (content_.evaluator == Evaluator::kFused ? !content_.siren : !content_.model) {
    throw Error("siren_field: snapshot lacks the network its evaluator needs");
  }
}

std::string SirenSnapshot::describe() const {
  std::ostringstream s;
  s << "siren_field: ";
  if (content_.siren) {
    const SirenWeights& w = content_.siren->weights();
    s << w.hidden_layers() << "x" << w.width() << " SIREN (omega0 " << w.omega0_first << "/" << w.omega0 << ", "
      << w.parameter_count() << " parameters)";
  } else {
    s << "TorchScript model " << content_.model->origin();
  }
  s << ", " << evaluator_name(content_.evaluator);
  if (content_.evaluator == Evaluator::kFused) s << " (" << content_.siren->kernel_name() << ")";
  s << ", revision " << content_.revision;
  if (!content_.label.empty()) s << ", " << content_.label;
  if (!content_.trainer.empty()) s << " by the " << content_.trainer << " trainer";
  if (content_.observed_cells) {
    s << ", " << content_.observed_cells->observed_count() << " of " << content_.observed_cells->size()
      << " cells of the observed box observed by the teacher";
  }
  if (!content_.stale.empty()) s << ", STALE (" << content_.stale << ")";
  if (content_.bounds.empty()) {
    s << ", no bounds yet (the first training round sets them from the observed space)";
  } else {
    s << ", bounds [" << content_.bounds.min.transpose() << "] .. [" << content_.bounds.max.transpose() << "]";
  }
  return s.str();
}

void SirenSnapshot::evaluate_batch(const Points& points, FieldSamples& out, bool with_gradients) const {
  const Eigen::Index n = points.cols();
  // Non-finite columns are replaced by the box centre for the network and overwritten after.
  Points safe = points;
  std::vector<bool> finite(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    finite[static_cast<std::size_t>(i)] = points.col(i).allFinite();
    if (!finite[static_cast<std::size_t>(i)]) safe.col(i) = content_.bounds.centre();
  }
  Eigen::Matrix3Xd* gradients = with_gradients ? &out.gradient : nullptr;
  switch (content_.evaluator) {
    case Evaluator::kFused: content_.siren->evaluate(safe, out.distance, gradients); break;
    case Evaluator::kAutograd: content_.model->evaluate(safe, out.distance, gradients); break;
    case Evaluator::kAutogradPointwise: content_.model->evaluate_pointwise(safe, out.distance, gradients); break;
  }
  // The region a point must lie in to read the network under occupied or fixed.
  const Aabb known = content_.observed_everywhere
                         ? content_.bounds
                         : Aabb{content_.observed.min.cwiseMax(content_.bounds.min), content_.observed.max.cwiseMin(content_.bounds.max)};
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Vec3 p = points.col(i);
    if (!finite[k]) {
      out.status[k] = PointStatus::kOutside;
    } else if (!content_.bounds.contains(p)) {
      out.status[k] = PointStatus::kOutside;
    } else if (content_.observed_everywhere ||
               (content_.observed.contains(p) && (!content_.observed_cells || content_.observed_cells->observed(p)))) {
      out.status[k] = PointStatus::kObserved;
      continue;
    } else {
      out.status[k] = PointStatus::kUnknown;
    }
    switch (content_.unknown_space) {
      case UnknownSpace::kFree:
        if (!finite[k]) {
          out.distance[i] = 0.0;
          if (with_gradients) out.gradient.col(i).setZero();
        }
        break;
      case UnknownSpace::kFixed:
        out.distance[i] = content_.unknown_distance;
        if (with_gradients) out.gradient.col(i).setZero();
        break;
      case UnknownSpace::kOccupied: {
        // Unobserved space is solid: deeper the farther from what was observed.
        if (!finite[k] || known.empty()) {
          out.distance[i] = 0.0;
          if (with_gradients) out.gradient.col(i).setZero();
          break;
        }
        const Vec3 back = p.cwiseMax(known.min).cwiseMin(known.max) - p;
        const double d = back.norm();
        out.distance[i] = -d;
        if (with_gradients) {
          if (d > 0.0) out.gradient.col(i) = back / d;
          else out.gradient.col(i).setZero();
        }
        break;
      }
    }
  }
}

}  // namespace c3to::siren
